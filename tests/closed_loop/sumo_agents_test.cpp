// SUMO background agents: restored at t0 from the scene's re-simulation data, reacting to the
// injected ego (docs/closed_loop.md, "sumo agents").
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <s2sim/closed_loop/episode_runner.h>
#include <s2sim/closed_loop/episode_scores.h>
#include <s2sim/closed_loop/episode_view.h>
#include <s2sim/closed_loop/sumo_agent_pool.h>
#include <s2sim/closed_loop/sumo_agents.h>
#include <s2sim/scenarios/scene_codec.h>
#include <s2sim/scoring/scene_preparation.h>
#include <s2sim/sim/input_error.h>

#include "../support/mined_log.h"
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

bool hit_by(const EpisodeScores& s, const std::string& token) {
  return std::any_of(s.infractions.begin(), s.infractions.end(), [&](const Infraction& i) {
    return i.object_token == token &&
           (i.kind == InfractionKind::kCollision || i.kind == InfractionKind::kAtFaultCollision);
  });
}

// The straight network with two car types: the log's SUMO configuration of the built scenes.
SumoAgentsConfig straight_config() {
  SumoAgentsConfig c;
  c.net_file = std::string(S2SIM_SOURCE_DIR) + "/tests/data/maps/straight.net.xml";
  c.routes_xml =
      "<routes>\n"
      "  <vType id=\"car\" length=\"4.5\" width=\"1.9\" minGap=\"2.5\" accel=\"2.6\" "
      "decel=\"4.5\" sigma=\"0\"/>\n"
      "  <vType id=\"pacifica\" length=\"5.176\" width=\"2.297\" sigma=\"0\"/>\n"
      "</routes>\n";
  c.seed = 7;
  return c;
}

// The ego stands at x = 200 (rear axle) in lane AB_1; a car comes from behind at 10 m/s (as in
// agents_test.cpp, where log agents run into it), with its SUMO state at t0.
test::TestEpisode rear_end_episode() {
  test::TestEpisode e = test::straight_episode(200.0, 0.0, 10.0);
  test::add_log_object(e, "follower", ObjectType::kVehicle, 150.0, test::kLaneY, 10.0);
  e.scene.ego_at_t0 = {"ego", "pacifica", "AB_1", 200.0 + 4.049, 0.0, {"AB", "BC"}, {}};
  e.scene.vehicles_at_t0 = {{"follower", "car", "AB_1", 152.25, 10.0, {"AB", "BC"}, {}}};
  return e;
}

struct StoppedEgoRun {
  Episode episode;
  EpisodeScores scores;
};

StoppedEgoRun run_stopped_ego(const scenarios::Scene& scene, const scenarios::EpisodeLog& log,
                              const maps::Map& map, BackgroundAgents& agents, double horizon_s) {
  auto policy = test::stop_policy();
  StoppedEgoRun r;
  r.episode = run_episode({&scene, &log, &map}, *policy, agents, {.horizon_s = horizon_s});
  const scoring::PreparedScene prepared =
      scoring::prepare_scene(scene, map, scoring::ScorerVersion::kNavsimV1);
  r.scores = score_episode(r.episode, {&map, &log, &prepared});
  return r;
}

TEST(SumoAgents, StopBehindAStoppedEgoOnABuiltScene) {
  const test::TestEpisode e = rear_end_episode();
  const maps::Map& map = test::straight_map();
  SumoAgents agents(e.scene, e.log, map, straight_config());
  EXPECT_TRUE(agents.unrestored().empty());
  const StoppedEgoRun r = run_stopped_ego(e.scene, e.log, map, agents, 10.0);
  EXPECT_FALSE(hit_by(r.scores, "follower"));
  EXPECT_EQ(r.scores.pdms_metrics.no_at_fault_collisions, 1.0);
  // Restored exactly at t0, braking to a stop behind the ego, SUMO's 2.5 m minimum gap apart.
  EXPECT_NEAR(find_agent(r.episode, 0, "follower")->center_global.x, 150.0, 1e-6);
  const AgentState* last = find_agent(r.episode, 100, "follower");
  ASSERT_NE(last, nullptr);
  const double gap_m = (200.0 - 1.127) - (last->center_global.x + 2.25);
  EXPECT_GT(gap_m, 2.0);
  EXPECT_LT(gap_m, 3.5);
  EXPECT_LT(std::hypot(last->vx_mps, last->vy_mps), 0.1);
  EXPECT_NEAR(last->center_global.y, test::kLaneY, 1e-6);
}

