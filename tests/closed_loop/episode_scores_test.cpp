// Closed-loop metrics: nuPlan's aggregation, closed-loop PDMS's EP normalisation, and the metric
// values of hand-built episodes.
#include <gtest/gtest.h>

#include <s2sim/closed_loop/episode_runner.h>
#include <s2sim/closed_loop/episode_scores.h>
#include <s2sim/policy/builtin_policies.h>
#include <s2sim/scoring/scene_preparation.h>
#include <s2sim/sim/input_error.h>

#include "episode_scenes.h"

namespace s2sim::closed_loop {
namespace {

TEST(EpisodeScores, NuplanAggregation) {
  NuplanScore s;
  s.speed_limit_compliance = 0.5;
  s.ego_is_comfortable = 0.0;
  EXPECT_DOUBLE_EQ(nuplan_score(s), (5.0 + 5.0 + 4.0 * 0.5 + 0.0) / 16.0);
  s.driving_direction_compliance = 0.5;
  EXPECT_DOUBLE_EQ(nuplan_score(s), 0.5 * 12.0 / 16.0);
  s.no_ego_at_fault_collisions = 0.0;
  EXPECT_DOUBLE_EQ(nuplan_score(s), 0.0);
}

TEST(EpisodeScores, ClosedLoopPdmsNormalisesProgressByThePdmClosedEpisode) {
  scoring::ProposalMetrics agent, reference;
  agent.progress_raw_m = 30.0;
  reference.progress_raw_m = 40.0;
  const scoring::SubScores s = closed_loop_pdms(agent, &reference);
  EXPECT_DOUBLE_EQ(s.ego_progress, 0.75);
  EXPECT_DOUBLE_EQ(s.score, (5.0 * 0.75 + 5.0 + 2.0) / 12.0);
  // PDM-Closed failing a multiplier leaves the agent as its own normaliser.
  reference.no_at_fault_collisions = 0.0;
  EXPECT_DOUBLE_EQ(closed_loop_pdms(agent, &reference).ego_progress, 1.0);
  EXPECT_DOUBLE_EQ(closed_loop_pdms(agent, nullptr).ego_progress, 1.0);
}

struct Scored {
  Episode episode;
  EpisodeScores scores;
};

Scored drive(const test::TestEpisode& e, const std::vector<sim::Pose2>& plan, double horizon_s) {
  const maps::Map& map = test::straight_map();
  test::FixedPlanPolicy policy(plan);
  auto agents = make_log_agents(e.log);
  Scored s;
  s.episode = run_episode({&e.scene, &e.log, &map}, policy, *agents, {.horizon_s = horizon_s});
  const scoring::PreparedScene prepared =
      scoring::prepare_scene(e.scene, map, scoring::ScorerVersion::kNavsimV1);
  s.scores = score_episode(s.episode, {&map, &e.log, &prepared});
  return s;
}

TEST(EpisodeScores, SpeedingIsIntegratedOverTheEpisode) {
  // 21 m/s on AB_1's 20 m/s limit.
  const test::TestEpisode e = test::straight_episode(50.0, 21.0, 5.0);
  std::vector<sim::Pose2> plan;
  for (int i = 1; i <= 8; ++i) plan.push_back({10.5 * i, 0.0, 0.0});
  const Scored s = drive(e, plan, 5.0);
  double integral = 0.0;
  for (int k = 0; k < 50; ++k) integral += std::max(0.0, s.episode.ego[k].vx - 20.0) * 0.1;
  EXPECT_GT(integral, 4.0);
  EXPECT_DOUBLE_EQ(s.scores.nuplan.speed_limit_compliance, 1.0 - integral / (2.23 * 5.0));
  ASSERT_FALSE(s.scores.infractions.empty());
  EXPECT_EQ(s.scores.infractions.front().kind, InfractionKind::kSpeeding);
  EXPECT_EQ(s.scores.infractions.front().time_s, 0.0);
  // Nothing else went wrong: the ego kept its lane, on the route.
  EXPECT_EQ(s.scores.nuplan.drivable_area_compliance, 1.0);
  EXPECT_EQ(s.scores.nuplan.driving_direction_compliance, 1.0);
  EXPECT_EQ(s.scores.pdms_metrics.no_at_fault_collisions, 1.0);
  EXPECT_NEAR(s.scores.nuplan.ego_progress_along_expert_route, 1.0, 1e-2);
}

TEST(EpisodeScores, StoppingWhileTheExpertDrivesOnIsNoProgress) {
  // The expert drives 80 m in 10 s; braking from 8 m/s the ego covers about 9 m.
  const test::TestEpisode e = test::straight_episode(50.0, 8.0, 10.0);
  const Scored s = drive(e, std::vector<sim::Pose2>(8, sim::Pose2{}), 10.0);
  const NuplanScore& nu = s.scores.nuplan;
  EXPECT_NEAR(nu.expert_progress_m, 80.0, 1e-9);
  EXPECT_NEAR(nu.ego_progress_m, s.episode.ego.back().x - 50.0, 1e-9);
  EXPECT_GT(nu.ego_progress_m, 2.0);
  EXPECT_LT(nu.ego_progress_m, 16.0);
  EXPECT_DOUBLE_EQ(nu.ego_progress_along_expert_route, nu.ego_progress_m / 80.0);
  EXPECT_EQ(nu.ego_is_making_progress, 0.0);
  EXPECT_EQ(nu.score, 0.0);
}

}  // namespace
}  // namespace s2sim::closed_loop

