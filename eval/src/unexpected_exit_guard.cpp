#include "unexpected_exit_guard.h"

#include <array>
#include <atomic>
#include <cstdlib>
#include <cstring>
#include <mutex>

#include <unistd.h>

namespace s2sim::eval {
namespace {

// Plain arrays, not strings: the handlers run during exit(), after thread-local and possibly
// some static destructors, so they read nothing that has a destructor.
constexpr std::size_t kSlots = 256;
constexpr std::size_t kTokenSize = 128;
struct Slot {
  std::atomic<bool> used{false};
  char token[kTokenSize] = {};
};
std::array<Slot, kSlots> g_slots;
std::atomic<bool> g_armed{false};
char g_run_dir[4096] = {};

void report_and_leave(const std::string& how) {
  std::string scenes;
  int named = 0;
  for (const Slot& s : g_slots) {
    if (!s.used.load()) continue;
    if (named++ < 4) scenes += std::string(scenes.empty() ? "" : ", ") + s.token;
  }
  if (named > 4) scenes += ", ...";
  const std::string line = "s2sim: " + unexpected_exit_message(how, scenes, g_run_dir) + "\n";
  [[maybe_unused]] const ssize_t n = ::write(STDERR_FILENO, line.data(), line.size());
  ::_exit(kUnexpectedExitCode);
}

void on_exit_handler(int status, void*) {
  if (g_armed.load()) report_and_leave("exit(" + std::to_string(status) + ")");
}

void on_quick_exit_handler() {
  if (g_armed.load()) report_and_leave("quick_exit()");
}

}  // namespace

std::string unexpected_exit_message(const std::string& how, const std::string& scenes,
                                    const std::string& run_dir) {
  const std::string where =
      scenes.empty() ? "while the policy was being made or loaded" : "on scene " + scenes;
  return "a policy called " + how + " during the run (" + where + "); the run in " + run_dir +
         " is incomplete: continue it with --resume, and add --isolate to run the policy in its "
         "own process, where an exit or crash costs only its scene";
}

UnexpectedExitGuard::UnexpectedExitGuard(const std::string& run_dir) {
  static std::once_flag registered;
  std::call_once(registered, [] {
    // on_exit (glibc) rather than atexit: it is told the status the policy passed to exit().
    ::on_exit(on_exit_handler, nullptr);
    std::at_quick_exit(on_quick_exit_handler);
  });
  std::strncpy(g_run_dir, run_dir.c_str(), sizeof g_run_dir - 1);
  g_armed.store(true);
}

UnexpectedExitGuard::~UnexpectedExitGuard() {
  g_armed.store(false);
}

UnexpectedExitGuard::Scene::Scene(const std::string& token) {
  for (std::size_t i = 0; i < kSlots; ++i) {
    bool expected = false;
    if (g_slots[i].used.load() || !g_slots[i].used.compare_exchange_strong(expected, true)) {
      continue;
    }
    std::strncpy(g_slots[i].token, token.c_str(), kTokenSize - 1);
    g_slots[i].token[kTokenSize - 1] = '\0';
    slot_ = static_cast<int>(i);
    return;
  }
  // More scenes in flight than slots: this one goes unnamed in the message.
}

UnexpectedExitGuard::Scene::~Scene() {
  if (slot_ >= 0) g_slots[static_cast<std::size_t>(slot_)].used.store(false);
}

}  // namespace s2sim::eval