TEST(SumoAgents, ReportObjectsSumoCannotRestore) {
  test::TestEpisode e = rear_end_episode();
  test::add_log_object(e, "beyond", ObjectType::kVehicle, 100.0, test::kLaneY, 0.0);
  e.scene.vehicles_at_t0.push_back({"beyond", "car", "AB_1", 600.0, 0.0, {"AB", "BC"}, {}});
  const maps::Map& map = test::straight_map();
  SumoAgents agents(e.scene, e.log, map, straight_config());
  const std::vector<UnrestoredObject> lost = agents.unrestored();
  ASSERT_EQ(lost.size(), 1u);
  EXPECT_EQ(lost[0].token, "beyond");
  EXPECT_NE(lost[0].reason.find("600.00 m on lane AB_1"), std::string::npos) << lost[0].reason;
  // The rest of the episode goes on, and the episode records what is missing.
  const StoppedEgoRun r = run_stopped_ego(e.scene, e.log, map, agents, 1.0);
  ASSERT_EQ(r.episode.unrestored_objects.size(), 1u);
  EXPECT_EQ(find_agent(r.episode, 10, "beyond"), nullptr);
  EXPECT_NE(find_agent(r.episode, 10, "follower"), nullptr);
}

TEST(SumoAgents, OwnTheProcesssSumoWhileTheyLive) {
  const test::TestEpisode e = rear_end_episode();
  {
    SumoAgents agents(e.scene, e.log, test::straight_map(), straight_config());
    scenarios::SumoSessionOptions other;
    other.net_file = straight_config().net_file;
    EXPECT_THROW(scenarios::SumoSession{other}, std::logic_error);
  }
  // Gone with the agents: the next episode starts its own.
  SumoAgents next(e.scene, e.log, test::straight_map(), straight_config());
  EXPECT_EQ(next.current().size(), 1u);
}

TEST(SumoAgents, NameTheSceneWhenTheEgoCannotBeInjected) {
  test::TestEpisode e = rear_end_episode();
  e.scene.ego_at_t0.sumo_type = "no_such_type";
  try {
    SumoAgents agents(e.scene, e.log, test::straight_map(), straight_config());
    FAIL() << "no error";
  } catch (const InputError& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("scene 00112233445566aa: the ego cannot be injected into SUMO: "
                           "vehicle s2sim-ego: SUMO cannot insert it"),
              std::string::npos)
        << message;
  }
}

TEST(SumoAgents, RouteExtendsPastTheLogsEnd) {
  const std::vector<std::string> route = extended_route(test::straight_map(), {"AB"}, 1000.0);
  EXPECT_EQ(route, (std::vector<std::string>{"AB", "BC"}));  // BC ends in a dead end
}

// A mined grid3 log (SUMO traffic with lights, parked cars, pedestrians), once for the suite.
class SumoAgentsOnMinedScenes : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    loaded_ = new maps::LoadedMap(test_support::load_test_map("grid3"));
    scenes_ = new std::vector<scenarios::Scene>(test_support::mine_test_log("grid3", 5, 50.0));
    scenarios::LogSpec log;
    log.name = "grid3-s5";
    log.map_name = "grid3";
    log.net_file = test_support::test_network("grid3");
    log.seed = 5;
    log.duration_s = 50.0;
    config_ = new SumoAgentsConfig(sumo_agents_config(log, loaded_->map));
  }
  static void TearDownTestSuite() {
    delete config_;
    delete scenes_;
    delete loaded_;
  }
  static const maps::Map& map() { return loaded_->map; }
  static inline maps::LoadedMap* loaded_ = nullptr;
  static inline std::vector<scenarios::Scene>* scenes_ = nullptr;
  static inline SumoAgentsConfig* config_ = nullptr;
};

