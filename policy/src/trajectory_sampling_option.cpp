#include <charconv>
#include <cmath>
#include <cstdlib>
#include <string_view>

#include <s2sim/policy/plan_validation.h>
#include <s2sim/policy/plugin_policy.h>
#include <s2sim/policy/remote_protocol.h>
#include <s2sim/sim/input_error.h>

namespace s2sim::policy {
namespace {

// The whole of `text` as a double (strtod rounds 1e400 to inf, which the caller rejects).
bool parse_double(const std::string& text, double& value) {
  if (text.empty()) return false;
  char* end = nullptr;
  value = std::strtod(text.c_str(), &end);
  return end == text.c_str() + text.size();
}

}  // namespace

TrajectorySampling trajectory_sampling_option(const std::string& text,
                                              const std::string& policy_spec) {
  const bool remote = policy_spec.rfind("remote", 0) == 0;
  const int max_poses = remote ? remote::kMaxPoses : kPluginTrajectoryCapacity;
  const std::string why_max = remote ? "the remote-policy protocol carries at most " +
                                           std::to_string(remote::kMaxPoses) + " poses"
                                     : "a policy's trajectory buffer holds " +
                                           std::to_string(kPluginTrajectoryCapacity) + " poses";
  const std::string option = "--trajectory-sampling " + text;
  const auto x = text.find('x');
  const std::string_view s(text);
  int poses = 0;
  double interval = 0.0;
  bool ok = x != std::string::npos && x > 0;
  if (ok) {
    const auto [end, ec] = std::from_chars(s.data(), s.data() + x, poses);
    ok = ec == std::errc() && end == s.data() + x &&
         parse_double(std::string(s.substr(x + 1)), interval);
  }
  if (!ok) throw InputError(option + ": expected POSESxINTERVAL such as 8x0.5");
  if (poses < 1 || poses > max_poses) {
    throw InputError(option + ": " + std::to_string(poses) + " poses, expected 1.." +
                     std::to_string(max_poses) + " (" + why_max + ")");
  }
  if (!std::isfinite(interval) || interval < 0.001 || interval > 60.0) {
    throw InputError(option + ": the interval must be between 0.001 and 60 seconds");
  }
  return {poses, interval};
}

}  // namespace s2sim::policy
