#pragma once
// An in-process plugin that calls exit() (or quick_exit()) ends s2sim in the middle of a run; with
// exit(0) a CI job would read that as success. While a guard is armed, such an exit prints what
// happened and ends the process with kUnexpectedExitCode instead; the journal keeps the scenes
// finished so far, so `--resume` (with `--isolate`) completes the run.

#include <string>

namespace s2sim::eval {

inline constexpr int kUnexpectedExitCode = 3;

class UnexpectedExitGuard {
 public:
  explicit UnexpectedExitGuard(const std::string& run_dir);  // arms
  ~UnexpectedExitGuard();                                    // disarms: s2sim's own exit is fine
  UnexpectedExitGuard(const UnexpectedExitGuard&) = delete;
  UnexpectedExitGuard& operator=(const UnexpectedExitGuard&) = delete;

  // Marks the scene the calling thread works on while it lives, for the message.
  class Scene {
   public:
    explicit Scene(const std::string& token);
    ~Scene();
    Scene(const Scene&) = delete;
    Scene& operator=(const Scene&) = delete;

   private:
    int slot_ = -1;
  };
};

// The message an unexpected exit prints (without the "s2sim: " prefix); exposed for tests.
std::string unexpected_exit_message(const std::string& how, const std::string& scenes,
                                    const std::string& run_dir);

}  // namespace s2sim::eval
