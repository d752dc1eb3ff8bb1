#pragma once
// The policy a run evaluates, from the run's options: a built-in, a plugin, a remote server or an
// isolated child process. Shared by the modes that ask a policy (open and closed loop).

#include <memory>
#include <mutex>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include <s2sim/eval/open_loop.h>
#include <s2sim/eval/scene_runner.h>
#include <s2sim/policy/guarded_policy.h>

namespace s2sim::eval {

// Where a remote policy's restarts are written: the run's log once it is open (the policy is
// made, and may restart, before the run folder exists).
class PolicyEvents {
 public:
  void attach(const RunLog& log) {
    std::lock_guard<std::mutex> lock(mutex_);
    log_ = log;
  }
  void write(const std::string& event) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (log_) log_->warn(event);
  }

 private:
  std::mutex mutex_;
  std::optional<RunLog> log_;
};

// The policy to evaluate, and how to make more instances of it.
struct PolicySetup {
  policy::PolicyFactory factory;
  nlohmann::ordered_json config = nlohmann::ordered_json::object();
  std::shared_ptr<PolicyEvents> events = std::make_shared<PolicyEvents>();
};

// Throws InputError for an unknown policy or options that do not go together.
PolicySetup policy_setup(const EvaluationOptions& options);

// The manifest's "policy" section of a run of `spec`: what it is, its config, and for remote and
// isolated policies how it was reached (only those have that part, so other runs keep their
// manifests; the address is left out: a resumed run may reach the same server elsewhere).
nlohmann::ordered_json policy_manifest(const std::string& spec, const PolicySetup& setup,
                                       const policy::PolicyInfo& info);

// The manifests as --resume compares them: `--isolate` runs the same policy (policy.spec) in a
// child process, with the same numbers, so a run may be resumed with it switched on (the cure
// for a plugin that ended the run by exiting) or off. Only what says how it was run is left out
// of both when either is isolated: the remote part, the source (the child's command line instead
// of the plugin path) and thread_safe (the client to the child is).
void ignore_isolation(nlohmann::ordered_json& run, nlohmann::ordered_json& now);

}  // namespace s2sim::eval
