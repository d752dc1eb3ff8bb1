#include "s2sim/policy/guarded_policy.h"

#include <chrono>
#include <condition_variable>
#include <exception>
#include <optional>
#include <sstream>
#include <thread>

namespace s2sim::policy {
namespace {

// What the waiting evaluation thread and the planning thread share.
struct PlanCall {
  std::mutex mutex;
  std::condition_variable changed;
  bool started = false;
  bool finished = false;
  std::optional<Plan> plan;
  std::exception_ptr error;
  Observation observation;  // a copy: the caller's may be gone when a runaway call reads it
};

Plan run_locked(Policy& policy, std::mutex* turn, const Observation& obs,
                const std::function<void()>& on_start) {
  std::unique_lock<std::mutex> lock;
  if (turn) lock = std::unique_lock<std::mutex>(*turn);
  on_start();
  return policy.plan(obs);
}

}  // namespace

GuardedPolicy::GuardedPolicy(PolicyFactory factory, double timeout_s)
    : factory_(std::move(factory)), timeout_s_(timeout_s) {
  instance_ = {std::shared_ptr<Policy>(factory_()), std::make_shared<std::mutex>()};
  info_ = instance_.policy->info();
}

GuardedPolicy::Instance GuardedPolicy::current() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return instance_;
}

void GuardedPolicy::replace(const Instance& stale) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (instance_.policy != stale.policy) return;  // another thread replaced it already
  instance_ = {std::shared_ptr<Policy>(factory_()), std::make_shared<std::mutex>()};
  ++abandoned_;
}

int GuardedPolicy::abandoned_instances() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return abandoned_;
}

Plan GuardedPolicy::plan(const Observation& observation) {
  const Instance instance = current();
  std::mutex* turn = info_.thread_safe ? nullptr : instance.turn.get();
  // A remote policy keeps its own per-request deadline (and restarts its server on a miss).
  if (timeout_s_ <= 0.0 || info_.own_deadline) {
    return run_locked(*instance.policy, turn, observation, [] {});
  }

  auto call = std::make_shared<PlanCall>();
  call->observation = observation;
  // The thread owns references to the call and the instance, so an abandoned call can finish
  // (or never finish) without touching anything the evaluation frees.
  std::thread([call, instance, turn] {
    try {
      Plan plan = run_locked(*instance.policy, turn, call->observation, [&] {
        std::lock_guard<std::mutex> lock(call->mutex);
        call->started = true;
        call->changed.notify_all();
      });
      std::lock_guard<std::mutex> lock(call->mutex);
      call->plan = std::move(plan);
      call->finished = true;
    } catch (...) {
      std::lock_guard<std::mutex> lock(call->mutex);
      call->error = std::current_exception();
      call->finished = true;
    }
    call->changed.notify_all();
  }).detach();

  std::unique_lock<std::mutex> lock(call->mutex);
  call->changed.wait(lock, [&] { return call->started || call->finished; });
  const auto limit = std::chrono::duration<double>(timeout_s_);
  if (!call->changed.wait_for(lock, limit, [&] { return call->finished; })) {
    lock.unlock();
    replace(instance);
    std::ostringstream msg;
    msg << "plan did not return within the " << timeout_s_ << " s timeout (--plan-timeout)";
    throw PolicyError(msg.str());
  }
  if (call->error) std::rethrow_exception(call->error);
  return std::move(*call->plan);
}

}  // namespace s2sim::policy