TEST_F(SumoAgentsOnMinedScenes, RestoreTheScenesStateAtT0) {
  ASSERT_GE(scenes_->size(), 10u);
  std::size_t scenes = 0, compared = 0, exact = 0, within = 0, lights = 0;
  double worst_m = 0.0, worst_after_m = 0.0;
  // Every 4th scene: enough distinct t0s and neighbourhoods.
  for (std::size_t i = 0; i < scenes_->size(); i += 4) {
    const scenarios::Scene& scene = (*scenes_)[i];
    const scenarios::EpisodeLog log = scenarios::episode_log_of_scene(scene);
    SumoAgents agents(scene, log, map(), *config_);
    ++scenes;
    // Nothing is lost: what SUMO cannot take as it was is held (a parked car SUMO recorded
    // without its stop) or moved (a pedestrian on a crossing), and reported.
    for (const UnrestoredObject& u : agents.unrestored()) {
      EXPECT_TRUE(u.reason.find("held at its t0 pose") != std::string::npos ||
                  u.reason.find("starts at the beginning of") != std::string::npos)
          << scene.token << ": " << u.token << " " << u.reason;
    }
    std::vector<bool> seen(log.objects.size(), false);
    for (const AgentState& a : agents.current()) {
      seen[a.track] = true;
      const scenarios::ObjectSample& s = log.objects[a.track].samples[scenarios::kCurrentSample];
      ASSERT_TRUE(s.present) << log.objects[a.track].token;
      const double d = std::hypot(a.center_global.x - s.x, a.center_global.y - s.y);
      worst_m = std::max(worst_m, d);
      if (d < 0.05) ++exact;
      // The scene keeps a vehicle's lane and position along it, not its lateral offset within
      // the lane (the sublane model's, mid lane change): at most half a lane.
      EXPECT_LT(d, 1.6) << scene.token << " " << log.objects[a.track].token;
      EXPECT_LT(std::abs(sim::normalize_angle(a.center_global.heading - s.heading)), 0.1);
      if (d < 0.5) ++within;
      ++compared;
    }
    // Every object present at t0 is an agent at t0.
    for (std::size_t t = 0; t < log.objects.size(); ++t) {
      EXPECT_EQ(seen[t], log.objects[t].samples[scenarios::kCurrentSample].present)
          << scene.token << " " << log.objects[t].token;
    }
    // 0.5 s on (the ego standing still), SUMO's objects are still near the log's: SUMO's
    // driver models were driving them in the log too.
    for (int k = 0; k < 5; ++k) {
      agents.step(ego_state_of_sample(log.ego[scenarios::kCurrentSample]));
    }
    for (const AgentState& a : agents.current()) {
      const scenarios::ObjectSample& s =
          log.objects[a.track].samples[scenarios::kCurrentSample + 5];
      if (!s.present || !scenarios::is_agent(log.objects[a.track].type)) continue;
      const double d = std::hypot(a.center_global.x - s.x, a.center_global.y - s.y);
      worst_after_m = std::max(worst_after_m, d);
      EXPECT_LT(d, 1.0) << scene.token << " " << log.objects[a.track].token;
    }
    // Fixed-time lights: SUMO started at t0 shows the log's red/green at t0.
    for (const scenarios::TrafficLightTrack& tl : scene.traffic_lights) {
      const maps::Lane& lane = map().lanes()[*map().find_lane(tl.lane_connector_id)];
      const auto& signals = agents.session().traffic_lights();
      const auto it = std::find_if(signals.begin(), signals.end(),
                                   [&](const auto& l) { return l.id == lane.traffic_light; });
      ASSERT_NE(it, signals.end()) << tl.lane_connector_id;
      const char signal = it->state.at(static_cast<std::size_t>(lane.link_index));
      const bool red = signal == 'r' || signal == 'R' || signal == 'u';
      EXPECT_EQ(red, tl.red[scenarios::kCurrentSample])
          << scene.token << " " << tl.lane_connector_id;
      ++lights;
    }
  }
  EXPECT_GT(compared, 40u);
  EXPECT_GE(static_cast<double>(within), 0.95 * static_cast<double>(compared));
  EXPECT_GT(lights, 0u);
  std::printf(
      "%zu scenes, %zu objects restored, %zu within 5 cm, worst %.3f m (after 0.5 s %.3f m); %zu "
      "lights\n",
      scenes, compared, exact, worst_m, worst_after_m, lights);
}

