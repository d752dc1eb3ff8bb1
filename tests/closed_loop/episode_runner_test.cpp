// The episode loop on hand-built scenes: one plan reproduces the NAVSIM v1 rollout exactly, the
// policy is asked once per replanning period, and the horizon stops where the log does.
#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include <s2sim/closed_loop/episode_runner.h>
#include <s2sim/policy/builtin_policies.h>
#include <s2sim/policy/plugin_abi.h>
#include <s2sim/scoring/scene_preparation.h>
#include <s2sim/scoring/scene_scorer.h>
#include <s2sim/sim/input_error.h>

#include "episode_scenes.h"

namespace s2sim::closed_loop {
namespace {

using test::FixedPlanPolicy;
using test::straight_episode;

// A gentle curve to the left: exercises the lateral LQR, not only the longitudinal one.
std::vector<sim::Pose2> curving_plan() {
  std::vector<sim::Pose2> poses;
  for (int i = 1; i <= 8; ++i) poses.push_back({4.2 * i, 0.04 * i * i, 0.02 * i});
  return poses;
}

TEST(EpisodeRunner, OnePlanOverFourSecondsIsTheNavsimV1Rollout) {
  test::TestEpisode e = straight_episode(100.0, 8.0, 15.0, 0.5);
  test::add_log_object(e, "ahead", scenarios::ObjectType::kVehicle, 140.0, test::kLaneY, 8.0);
  const maps::Map& map = test::straight_map();
  FixedPlanPolicy policy(curving_plan());
  auto agents = make_log_agents(e.log);
  const Episode episode = run_episode({&e.scene, &e.log, &map}, policy, *agents,
                                      {.horizon_s = 4.0, .replan_period_s = 4.0});
  ASSERT_EQ(policy.calls, 1);
  ASSERT_EQ(episode.ego.size(), 41u);

  const auto v1 = scoring::ScorerVersion::kNavsimV1;
  const scoring::PreparedScene prepared = scoring::prepare_scene(e.scene, map, v1);
  const scoring::SceneScorer scorer(prepared.context, v1, prepared.drivable_map,
                                    prepared.context.pdm_closed_trajectory);
  const scoring::SceneScorer::Result scored = scorer.score({0.5, curving_plan()});
  ASSERT_EQ(scored.simulated.size(), 41u);
  for (std::size_t k = 0; k < 41; ++k) {
    const auto a = episode.ego[k].as_array();
    const auto b = scored.simulated[k].as_array();
    for (std::size_t f = 0; f < a.size(); ++f) {
      EXPECT_EQ(a[f], b[f]) << "state " << k << " field " << f;
    }
  }
  // The plan curves left: the rollout ends well left of the lane centre, turned left.
  EXPECT_GT(episode.ego.back().y, test::kLaneY + 1.0);
  EXPECT_GT(episode.ego.back().heading, 0.05);
  ASSERT_EQ(episode.plans.size(), 1u);
  EXPECT_DOUBLE_EQ(episode.plans[0].poses_global[0].x, 100.0 + 4.2);
  EXPECT_DOUBLE_EQ(episode.plans[0].poses_global[0].y, test::kLaneY + 0.04);
}

TEST(EpisodeRunner, AsksThePolicyOncePerReplanningPeriod) {
  const test::TestEpisode e = straight_episode(100.0, 8.0, 15.0);
  const maps::Map& map = test::straight_map();
  std::vector<sim::Pose2> ahead;
  for (int i = 1; i <= 8; ++i) ahead.push_back({4.0 * i, 0.0, 0.0});
  for (const auto& [period, calls] : {std::pair{0.5, 30}, std::pair{0.1, 150}}) {
    FixedPlanPolicy policy(ahead);
    auto agents = make_log_agents(e.log);
    const Episode episode = run_episode({&e.scene, &e.log, &map}, policy, *agents,
                                        {.horizon_s = 15.0, .replan_period_s = period});
    EXPECT_EQ(policy.calls, calls) << period;
    EXPECT_EQ(episode.plans.size(), static_cast<std::size_t>(calls));
    EXPECT_EQ(episode.ego.size(), 151u);
    // Each observation is stamped with the time it was taken at.
    EXPECT_EQ(policy.timestamps_us[1] - policy.timestamps_us[0],
              static_cast<std::int64_t>(period * 1e6 + 0.5));
    EXPECT_EQ(episode.plans.back().step, 150 - static_cast<int>(period * 10 + 0.5));
  }
}

TEST(EpisodeRunner, HorizonIsCutToTheLog) {
  const test::TestEpisode e = straight_episode(100.0, 8.0, 5.0);
  const scenarios::EpisodeLog log = scenarios::episode_log_of_scene(e.scene);
  ASSERT_DOUBLE_EQ(log.horizon_s(), 5.0);
  const maps::Map& map = test::straight_map();
  FixedPlanPolicy policy({{4.0, 0.0, 0.0}, {8.0, 0.0, 0.0}});
  auto agents = make_log_agents(log);
  const Episode episode = run_episode({&e.scene, &log, &map}, policy, *agents, {});
  EXPECT_DOUBLE_EQ(episode.settings.horizon_s, 5.0);
  EXPECT_EQ(episode.num_steps(), 50);
  EXPECT_EQ(policy.calls, 10);
  EXPECT_EQ(episode.agents.size(), 51u);
}

TEST(EpisodeRunner, RefusesReplanningPeriodsTheTrackerCannotServe) {
  const test::TestEpisode e = straight_episode(100.0, 8.0, 15.0);
  const auto message = [&](double replan) {
    try {
      effective_settings({.horizon_s = 15.0, .replan_period_s = replan}, e.log);
    } catch (const InputError& error) {
      return std::string(error.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message(0.25),
            "closed loop: --replan must be a multiple of 0.1 s in [0.1, 4] s, got 0.25 s");
  EXPECT_EQ(message(4.5),
            "closed loop: --replan must be a multiple of 0.1 s in [0.1, 4] s, got 4.5 s");
  EXPECT_EQ(message(4.0), "no error");
}

TEST(EpisodeRunner, ObservationsSeeTheSimulatedEgoNotTheLog) {
  // The log drives on at 8 m/s; the ego is told to stop. At the second planning step (0.5 s) the
  // current speed the policy sees must be the simulated one, below the log's.
  const test::TestEpisode e = straight_episode(100.0, 8.0, 15.0);
  const maps::Map& map = test::straight_map();
  struct SpeedProbe final : policy::Policy {
    SpeedProbe() { info_.name = "probe"; }
    policy::PolicyInfo info_;
    std::vector<double> speeds;
    const policy::PolicyInfo& info() const override { return info_; }
    policy::Plan plan(const policy::Observation& obs) override {
      speeds.push_back(obs.ego_history[3].vx);
      return {std::vector<sim::Pose2>(8, sim::Pose2{}), 0.5};
    }
  } probe;
  auto agents = make_log_agents(e.log);
  run_episode({&e.scene, &e.log, &map}, probe, *agents, {.horizon_s = 1.0});
  ASSERT_EQ(probe.speeds.size(), 2u);
  EXPECT_FLOAT_EQ(probe.speeds[0], 8.0f);
  EXPECT_LT(probe.speeds[1], 7.0);
}

TEST(EpisodeRunner, AnEgoThatStraysFromItsRouteKeepsGettingACentreline) {
  // A privileged policy that keeps veering right is after 3.5 s more than 5 m (the stored
  // scenes' limit) from its route; the re-centred scenes are still prepared, so every
  // replan sees the route centreline and the episode runs its full length.
  const test::TestEpisode e = straight_episode(100.0, 8.0, 15.0);
  const maps::Map& map = test::straight_map();
  struct Veering final : policy::Policy {
    Veering() {
      info_.name = "veering";
      info_.inputs = S2SIM_INPUT_PRIVILEGED_MAP;
    }
    policy::PolicyInfo info_;
    std::vector<double> centreline_distances_m;
    const policy::PolicyInfo& info() const override { return info_; }
    policy::Plan plan(const policy::Observation& obs) override {
      // The centreline is in the ego frame: its nearest point's distance is the ego's offset.
      double nearest = 1e9;
      const std::vector<double>& xy = obs.map.value().centerline_xy;
      for (std::size_t i = 0; i + 1 < xy.size(); i += 2) {
        nearest = std::min(nearest, std::hypot(xy[i], xy[i + 1]));
      }
      centreline_distances_m.push_back(nearest);
      std::vector<sim::Pose2> poses;
      for (int i = 1; i <= 8; ++i) poses.push_back({4.0 * i, -0.5 * i, -0.12});
      return {poses, 0.5};
    }
  } veering;
  auto agents = make_log_agents(e.log);
  const Episode episode =
      run_episode({&e.scene, &e.log, &map}, veering, *agents, {.horizon_s = 6.0});
  ASSERT_EQ(episode.num_steps(), 60);
  ASSERT_EQ(veering.centreline_distances_m.size(), 12u);
  EXPECT_LT(veering.centreline_distances_m.front(), 0.5);
  EXPECT_GT(veering.centreline_distances_m.back(), 10.0);
  EXPECT_LT(episode.ego.back().y, test::kLaneY - 12.0);
}

}  // namespace
}  // namespace s2sim::closed_loop

namespace s2sim::closed_loop {
namespace {

std::unique_ptr<policy::Policy> builtin(const std::string& name) {
  policy::PolicyConfig config = policy::PolicyConfig::parse({}, name);
  return policy::make_builtin_policy(name, config);
}

TEST(EpisodeRunner, HumanTracksTheLogFromTheSimulatedState) {
  const test::TestEpisode e = straight_episode(100.0, 8.0, 15.0);
  const maps::Map& map = test::straight_map();
  auto human = builtin("human");
  auto agents = make_log_agents(e.log);
  const Episode episode = run_episode({&e.scene, &e.log, &map}, *human, *agents, {});
  ASSERT_EQ(episode.num_steps(), 150);
  // At 10 s the log is at x = 180, driving 8 m/s. (In the last 4 s the plans run into the log's
  // end, where the logged future is held: the human then brakes towards the last logged pose.)
  const sim::EgoState& at_10s = episode.ego[100];
  EXPECT_NEAR(at_10s.x, 180.0, 0.1);
  EXPECT_NEAR(at_10s.vx, 8.0, 0.05);
  EXPECT_NEAR(at_10s.y, test::kLaneY, 1e-6);
  EXPECT_LT(episode.ego.back().x, 220.0);
}

TEST(EpisodeRunner, PdmClosedPlansFromEveryCurrentState) {
  // A car stands in the lane 60 m ahead: PDM-Closed, replanned every 0.5 s from the simulated
  // state, stops behind it.
  test::TestEpisode e = straight_episode(100.0, 8.0, 10.0);
  test::add_log_object(e, "parked", scenarios::ObjectType::kVehicle, 165.0, test::kLaneY, 0.0);
  const maps::Map& map = test::straight_map();
  auto pdm = builtin("pdm_closed");
  auto agents = make_log_agents(e.log);
  const Episode episode = run_episode({&e.scene, &e.log, &map}, *pdm, *agents, {});
  ASSERT_EQ(episode.plans.size(), 20u);
  const double front_x = episode.ego.back().x + 4.049;
  EXPECT_LT(front_x, 165.0 - 2.25);
  EXPECT_GT(front_x, 140.0);
  EXPECT_LT(episode.ego.back().vx, 0.5);
}

}  // namespace
}  // namespace s2sim::closed_loop
