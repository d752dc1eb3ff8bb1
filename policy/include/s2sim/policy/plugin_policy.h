#pragma once

#include <memory>
#include <string>

#include <s2sim/policy/policy.h>

namespace s2sim::policy {

// Poses a plugin's plan() may return: the size of the buffer s2sim hands it.
inline constexpr int kPluginTrajectoryCapacity = 256;

// Loads a policy plugin (a shared library exporting s2sim_policy_entry) and creates one policy
// instance with `config`. Refuses, with an InputError naming the path, a library that cannot be
// opened, lacks the entry symbol, was built for another ABI version or with different struct
// sizes, or whose create()/describe() fails.
std::unique_ptr<Policy> load_plugin_policy(const std::string& path, const std::string& config);

}  // namespace s2sim::policy