namespace s2sim::closed_loop {
namespace {

TEST(EpisodeScores, EpIsProgressRelativeToThePdmClosedEpisode) {
  // Free road, 20 m/s limit: PDM-Closed accelerates from 8 m/s, constant velocity stays at 8.
  const test::TestEpisode e = test::straight_episode(50.0, 8.0, 10.0);
  const maps::Map& map = test::straight_map();
  const scoring::PreparedScene prepared =
      scoring::prepare_scene(e.scene, map, scoring::ScorerVersion::kNavsimV1);
  const EpisodeWorld world{&e.scene, &e.log, &map};
  const EpisodeScoringInputs inputs{&map, &e.log, &prepared};
  const scoring::ProposalMetrics reference =
      pdm_closed_reference(world, *make_log_agents(e.log), {.horizon_s = 10.0}, inputs);
  policy::PolicyConfig config = policy::PolicyConfig::parse({}, "constant_velocity");
  auto cv = policy::make_builtin_policy("constant_velocity", config);
  auto agents = make_background_agents(AgentsMode::kLog, e.log, map);
  const Episode episode = run_episode(world, *cv, *agents, {.horizon_s = 10.0});
  const EpisodeScores scores = score_episode(episode, inputs);
  EXPECT_NEAR(scores.pdms_metrics.progress_raw_m, 80.0, 0.5);
  EXPECT_GT(reference.progress_raw_m, 100.0);
  const scoring::SubScores pdms = closed_loop_pdms(scores.pdms_metrics, &reference);
  EXPECT_DOUBLE_EQ(pdms.ego_progress,
                   scores.pdms_metrics.progress_raw_m / reference.progress_raw_m);
  EXPECT_DOUBLE_EQ(pdms.score, (5.0 * pdms.ego_progress + 5.0 + 2.0) / 12.0);
}

TEST(EpisodeScores, AgentsModeNames) {
  EXPECT_EQ(parse_agents_mode("idm"), AgentsMode::kIdm);
  EXPECT_EQ(agents_mode_name(parse_agents_mode("log")), "log");
  EXPECT_EQ(agents_mode_name(parse_agents_mode("sumo")), "sumo");
  try {
    parse_agents_mode("carla");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "--agents: 'carla' is not one of log, idm, sumo");
  }
  EXPECT_THROW(
      make_background_agents(AgentsMode::kSumo, test::straight_episode(50.0, 8.0, 10.0).log,
                             test::straight_map()),
      std::invalid_argument);
}

}  // namespace
}  // namespace s2sim::closed_loop
