#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <s2sim/sim/input_error.h>
#include <s2sim/sim/worker_pool.h>

namespace s2sim::sim {
namespace {

namespace fs = std::filesystem;

std::string read(const std::string& file) {
  std::ifstream in(file);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

std::string temp_parent() {
  const fs::path p = fs::temp_directory_path() / ("s2sim-pool-test-" + std::to_string(::getpid()));
  fs::create_directories(p);
  return p.string();
}

WorkerPoolJobs squares(const std::string& dir, std::size_t count, int processes) {
  WorkerPoolJobs jobs;
  jobs.count = count;
  jobs.processes = processes;
  jobs.work_directory = dir;
  jobs.job_name = [](std::size_t i) { return "log-" + std::to_string(i); };
  jobs.run = [](std::size_t i, const std::string& out) {
    // Later jobs finish first, so that completion order differs from job order.
    ::usleep(static_cast<useconds_t>((8 - i) * 2000));
    std::ofstream(out) << i * i;
  };
  return jobs;
}

TEST(WorkerPool, CollectsInJobOrderWhateverTheCompletionOrder) {
  const std::string parent = temp_parent();
  InterruptGuard guard;
  std::string work_path;
  {
    WorkDirectory work(parent, ".pool-test-");
    work_path = work.path();
    EXPECT_EQ(fs::path(work.path())
                  .filename()
                  .string()
                  .rfind(".pool-test-" + std::to_string(::getpid()) + "-", 0),
              0u);
    WorkerPoolJobs jobs = squares(work.path(), 8, 4);
    std::vector<std::size_t> collected, finished;
    std::string values;
    jobs.collect = [&](std::size_t i, const std::string& file) {
      collected.push_back(i);
      values += read(file) + " ";
    };
    jobs.finished = [&](std::size_t i, const std::string&) { finished.push_back(i); };
    run_worker_pool(jobs, guard);
    EXPECT_EQ(collected, (std::vector<std::size_t>{0, 1, 2, 3, 4, 5, 6, 7}));
    EXPECT_EQ(values, "0 1 4 9 16 25 36 49 ");
    EXPECT_EQ(finished.size(), 8u);
    EXPECT_EQ(read(worker_output_file(work.path(), 3)), "9");
  }
  EXPECT_FALSE(fs::exists(work_path));
  fs::remove_all(parent);
}

TEST(WorkerPool, AnInputErrorInAWorkerKeepsItsMessage) {
  const std::string parent = temp_parent();
  InterruptGuard guard;
  WorkDirectory work(parent, ".pool-test-");
  WorkerPoolJobs jobs = squares(work.path(), 3, 2);
  jobs.run = [](std::size_t i, const std::string& out) {
    if (i == 1) throw InputError("maps/x.net.xml:1: malformed XML");
    std::ofstream(out) << i;
  };
  try {
    run_worker_pool(jobs, guard);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "maps/x.net.xml:1: malformed XML");
  }
  fs::remove_all(parent);
}

TEST(WorkerPool, OtherErrorsAndDyingWorkersNameTheJob) {
  const std::string parent = temp_parent();
  InterruptGuard guard;
  WorkDirectory work(parent, ".pool-test-");
  WorkerPoolJobs jobs = squares(work.path(), 2, 1);
  jobs.run = [](std::size_t i, const std::string&) {
    if (i == 1) throw std::runtime_error("out of luck");
  };
  try {
    run_worker_pool(jobs, guard);
    FAIL() << "no error";
  } catch (const InputError&) {
    FAIL() << "not an input error";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "log-1: out of luck");
  }
  jobs.run = [](std::size_t i, const std::string&) {
    if (i == 0) ::raise(SIGKILL);
  };
  try {
    run_worker_pool(jobs, guard);
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "log-0: the worker process died (signal 9)");
  }
  jobs.run = [](std::size_t, const std::string&) { ::_exit(7); };
  try {
    run_worker_pool(jobs, guard);
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "log-0: the worker process died (exit 7)");
  }
  fs::remove_all(parent);
}

TEST(WorkerPool, AnInterruptStopsTheWorkersWithTheCallersMessage) {
  const std::string parent = temp_parent();
  InterruptGuard guard;
  WorkDirectory work(parent, ".pool-test-");
  WorkerPoolJobs jobs = squares(work.path(), 4, 2);
  jobs.interrupted_message = "tiny: generation interrupted; nothing was written";
  jobs.run = [](std::size_t i, const std::string&) {
    if (i == 0) {
      ::usleep(200'000);  // the parent is waiting by then
      ::kill(::getppid(), SIGINT);
    }
    ::pause();  // until the parent stops it
  };
  try {
    run_worker_pool(jobs, guard);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "tiny: generation interrupted; nothing was written");
  }
  EXPECT_TRUE(guard.interrupted());
  fs::remove_all(parent);
}

TEST(WorkerPool, StaleWorkDirectoriesOfDeadProcessesAreRemoved) {
  const std::string parent = temp_parent();
  // pid 2^22 + 1 is above Linux's pid_max ceiling: no such process.
  const std::string stale = parent + "/.pool-test-4194305-abcdef";
  const std::string foreign = parent + "/.pool-test-notapid";
  fs::create_directories(stale);
  fs::create_directories(foreign);
  { WorkDirectory work(parent, ".pool-test-"); }
  EXPECT_FALSE(fs::exists(stale));
  EXPECT_TRUE(fs::exists(foreign));
  fs::remove_all(parent);
}

TEST(WorkerPool, OneInterruptGuardAtATime) {
  InterruptGuard guard;
  EXPECT_THROW(InterruptGuard second, std::logic_error);
}

}  // namespace
}  // namespace s2sim::sim
