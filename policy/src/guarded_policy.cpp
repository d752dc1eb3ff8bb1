#include "s2sim/policy/guarded_policy.h"

#include <chrono>
#include <condition_variable>
#include <exception>
#include <optional>
#include <sstream>

namespace s2sim::policy {
namespace {

// What the waiting evaluation thread and the planning thread share about one call.
struct PlanCall {
  std::mutex mutex;
  std::condition_variable changed;
  bool started = false;
  bool finished = false;
  std::optional<Plan> plan;
  std::exception_ptr error;
  std::shared_ptr<Policy> policy;
  std::shared_ptr<std::mutex> turn;  // null for a thread-safe policy
  Observation observation;  // a copy: the caller's may be gone when a runaway call reads it
};

Plan run_locked(Policy& policy, std::mutex* turn, const Observation& obs,
                const std::function<void()>& on_start) {
  std::unique_lock<std::mutex> lock;
  if (turn) lock = std::unique_lock<std::mutex>(*turn);
  on_start();
  return policy.plan(obs);
}

void execute(PlanCall& call) {
  try {
    Plan plan = run_locked(*call.policy, call.turn.get(), call.observation, [&] {
      std::lock_guard<std::mutex> lock(call.mutex);
      call.started = true;
      call.changed.notify_all();
    });
    std::lock_guard<std::mutex> lock(call.mutex);
    call.plan = std::move(plan);
    call.finished = true;
  } catch (...) {
    std::lock_guard<std::mutex> lock(call.mutex);
    call.error = std::current_exception();
    call.finished = true;
  }
  call.changed.notify_all();
}

}  // namespace

// One calling thread's planner: a thread that runs that caller's calls one after another. The
// thread owns references to the planner and its calls, so an abandoned one can finish (or never
// finish) without touching anything the evaluation frees.
struct GuardedPolicy::Planner {
  std::mutex mutex;
  std::condition_variable changed;
  std::shared_ptr<PlanCall> next;
  bool stop = false;       // the GuardedPolicy is going away (the planner is idle)
  bool abandoned = false;  // its call timed out: end the thread once the call returns
  std::thread thread;
};

GuardedPolicy::GuardedPolicy(PolicyFactory factory, double timeout_s)
    : factory_(std::move(factory)), timeout_s_(timeout_s) {
  instance_ = {std::shared_ptr<Policy>(factory_()), std::make_shared<std::mutex>()};
  info_ = instance_.policy->info();
}

GuardedPolicy::~GuardedPolicy() {
  for (auto& [id, planner] : planners_) {
    {
      std::lock_guard<std::mutex> lock(planner->mutex);
      planner->stop = true;
    }
    planner->changed.notify_all();
    if (planner->thread.joinable()) planner->thread.join();
  }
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

int GuardedPolicy::runaway_calls() const {
  return runaway_->load();
}

std::shared_ptr<GuardedPolicy::Planner> GuardedPolicy::planner_of_this_thread() {
  std::lock_guard<std::mutex> lock(mutex_);
  std::shared_ptr<Planner>& slot = planners_[std::this_thread::get_id()];
  if (slot) return slot;
  slot = std::make_shared<Planner>();
  slot->thread = std::thread([planner = slot, runaway = runaway_] {
    std::unique_lock<std::mutex> lock(planner->mutex);
    for (;;) {
      planner->changed.wait(lock,
                            [&] { return planner->stop || planner->abandoned || planner->next; });
      if (planner->abandoned) {
        --*runaway;
        return;
      }
      if (planner->stop) return;
      const std::shared_ptr<PlanCall> call = std::move(planner->next);
      planner->next.reset();
      lock.unlock();
      execute(*call);
      lock.lock();
    }
  });
  return slot;
}

void GuardedPolicy::abandon_planner_of_this_thread(const std::shared_ptr<Planner>& planner) {
  {
    std::lock_guard<std::mutex> lock(planner->mutex);
    ++*runaway_;  // counted before the flag, so the thread's decrement can never come first
    planner->abandoned = true;
  }
  planner->changed.notify_all();
  planner->thread.detach();
  std::lock_guard<std::mutex> lock(mutex_);
  planners_.erase(std::this_thread::get_id());
}

Plan GuardedPolicy::plan(const Observation& observation) {
  const Instance instance = current();
  std::mutex* turn = info_.thread_safe ? nullptr : instance.turn.get();
  // A remote policy keeps its own per-request deadline (and restarts its server on a miss).
  if (timeout_s_ <= 0.0 || info_.own_deadline) {
    return run_locked(*instance.policy, turn, observation, [] {});
  }
  if (const int running = runaway_->load(); running >= kMaxRunawayCalls) {
    throw PolicyError("too many plan calls still running after their timeout (" +
                      std::to_string(running) + " did not return; at most " +
                      std::to_string(kMaxRunawayCalls) + " may, --plan-timeout)");
  }

  auto call = std::make_shared<PlanCall>();
  call->policy = instance.policy;
  if (turn) call->turn = instance.turn;
  call->observation = observation;
  const std::shared_ptr<Planner> planner = planner_of_this_thread();
  {
    std::lock_guard<std::mutex> lock(planner->mutex);
    planner->next = call;
  }
  planner->changed.notify_all();

  std::unique_lock<std::mutex> lock(call->mutex);
  call->changed.wait(lock, [&] { return call->started || call->finished; });
  const auto limit = std::chrono::duration<double>(timeout_s_);
  if (!call->changed.wait_for(lock, limit, [&] { return call->finished; })) {
    lock.unlock();
    abandon_planner_of_this_thread(planner);
    replace(instance);
    std::ostringstream msg;
    msg << "plan did not return within the " << timeout_s_ << " s timeout (--plan-timeout)";
    throw PolicyError(msg.str());
  }
  if (call->error) std::rethrow_exception(call->error);
  return std::move(*call->plan);
}

}  // namespace s2sim::policy