TEST_F(SumoAgentsOnMinedScenes, StopBehindAStoppedEgoWhereLogAgentsHitIt) {
  // The first scene where a log vehicle drives into the stopped ego from behind.
  for (const scenarios::Scene& scene : *scenes_) {
    const scenarios::EpisodeLog log = scenarios::episode_log_of_scene(scene);
    auto log_agents = make_log_agents(log);
    const StoppedEgoRun replay = run_stopped_ego(scene, log, map(), *log_agents, 5.0);
    const auto hit =
        std::find_if(replay.scores.infractions.begin(), replay.scores.infractions.end(),
                     [](const Infraction& i) { return i.kind == InfractionKind::kCollision; });
    if (hit == replay.scores.infractions.end()) continue;
    SumoAgents sumo(scene, log, map(), *config_);
    const StoppedEgoRun reactive = run_stopped_ego(scene, log, map(), sumo, 5.0);
    EXPECT_FALSE(hit_by(reactive.scores, hit->object_token)) << scene.token;
    EXPECT_EQ(reactive.scores.pdms_metrics.no_at_fault_collisions, 1.0);
    std::printf("scene %s: log agent %s hits the ego at %.1f s; SUMO's stops behind it\n",
                scene.token.c_str(), hit->object_token.c_str(), hit->time_s);
    return;
  }
  FAIL() << "no mined scene where a log agent hits the stopped ego";
}

void expect_same_agents(const Episode& a, const Episode& b) {
  ASSERT_EQ(a.agents.size(), b.agents.size());
  for (std::size_t k = 0; k < a.agents.size(); ++k) {
    ASSERT_EQ(a.agents[k].size(), b.agents[k].size()) << k;
    for (std::size_t j = 0; j < a.agents[k].size(); ++j) {
      EXPECT_EQ(a.agents[k][j].track, b.agents[k][j].track);
      EXPECT_EQ(a.agents[k][j].center_global.x, b.agents[k][j].center_global.x);
      EXPECT_EQ(a.agents[k][j].center_global.y, b.agents[k][j].center_global.y);
      EXPECT_EQ(a.agents[k][j].center_global.heading, b.agents[k][j].center_global.heading);
      EXPECT_EQ(a.agents[k][j].vx_mps, b.agents[k][j].vx_mps);
    }
  }
}

TEST_F(SumoAgentsOnMinedScenes, RunTheSameEpisodeTheSameWay) {
  const scenarios::Scene& scene = (*scenes_)[scenes_->size() / 2];
  const scenarios::EpisodeLog log = scenarios::episode_log_of_scene(scene);
  const auto run_once = [&] {
    SumoAgents agents(scene, log, map(), *config_);
    auto policy = test::stop_policy();
    return run_episode({&scene, &log, &map()}, *policy, agents, {.horizon_s = 5.0});
  };
  expect_same_agents(run_once(), run_once());
}

// Worker processes give the episodes SUMO gives in this process, whichever worker runs which, and
// the states a scene's store keeps (the pool sends scenes through the store's codec).
TEST_F(SumoAgentsOnMinedScenes, PoolWorkersRunEpisodesAsThisProcessDoes) {
  std::vector<scenarios::Scene> scenes;
  for (std::size_t i = 1; i < scenes_->size() && scenes.size() < 3; i += 7) {
    scenes.push_back((*scenes_)[i]);
    scenarios::quantise_for_storage(scenes.back());
  }
  ASSERT_EQ(scenes.size(), 3u);
  std::vector<Episode> in_process;
  std::vector<std::vector<UnrestoredObject>> unrestored;
  for (const scenarios::Scene& scene : scenes) {
    const scenarios::EpisodeLog log = scenarios::episode_log_of_scene(scene);
    SumoAgents agents(scene, log, map(), *config_);
    unrestored.push_back(agents.unrestored());
    auto policy = test::stop_policy();
    in_process.push_back(run_episode({&scene, &log, &map()}, *policy, agents, {.horizon_s = 3.0}));
  }
  int lookups = 0;
  SumoAgentPool pool(2, [&](const scenarios::Scene&) {
    ++lookups;  // in the worker: the parent's count stays 0
    return SumoEpisodeWorld{&map(), config_};
  });
  EXPECT_EQ(pool.processes(), 2);
  // Twice each: a worker's second episode is as its first.
  for (int round = 0; round < 2; ++round) {
    for (std::size_t i = 0; i < scenes.size(); ++i) {
      const scenarios::EpisodeLog log = scenarios::episode_log_of_scene(scenes[i]);
      auto agents = pool.agents_for(scenes[i], round == 0 ? nullptr : &log);
      const std::vector<UnrestoredObject> lost = agents->unrestored();
      ASSERT_EQ(lost.size(), unrestored[i].size());
      for (std::size_t j = 0; j < lost.size(); ++j) {
        EXPECT_EQ(lost[j].token, unrestored[i][j].token);
        EXPECT_EQ(lost[j].reason, unrestored[i][j].reason);
      }
      auto policy = test::stop_policy();
      const Episode e =
          run_episode({&scenes[i], &log, &map()}, *policy, *agents, {.horizon_s = 3.0});
      expect_same_agents(e, in_process[i]);
    }
  }
  EXPECT_EQ(lookups, 0);
}

