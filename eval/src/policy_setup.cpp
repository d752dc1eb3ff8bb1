#include "policy_setup.h"

#include <filesystem>

#include <s2sim/policy/builtin_policies.h>
#include <s2sim/policy/plugin_policy.h>
#include <s2sim/policy/policy_config.h>
#include <s2sim/policy/remote_policy.h>
#include <s2sim/sim/input_error.h>

namespace s2sim::eval {
namespace {

namespace fs = std::filesystem;
using nlohmann::ordered_json;
using namespace policy;

// "remote:ADDRESS" -> ADDRESS; "remote" -> ""; anything else -> nullopt.
std::optional<std::string> remote_address(const std::string& spec) {
  if (spec == "remote") return std::string();
  if (spec.rfind("remote:", 0) == 0) return spec.substr(7);
  return std::nullopt;
}

std::string self_executable() {
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  if (ec) throw InputError("--isolate: cannot find the s2sim executable (/proc/self/exe)");
  return self.string();
}

PolicySetup remote_setup(const EvaluationOptions& o, const PolicyConfig& parsed,
                         const std::optional<std::string>& address) {
  RemotePolicyOptions r;
  r.config = parsed.entries();
  r.plan_timeout_s = o.plan_timeout_s;
  r.start_timeout_s = o.server_start_timeout_s;
  r.max_restarts = o.policy_restarts;
  r.batch_wait_ms = o.batch_wait_ms;
  r.allow_non_loopback = o.allow_non_loopback;
  if (o.isolate) {
    if (address) throw InputError("--isolate: runs an in-process policy, not '" + o.policy + "'");
    if (!o.policy_server.empty())
      throw InputError("--isolate and --policy-server exclude each other");
    if (o.policy == "human" || o.policy == "pdm_closed") {
      throw InputError("--isolate: the built-in '" + o.policy +
                       "' reads the scene's ground truth directly and runs in-process only");
    }
    const std::string policy =
        is_builtin_policy(o.policy) ? o.policy : fs::absolute(o.policy).string();
    r.server_argv = {o.policy_host_program.empty() ? self_executable() : o.policy_host_program,
                     "policy-host", "--policy", policy};
    for (const std::string& entry : o.policy_config) {
      r.server_argv.push_back("--policy-config");
      r.server_argv.push_back(entry);
    }
    r.server_argv.insert(r.server_argv.end(), {"--address", "{address}", "--once"});
    r.config.clear();  // the child reads the config from its command line
  } else {
    r.address = *address;
    r.server_command = o.policy_server;
    if (r.address.empty() && r.server_command.empty()) {
      throw InputError(
          "--policy remote: give the server's address (remote:unix:PATH or "
          "remote:tcp:127.0.0.1:PORT) or a --policy-server command");
    }
  }
  PolicySetup s;
  r.on_event = [events = s.events](const std::string& e) { events->write(e); };
  s.factory = [r] { return make_remote_policy(r); };
  for (const auto& [key, value] : parsed.entries()) s.config[key] = value;
  return s;
}

}  // namespace

PolicySetup policy_setup(const EvaluationOptions& o) {
  PolicySetup s;
  const PolicyConfig parsed = PolicyConfig::parse(o.policy_config, o.policy);
  const std::optional<std::string> address = remote_address(o.policy);
  if (!o.policy_server.empty() && !address) {
    throw InputError("--policy-server: use it with --policy remote (or remote:ADDRESS), not '" +
                     o.policy + "'");
  }
  if (address || o.isolate) return remote_setup(o, parsed, address);
  for (const auto& [key, value] : parsed.entries()) s.config[key] = value;
  if (is_builtin_policy(o.policy)) {
    s.factory = [name = o.policy, entries = o.policy_config] {
      PolicyConfig config = PolicyConfig::parse(entries, name);
      return make_builtin_policy(name, config);
    };
  } else if (o.policy.find('/') != std::string::npos || o.policy.ends_with(".so")) {
    s.factory = [path = fs::absolute(o.policy).string(), lines = parsed.to_lines()] {
      return load_plugin_policy(path, lines);
    };
  } else {
    PolicyConfig unused = PolicyConfig::parse({}, o.policy);
    make_builtin_policy(o.policy, unused);  // throws the "unknown policy" message
  }
  return s;
}

namespace {

bool isolated(const ordered_json& m) {
  return m.contains("policy") && m["policy"].contains("remote") &&
         m["policy"]["remote"].value("isolated", false);
}

void without_isolation(ordered_json& m) {
  if (m.contains("policy")) {
    m["policy"].erase("remote");
    m["policy"].erase("source");
    m["policy"].erase("thread_safe");
  }
}

}  // namespace

ordered_json policy_manifest(const std::string& spec, const PolicySetup& setup,
                             const PolicyInfo& info) {
  ordered_json m = {{"spec", spec},
                    {"name", info.name},
                    {"source", info.source},
                    {"config", setup.config},
                    {"abi_version", info.abi_version},
                    {"inputs", info.inputs},
                    {"thread_safe", info.thread_safe}};
  if (info.remote) {
    const RemotePolicyInfo& r = *info.remote;
    m["remote"] = {{"protocol", r.protocol},
                   {"address_kind", r.address_kind},
                   {"server_command", r.server_command},
                   {"isolated", r.isolated},
                   {"max_batch", r.max_batch},
                   {"checkpoint", {{"path", r.checkpoint_path}, {"sha256", r.checkpoint_sha256}}}};
  }
  return m;
}

void ignore_isolation(ordered_json& run, ordered_json& now) {
  if (!isolated(run) && !isolated(now)) return;
  without_isolation(run);
  without_isolation(now);
}

}  // namespace s2sim::eval
