#pragma once

#include <optional>
#include <string>

#include <s2sim/policy/observation.h>

namespace s2sim::policy {

// The trajectory sampling an evaluation expects from every policy (NAVSIM: 8 poses at 0.5 s).
struct TrajectorySampling {
  int num_poses = 8;
  double interval_s = 0.5;
};

// Why a plan cannot be scored, or nullopt if it can: wrong number of poses, another interval,
// or a non-finite value (the message names the pose and the field).
std::optional<std::string> plan_problem(const Plan& plan, const TrajectorySampling& expected);

// The value of `--trajectory-sampling POSESxINTERVAL` for the policy `policy_spec` (a built-in,
// plugin or remote spec): at most as many poses as that policy can hand back (more would make
// every scene invalid), the interval a finite number of seconds in [0.001, 60]. Throws
// InputError naming the option and the limit.
TrajectorySampling trajectory_sampling_option(const std::string& text,
                                              const std::string& policy_spec);

}  // namespace s2sim::policy
