// `s2sim policy-host`: a built-in or plugin policy served over the remote-policy protocol
// (docs/protocol.md); what `s2sim eval --isolate` runs in a child process.

#include <filesystem>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <s2sim/policy/builtin_policies.h>
#include <s2sim/policy/frame_socket.h>
#include <s2sim/policy/plugin_policy.h>
#include <s2sim/policy/policy_config.h>
#include <s2sim/policy/policy_host.h>
#include <s2sim/sim/input_error.h>

#include "commands.h"

namespace s2sim::app {
namespace {

struct PolicyHostArgs {
  std::string policy;
  std::vector<std::string> policy_config;
  std::string address;
  bool once = false;
  bool allow_remote = false;
  int max_batch = 8;
};

void run_policy_host(const PolicyHostArgs& a) {
  policy::remote::Address address;
  try {
    address = policy::remote::parse_address(a.address);
  } catch (const std::invalid_argument& e) {
    throw InputError(std::string("--address: ") + e.what());
  }
  const policy::PolicyConfig parsed = policy::PolicyConfig::parse(a.policy_config, a.policy);
  std::unique_ptr<policy::Policy> served;
  if (policy::is_builtin_policy(a.policy)) {
    policy::PolicyConfig config = parsed;
    served = policy::make_builtin_policy(a.policy, config);
  } else if (a.policy.find('/') != std::string::npos || a.policy.ends_with(".so")) {
    served =
        policy::load_plugin_policy(std::filesystem::absolute(a.policy).string(), parsed.to_lines());
  } else {
    policy::PolicyConfig unused = policy::PolicyConfig::parse({}, a.policy);
    policy::make_builtin_policy(a.policy, unused);  // throws the "unknown policy" message
    throw InputError("--policy: unknown policy '" + a.policy + "'");
  }
  policy::PolicyHostOptions options;
  options.once = a.once;
  options.allow_non_loopback = a.allow_remote;
  options.max_batch = a.max_batch;
  options.config = parsed.entries();
  const int rc = policy::serve_policy(*served, address, options);
  if (rc != 0) throw CommandOutcome{rc};
}

}  // namespace

void add_policy_host_command(CLI::App& app) {
  auto a = std::make_shared<PolicyHostArgs>();
  CLI::App* cmd = app.add_subcommand(
      "policy-host", "Serve a built-in or plugin policy over the remote-policy protocol");
  cmd->add_option("--policy", a->policy, "Built-in policy name or plugin .so path")->required();
  cmd->add_option("--policy-config", a->policy_config, "Policy option key=value (repeatable)");
  cmd->add_option("--address", a->address, "Where to listen: unix:PATH or tcp:HOST:PORT")
      ->required();
  cmd->add_flag("--once", a->once, "Serve one connection, then exit");
  cmd->add_flag("--allow-remote", a->allow_remote,
                "Listen on a non-loopback address (the protocol has no authentication)");
  cmd->add_option("--max-batch", a->max_batch, "Observations per request (default 8)")
      ->check(CLI::Range(1, 1024));
  cmd->callback([a] { run_policy_host(*a); });
}

}  // namespace s2sim::app
