#pragma once

#include <atomic>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <thread>

#include <s2sim/policy/policy.h>

namespace s2sim::policy {

// Makes fresh instances of one policy (a built-in with its config, or a plugin by path).
using PolicyFactory = std::function<std::unique_ptr<Policy>()>;

// A policy as the evaluation calls it: plan() calls of a policy that is not thread-safe run one
// at a time; a call that takes longer than the timeout (measured from when it starts, not while it
// waits its turn) fails with a PolicyError, and the instance it ran on is abandoned — the runaway
// call keeps it alive on its own thread until it returns — and replaced by a fresh instance for
// later calls. A timeout <= 0 disables the watchdog (calls run on the caller's thread).
//
// With the watchdog, each calling thread hands its calls to one planner thread of its own, reused
// for every call; only a timed-out call keeps its thread (the caller gets a new one). At most
// kMaxRunawayCalls abandoned calls may still be running: while that many have not returned,
// plan() fails at once with a PolicyError instead of starting another thread, so a policy that
// hangs on every scene costs a bounded number of threads.
class GuardedPolicy {
 public:
  static constexpr int kMaxRunawayCalls = 4;

  GuardedPolicy(PolicyFactory factory, double timeout_s);
  ~GuardedPolicy();
  GuardedPolicy(const GuardedPolicy&) = delete;
  GuardedPolicy& operator=(const GuardedPolicy&) = delete;

  const PolicyInfo& info() const { return info_; }
  Plan plan(const Observation& observation);
  // Instances abandoned after a timeout so far.
  int abandoned_instances() const;
  // Abandoned calls that have not returned yet (each holds a thread).
  int runaway_calls() const;

 private:
  struct Instance {
    std::shared_ptr<Policy> policy;
    std::shared_ptr<std::mutex> turn;  // serialises plan() of a thread-unsafe policy
  };
  struct Planner;
  Instance current() const;
  void replace(const Instance& stale);
  std::shared_ptr<Planner> planner_of_this_thread();
  void abandon_planner_of_this_thread(const std::shared_ptr<Planner>& planner);

  PolicyFactory factory_;
  double timeout_s_;
  PolicyInfo info_;
  mutable std::mutex mutex_;
  Instance instance_;
  int abandoned_ = 0;
  std::map<std::thread::id, std::shared_ptr<Planner>> planners_;
  std::shared_ptr<std::atomic<int>> runaway_ = std::make_shared<std::atomic<int>>(0);
};

}  // namespace s2sim::policy
