#include "s2sim/sim/worker_pool.h"

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <stdexcept>
#include <vector>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <s2sim/sim/input_error.h>

namespace s2sim::sim {
namespace {

namespace fs = std::filesystem;

std::atomic<int> g_interrupted{0};
std::atomic<bool> g_guarded{false};
struct sigaction g_old_int {
}, g_old_term{};

void on_signal(int signal) {
  g_interrupted = signal;
}

std::string error_file(const std::string& work_directory, std::size_t index) {
  return work_directory + "/job-" + std::to_string(index) + ".err";
}

[[noreturn]] void run_in_worker(const WorkerPoolJobs& jobs, std::size_t index,
                                const std::string& name) {
  signal(SIGINT, SIG_DFL);
  signal(SIGTERM, SIG_DFL);
  int code = 0;
  std::string message;
  try {
    jobs.run(index, worker_output_file(jobs.work_directory, index));
  } catch (const InputError& e) {
    code = 3;
    message = std::string("I") + e.what();
  } catch (const std::exception& e) {
    code = 4;
    message = std::string("E") + name + ": " + e.what();
  }
  if (code != 0) std::ofstream(error_file(jobs.work_directory, index)) << message;
  std::fflush(nullptr);
  ::_exit(code);
}

}  // namespace

InterruptGuard::InterruptGuard() {
  if (g_guarded.exchange(true)) {
    throw std::logic_error("InterruptGuard: another guard is active in this process");
  }
  g_interrupted = 0;
  struct sigaction sa {};
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = 0;  // no SA_RESTART: waitpid returns EINTR
  sigaction(SIGINT, &sa, &g_old_int);
  sigaction(SIGTERM, &sa, &g_old_term);
}

InterruptGuard::~InterruptGuard() {
  sigaction(SIGINT, &g_old_int, nullptr);
  sigaction(SIGTERM, &g_old_term, nullptr);
  g_guarded = false;
}

bool InterruptGuard::interrupted() const {
  return g_interrupted != 0;
}

WorkDirectory::WorkDirectory(const std::string& parent, std::string_view prefix) {
  fs::create_directories(parent);
  std::error_code ec;
  for (fs::directory_iterator it(parent, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.rfind(prefix, 0) != 0) continue;
    const std::string rest = name.substr(prefix.size());
    const std::size_t dash = rest.find('-');
    if (dash == 0 || dash == std::string::npos) continue;  // not ours, or of an older s2sim
    const std::string pid_text = rest.substr(0, dash);
    if (pid_text.find_first_not_of("0123456789") != std::string::npos) continue;
    const long pid = std::strtol(pid_text.c_str(), nullptr, 10);
    if (pid <= 0 || (::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH)) {
      std::error_code ignored;
      fs::remove_all(it->path(), ignored);
    }
  }
  std::string tmpl = parent + "/" + std::string(prefix) + std::to_string(::getpid()) + "-XXXXXX";
  if (!::mkdtemp(tmpl.data())) {
    throw std::runtime_error(parent + ": cannot create a work directory: " + std::strerror(errno));
  }
  path_ = tmpl;
}

WorkDirectory::~WorkDirectory() {
  std::error_code ec;
  fs::remove_all(path_, ec);
}

std::string worker_output_file(const std::string& work_directory, std::size_t index) {
  return work_directory + "/job-" + std::to_string(index) + ".out";
}

void run_worker_pool(const WorkerPoolJobs& jobs, const InterruptGuard& guard) {
  if (!jobs.run) throw std::logic_error("run_worker_pool: no job function");
  const auto name = [&](std::size_t index) {
    return jobs.job_name ? jobs.job_name(index) : "job " + std::to_string(index);
  };
  const auto stop_if_interrupted = [&] {
    if (guard.interrupted()) throw InputError(jobs.interrupted_message);
  };
  const int processes = std::max(1, jobs.processes);
  std::map<pid_t, std::size_t> running;
  const auto stop_all = [&] {
    for (const auto& [pid, index] : running) ::kill(pid, SIGTERM);
    for (const auto& [pid, index] : running) ::waitpid(pid, nullptr, 0);
    running.clear();
  };
  std::size_t next = 0, next_to_collect = 0;
  std::set<std::size_t> done_out_of_order;
  std::fflush(nullptr);  // a worker must not flush the parent's buffered output again
  try {
    while (next < jobs.count || !running.empty()) {
      if (guard.interrupted()) {
        stop_all();
        stop_if_interrupted();
      }
      while (static_cast<int>(running.size()) < processes && next < jobs.count) {
        const std::string job = name(next);
        const pid_t pid = ::fork();
        if (pid < 0) {
          stop_all();
          throw std::runtime_error(std::string("fork failed: ") + std::strerror(errno));
        }
        if (pid == 0) run_in_worker(jobs, next, job);
        running[pid] = next++;
      }
      if (guard.interrupted()) continue;  // arrived while forking: stop before waiting
      int status = 0;
      const pid_t pid = ::waitpid(-1, &status, 0);
      if (pid < 0) {
        if (errno == EINTR && guard.interrupted()) {
          stop_all();
          stop_if_interrupted();
        }
        if (errno == EINTR) continue;
        stop_all();
        throw std::runtime_error(std::string("waitpid failed: ") + std::strerror(errno));
      }
      const auto it = running.find(pid);
      if (it == running.end()) continue;
      const std::size_t index = it->second;
      running.erase(it);
      if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
        stop_all();
        stop_if_interrupted();  // Ctrl-C reaches the workers too: not a worker failure
        std::string message;
        std::ifstream err(error_file(jobs.work_directory, index));
        std::getline(err, message, '\0');
        if (message.size() > 1 && message[0] == 'I') throw InputError(message.substr(1));
        if (message.size() > 1) throw std::runtime_error(message.substr(1));
        throw std::runtime_error(name(index) + ": the worker process died (" +
                                 (WIFSIGNALED(status)
                                      ? "signal " + std::to_string(WTERMSIG(status))
                                      : "exit " + std::to_string(WEXITSTATUS(status))) +
                                 ")");
      }
      if (jobs.finished) jobs.finished(index, worker_output_file(jobs.work_directory, index));
      done_out_of_order.insert(index);
      while (!done_out_of_order.empty() && *done_out_of_order.begin() == next_to_collect) {
        done_out_of_order.erase(done_out_of_order.begin());
        if (jobs.collect) {
          jobs.collect(next_to_collect, worker_output_file(jobs.work_directory, next_to_collect));
        }
        ++next_to_collect;
      }
    }
  } catch (...) {
    stop_all();  // a throwing callback must not leave workers behind
    throw;
  }
}

}  // namespace s2sim::sim
