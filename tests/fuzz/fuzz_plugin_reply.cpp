// A plugin's plan (what S2simTrajectory carries back from plan()), checked by plan_problem and,
// when it passes, scored on a fixed scoring case as the evaluation runner does. Input: uint32
// num_poses (at most the buffer s2sim hands a plugin, kPluginTrajectoryCapacity), double
// interval_s, then x, y, heading doubles per pose (missing bytes read as 0).

#include <algorithm>
#include <cstring>
#include <memory>

#include <s2sim/policy/plan_validation.h>
#include <s2sim/policy/plugin_policy.h>
#include <s2sim/scoring/scene_scorer.h>
#include <s2sim/scoring/scoring_case.h>

#include "fuzz_support.h"

namespace {

const s2sim::scoring::SceneScorer& scorer() {
  static const auto sc = s2sim::scoring::read_scoring_case(
      std::string(S2SIM_SOURCE_DIR) + "/tests/fuzz/scoring_case/001_sanity_follow_pdm_empty.json");
  static const s2sim::scoring::SceneScorer instance(sc.context,
                                                    s2sim::scoring::ScorerVersion::kNavsimV1);
  return instance;
}

double read_double(const std::uint8_t* data, std::size_t size, std::size_t& offset) {
  double v = 0.0;
  if (offset + sizeof v <= size) std::memcpy(&v, data + offset, sizeof v);
  offset += sizeof v;
  return v;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  constexpr auto kCapacity = static_cast<std::uint32_t>(s2sim::policy::kPluginTrajectoryCapacity);
  if (size < sizeof(std::uint32_t)) return 0;
  std::uint32_t num_poses = 0;
  std::memcpy(&num_poses, data, sizeof num_poses);
  num_poses = std::min(num_poses, kCapacity);
  std::size_t offset = sizeof num_poses;
  s2sim::policy::Plan plan;
  plan.interval_s = read_double(data, size, offset);
  for (std::uint32_t i = 0; i < num_poses; ++i) {
    const double x = read_double(data, size, offset);
    const double y = read_double(data, size, offset);
    const double heading = read_double(data, size, offset);
    plan.poses.push_back({x, y, heading});
  }
  if (s2sim::policy::plan_problem(plan, s2sim::policy::TrajectorySampling{})) return 0;
  const auto result = scorer().score({plan.interval_s, plan.poses});
  (void)result;
  return 0;
}
