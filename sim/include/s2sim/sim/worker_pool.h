#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <string_view>

namespace s2sim::sim {

// Records SIGINT/SIGTERM while it lives (instead of dying at once), so that long parallel work
// can stop its workers and end in one clean error; the previous handlers come back on
// destruction. One at a time per process.
class InterruptGuard {
 public:
  InterruptGuard();
  ~InterruptGuard();
  InterruptGuard(const InterruptGuard&) = delete;
  InterruptGuard& operator=(const InterruptGuard&) = delete;
  bool interrupted() const;
};

// A private directory `<parent>/<prefix><pid>-XXXXXX` for worker outputs, removed on every exit
// path. Directories of that prefix left by a process that no longer runs (killed with SIGKILL,
// which no clean-up survives) are removed first.
class WorkDirectory {
 public:
  WorkDirectory(const std::string& parent, std::string_view prefix);
  ~WorkDirectory();
  WorkDirectory(const WorkDirectory&) = delete;
  WorkDirectory& operator=(const WorkDirectory&) = delete;
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

// Jobs 0..count-1, each run in its own forked worker process (at most `processes` at a time)
// that writes its result to a file. Work that cannot share a process (libsumo allows one
// simulation per process) runs in parallel this way; the parent sees only files.
struct WorkerPoolJobs {
  std::size_t count = 0;
  int processes = 1;
  std::string work_directory;  // where the output files go (a WorkDirectory)
  // In the worker: runs job `index` and writes `output_file`. An InputError reaches the parent
  // as an InputError with the same message; any other exception as a std::runtime_error
  // "<job name>: <what>".
  std::function<void(std::size_t index, const std::string& output_file)> run = {};
  // Names a job in errors (a log name); default "job <index>".
  std::function<std::string(std::size_t index)> job_name = {};
  // In the parent, in job order: job `index` once it and every job before it are done.
  std::function<void(std::size_t index, const std::string& output_file)> collect = {};
  // In the parent, in completion order, after each finished job (progress lines).
  std::function<void(std::size_t index, const std::string& output_file)> finished = {};
  // The InputError message when SIGINT/SIGTERM stops the pool.
  std::string interrupted_message = "interrupted";
};

// Runs the jobs. On the first failing job (or an interrupt) every other worker is stopped and
// the error is thrown: the worker's own error, or "<job name>: the worker process died
// (signal N | exit N)" for a worker that died without one. `guard` must live in the caller so
// that interrupts before the pool starts (loading inputs) are caught too.
void run_worker_pool(const WorkerPoolJobs& jobs, const InterruptGuard& guard);

// The output file of job `index` in `work_directory`.
std::string worker_output_file(const std::string& work_directory, std::size_t index);

}  // namespace s2sim::sim