TEST(SumoAgentPool, InputErrorsOfAWorkerNameTheSceneAndTheWorkerGoesOn) {
  test::TestEpisode bad = rear_end_episode();
  bad.scene.ego_at_t0.sumo_type = "no_such_type";
  const test::TestEpisode good = rear_end_episode();
  const SumoAgentsConfig config = straight_config();
  SumoAgentPool pool(1, [&](const scenarios::Scene&) {
    return SumoEpisodeWorld{&test::straight_map(), &config};
  });
  try {
    pool.agents_for(bad.scene, &bad.log);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("scene 00112233445566aa: the ego cannot be injected"),
              std::string::npos)
        << e.what();
  }
  // The one worker is free again and runs the next episode: the follower stops behind the ego.
  auto agents = pool.agents_for(good.scene, &good.log);
  const StoppedEgoRun r =
      run_stopped_ego(good.scene, good.log, test::straight_map(), *agents, 10.0);
  EXPECT_FALSE(hit_by(r.scores, "follower"));
  EXPECT_LT(find_agent(r.episode, 100, "follower")->vx_mps, 0.1);
}

// SUMO's assertions abort the process on some states: the episode that did it is lost (an
// InputError: the scene is invalid), and the next episode gets a new worker.
TEST(SumoAgentPool, AWorkerThatDiesCostsOnlyItsEpisode) {
  test::TestEpisode doomed = rear_end_episode();
  doomed.scene.token = "00000000000000dd";
  const test::TestEpisode good = rear_end_episode();
  const SumoAgentsConfig config = straight_config();
  SumoAgentPool pool(1, [&](const scenarios::Scene& scene) {
    if (scene.token == "00000000000000dd") ::raise(SIGABRT);
    return SumoEpisodeWorld{&test::straight_map(), &config};
  });
  for (int round = 0; round < 2; ++round) {
    try {
      pool.agents_for(doomed.scene, &doomed.log);
      FAIL() << "no error";
    } catch (const InputError& error) {
      EXPECT_NE(std::string(error.what())
                    .find("ended during the episode: SUMO aborted, exited or crashed"),
                std::string::npos)
          << error.what();
    }
    auto agents = pool.agents_for(good.scene, &good.log);
    const StoppedEgoRun r =
        run_stopped_ego(good.scene, good.log, test::straight_map(), *agents, 10.0);
    EXPECT_FALSE(hit_by(r.scores, "follower"));
  }
}

// SUMO's fatal errors can end the process with exit(): the worker says so on stderr itself
// (before any exit handler it inherited could speak for it) and costs only its episode.
TEST(SumoAgentPool, AWorkerThatSumoExitsSaysSoAndCostsOnlyItsEpisode) {
  test::TestEpisode doomed = rear_end_episode();
  doomed.scene.token = "00000000000000ee";
  const test::TestEpisode good = rear_end_episode();
  const SumoAgentsConfig config = straight_config();
  testing::internal::CaptureStderr();  // before the pool forks: its workers inherit stderr
  std::string error_text;
  {
    SumoAgentPool pool(1, [&](const scenarios::Scene& scene) {
      if (scene.token == "00000000000000ee") std::exit(7);
      return SumoEpisodeWorld{&test::straight_map(), &config};
    });
    try {
      pool.agents_for(doomed.scene, &doomed.log);
    } catch (const InputError& error) {
      error_text = error.what();
    }
    auto agents = pool.agents_for(good.scene, &good.log);
    const StoppedEgoRun r =
        run_stopped_ego(good.scene, good.log, test::straight_map(), *agents, 10.0);
    EXPECT_FALSE(hit_by(r.scores, "follower"));
  }
  const std::string err = testing::internal::GetCapturedStderr();
  EXPECT_NE(error_text.find("ended during the episode"), std::string::npos) << error_text;
  EXPECT_NE(err.find("s2sim: SUMO called exit(7) in the sumo agents worker process (pid "),
            std::string::npos)
      << err;
  EXPECT_NE(err.find("the episode it was running is lost"), std::string::npos) << err;
}

}  // namespace
}  // namespace s2sim::closed_loop
