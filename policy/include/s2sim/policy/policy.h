#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include <s2sim/policy/observation.h>

namespace s2sim::policy {

// What a remote policy's server said about itself (docs/protocol.md), for the manifest.
struct RemotePolicyInfo {
  std::string address_kind;  // "unix" or "tcp"
  int protocol = 0;
  std::string server_command;  // "" when s2sim did not start the server
  int max_batch = 1;
  std::string checkpoint_path;
  std::string checkpoint_sha256;
  bool isolated = false;  // --isolate: an in-process policy in a child process
};

struct PolicyInfo {
  std::string name;
  std::uint32_t abi_version = 0;
  std::uint32_t inputs = 0;  // S2simPolicyInput bits
  bool thread_safe = false;
  std::string source;              // "builtin" or the plugin's path
  sensors::SensorRequest sensors;  // ABI v2: cameras, LiDAR and targets per history frame
  // The policy enforces --plan-timeout itself (remote policies): GuardedPolicy adds no watchdog.
  bool own_deadline = false;
  std::optional<RemotePolicyInfo> remote;
};

// Thrown by Policy::plan when the policy reports an error (or throws); the message is the
// policy's own explanation. The run marks the scene invalid with it and goes on.
class PolicyError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Thrown by a remote policy when the policy could not be asked at all (its server died, hung or
// broke the protocol, twice, or restarts are used up). The scene is invalid in this run's files,
// but the journal marks it lost, so `--resume` plans it again.
class PolicyUnavailable : public PolicyError {
 public:
  using PolicyError::PolicyError;
};

// A driving policy: built-in or loaded from a plugin. plan() may be called concurrently only if
// info().thread_safe.
class Policy {
 public:
  virtual ~Policy() = default;
  virtual const PolicyInfo& info() const = 0;
  virtual Plan plan(const Observation& observation) = 0;
};

}  // namespace s2sim::policy
