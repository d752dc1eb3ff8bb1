// How many threads GuardedPolicy's watchdog costs: one reused planner per calling thread, and at
// most kMaxRunawayCalls calls abandoned after their timeout (each keeps its thread until the
// hanging policy returns).

#include <chrono>
#include <condition_variable>
#include <filesystem>
#include <mutex>
#include <string>
#include <thread>

#include <gtest/gtest.h>

#include <s2sim/policy/guarded_policy.h>

namespace s2sim::policy {
namespace {

using namespace std::chrono_literals;

int threads_of_this_process() {
  int n = 0;
  for ([[maybe_unused]] const auto& entry :
       std::filesystem::directory_iterator("/proc/self/task")) {
    ++n;
  }
  return n;
}

// Waits (bounded, not timed: the test only needs it to happen) until `done` holds.
template <typename Predicate>
bool eventually(Predicate done) {
  for (int i = 0; i < 1000 && !done(); ++i) std::this_thread::sleep_for(5ms);
  return done();
}

// Hangs in plan() while `hang` is set, until the test releases it.
class Gate {
 public:
  void wait() {
    std::unique_lock<std::mutex> lock(mutex_);
    changed_.wait(lock, [&] { return !closed_; });
  }
  void open() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      closed_ = false;
    }
    changed_.notify_all();
  }

 private:
  std::mutex mutex_;
  std::condition_variable changed_;
  bool closed_ = true;
};

class HangingPolicy final : public Policy {
 public:
  explicit HangingPolicy(Gate* gate) : gate_(gate) {
    info_.name = "hanging";
    info_.thread_safe = true;
  }
  const PolicyInfo& info() const override { return info_; }
  Plan plan(const Observation& obs) override {
    if (obs.scene_token == "hang") gate_->wait();
    Plan plan;
    plan.poses.assign(8, sim::Pose2{1.0, 0.0, 0.0});
    return plan;
  }

 private:
  PolicyInfo info_;
  Gate* gate_;
};

TEST(GuardedPolicyThreads, CallsThatReturnReuseOnePlannerThreadPerCaller) {
  Gate gate;
  const int before = threads_of_this_process();
  {
    GuardedPolicy policy([&] { return std::make_unique<HangingPolicy>(&gate); }, 5.0);
    for (int i = 0; i < 200; ++i) ASSERT_EQ(policy.plan({}).poses.size(), 8u);
    EXPECT_EQ(threads_of_this_process() - before, 1);
    std::thread other([&] {
      for (int i = 0; i < 50; ++i) ASSERT_EQ(policy.plan({}).poses.size(), 8u);
    });
    other.join();
    EXPECT_EQ(threads_of_this_process() - before, 2);  // the other caller's planner
  }
  // The policy's planners are joined when it goes.
  EXPECT_EQ(threads_of_this_process(), before);
}

TEST(GuardedPolicyThreads, AtMostFourTimedOutCallsKeepTheirThreadsThenPlansFailAtOnce) {
  Gate gate;
  const int before = threads_of_this_process();
  GuardedPolicy policy([&] { return std::make_unique<HangingPolicy>(&gate); }, 0.02);
  Observation hang;
  hang.scene_token = "hang";
  for (int i = 0; i < 4; ++i) {
    try {
      policy.plan(hang);
      FAIL() << "call " << i << " returned";
    } catch (const PolicyError& e) {
      EXPECT_STREQ(e.what(), "plan did not return within the 0.02 s timeout (--plan-timeout)");
    }
  }
  EXPECT_EQ(policy.runaway_calls(), 4);
  EXPECT_EQ(policy.abandoned_instances(), 4);
  // 57 plans more (the count of leaked threads after 3 s): none starts a thread.
  for (int i = 0; i < 57; ++i) {
    try {
      policy.plan(hang);
      FAIL() << "call " << i << " ran";
    } catch (const PolicyError& e) {
      EXPECT_STREQ(e.what(),
                   "too many plan calls still running after their timeout (4 did not return; "
                   "at most 4 may, --plan-timeout)");
    }
  }
  EXPECT_EQ(threads_of_this_process() - before, 4);
  EXPECT_EQ(policy.abandoned_instances(), 4);

  // Once the hanging calls return, their threads end and planning works again.
  gate.open();
  EXPECT_TRUE(eventually([&] { return policy.runaway_calls() == 0; }));
  EXPECT_TRUE(eventually([&] { return threads_of_this_process() == before; }));
  EXPECT_EQ(policy.plan({}).poses.size(), 8u);
  EXPECT_EQ(threads_of_this_process() - before, 1);
}

}  // namespace
}  // namespace s2sim::policy
