// Background agents: log replay ignores the ego, IDM agents react to it (nuPlan CLS-NR / CLS-R).
#include <algorithm>

#include <gtest/gtest.h>

#include <s2sim/closed_loop/episode_runner.h>
#include <s2sim/closed_loop/episode_scores.h>
#include <s2sim/closed_loop/episode_view.h>
#include <s2sim/scoring/scene_preparation.h>

#include "episode_scenes.h"

namespace s2sim::closed_loop {
namespace {

using scenarios::ObjectType;

const AgentState* find_agent(const Episode& e, int step, const std::string& token) {
  for (const AgentState& a : e.agents[static_cast<std::size_t>(step)]) {
    if (e.agent_tracks[a.track].token == token) return &a;
  }
  return nullptr;
}

// The ego stands at x = 200 (rear axle) in lane AB_1; a car comes from behind at 10 m/s.
test::TestEpisode rear_end_episode() {
  test::TestEpisode e = test::straight_episode(200.0, 0.0, 10.0);
  test::add_log_object(e, "follower", ObjectType::kVehicle, 150.0, test::kLaneY, 10.0);
  return e;
}

std::unique_ptr<BackgroundAgents> agents_of(AgentsMode mode, const test::TestEpisode& e) {
  if (mode == AgentsMode::kLog) return make_log_agents(e.log);
  return make_idm_agents(e.log, test::straight_map(),
                         ego_state_of_sample(e.log.ego[scenarios::kCurrentSample]));
}

struct AgentRun {
  Episode episode;
  EpisodeScores scores;
};

AgentRun run(AgentsMode mode, const test::TestEpisode& e, double horizon_s = 10.0) {
  const maps::Map& map = test::straight_map();
  auto policy = test::stop_policy();
  auto agents = agents_of(mode, e);
  AgentRun r;
  r.episode = run_episode({&e.scene, &e.log, &map}, *policy, *agents, {.horizon_s = horizon_s});
  const scoring::PreparedScene prepared =
      scoring::prepare_scene(e.scene, map, scoring::ScorerVersion::kNavsimV1);
  r.scores = score_episode(r.episode, {&map, &e.log, &prepared});
  return r;
}

TEST(Agents, LogAgentsRunIntoAStoppedEgoWhoIsNotAtFault) {
  const AgentRun r = run(AgentsMode::kLog, rear_end_episode());
  // The follower's front (x + 2.25) reaches the ego's rear bumper (200 - 1.127) after 4.66 s.
  ASSERT_FALSE(r.scores.infractions.empty());
  const Infraction& hit = r.scores.infractions.front();
  EXPECT_EQ(hit.kind, InfractionKind::kCollision);
  EXPECT_EQ(hit.object_token, "follower");
  EXPECT_NEAR(hit.time_s, 4.7, 1e-9);
  EXPECT_NEAR(hit.x_m, 200.0, 1e-3);
  for (const Infraction& i : r.scores.infractions)
    EXPECT_NE(i.kind, InfractionKind::kAtFaultCollision);
  EXPECT_EQ(r.scores.pdms_metrics.no_at_fault_collisions, 1.0);
  EXPECT_EQ(r.scores.nuplan.no_ego_at_fault_collisions, 1.0);
  // Log replay drives straight through the ego.
  EXPECT_NEAR(find_agent(r.episode, 100, "follower")->center_global.x, 250.0, 1e-9);
}

TEST(Agents, IdmAgentsStopBehindAStoppedEgo) {
  const AgentRun r = run(AgentsMode::kIdm, rear_end_episode());
  for (const Infraction& i : r.scores.infractions) {
    EXPECT_NE(i.kind, InfractionKind::kCollision) << i.time_s;
    EXPECT_NE(i.kind, InfractionKind::kAtFaultCollision) << i.time_s;
  }
  // IDM closes in on a standing leader asymptotically: always slowing, never closer than the
  // 1 m minimum gap, nearly at rest after 10 s.
  double previous_speed = 10.0;
  for (int k = 1; k <= 100; ++k) {
    const AgentState* a = find_agent(r.episode, k, "follower");
    ASSERT_NE(a, nullptr);
    EXPECT_LE(a->vx_mps, previous_speed) << k;
    previous_speed = a->vx_mps;
    EXPECT_GT((200.0 - 1.127) - (a->center_global.x + 2.25), 1.0) << k;
  }
  const AgentState* last = find_agent(r.episode, 100, "follower");
  ASSERT_NE(last, nullptr);
  const double gap_m = (200.0 - 1.127) - (last->center_global.x + 2.25);
  EXPECT_GT(gap_m, 3.0);
  EXPECT_LT(gap_m, 4.0);
  EXPECT_LT(std::hypot(last->vx_mps, last->vy_mps), 1.0);
  EXPECT_NEAR(last->center_global.y, test::kLaneY, 1e-9);  // on its lane's baseline
}

TEST(Agents, IdmAgentsAreTheVehiclesOfT0OnLanes) {
  test::TestEpisode e = test::straight_episode(200.0, 0.0, 3.0);
  test::add_log_object(e, "overlapping", ObjectType::kVehicle, 203.0, test::kLaneY, 0.0);
  test::add_log_object(e, "walker", ObjectType::kPedestrian, 210.0, -4.2, 1.0, 0.5, 0.5);
  test::add_log_object(e, "cyclist", ObjectType::kBicycle, 190.0, -1.0, 4.0, 1.8, 0.6);
  test::add_log_object(e, "far", ObjectType::kVehicle, 320.0, test::kLaneY, 1.0);
  test::add_log_object(e, "late", ObjectType::kVehicle, 170.0, test::kLaneY, 1.0);
  for (int i = 0; i <= scenarios::kCurrentSample; ++i) {
    e.log.objects.back().samples[static_cast<std::size_t>(i)].present = false;
  }
  const AgentRun r = run(AgentsMode::kIdm, e, 3.0);
  EXPECT_EQ(find_agent(r.episode, 0, "overlapping"), nullptr);  // its box meets the ego's
  EXPECT_EQ(find_agent(r.episode, 0, "cyclist"), nullptr);      // neither agent nor open loop
  EXPECT_EQ(find_agent(r.episode, 20, "late"), nullptr);        // appears after t0
  ASSERT_NE(find_agent(r.episode, 0, "far"), nullptr);
  EXPECT_EQ(find_agent(r.episode, 1, "far"), nullptr);  // 118.5 m from the ego centre
  const AgentState* walker = find_agent(r.episode, 30, "walker");
  ASSERT_NE(walker, nullptr);
  EXPECT_DOUBLE_EQ(walker->center_global.x, 213.0);  // replayed as logged
}

TEST(Agents, IdmAgentsStopAtTheStopLineOfARedConnector) {
  for (const bool red : {true, false}) {
    // The ego stands behind; agents stay within 100 m of it.
    test::TestEpisode e = test::straight_episode(420.0, 0.0, 10.0);
    test::add_log_object(e, "car", ObjectType::kVehicle, 440.0, test::kLaneY, 10.0);
    if (red) {
      scenarios::EpisodeTrafficLightTrack light;
      light.lane_connector_id = ":B_0_0";
      light.red.assign(e.log.ego.size(), 1);
      e.log.traffic_lights.push_back(light);
    }
    const AgentRun r = run(AgentsMode::kIdm, e, 10.0);
    const AgentState* car = find_agent(r.episode, red ? 100 : 60, "car");
    ASSERT_NE(car, nullptr);
    const double front_x = car->center_global.x + 2.25;
    if (red) {
      EXPECT_LT(front_x, 498.5);  // the connector starts at x = 498.5
      EXPECT_GT(front_x, 490.0);
      EXPECT_LT(car->vx_mps, 0.5);
    } else {
      EXPECT_GT(front_x, 505.0);
    }
  }
}

}  // namespace
}  // namespace s2sim::closed_loop
