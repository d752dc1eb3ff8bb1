// Sanity anchors on real scenes: one SUMO log on the grid3 test network, mined as for a split,
// every scene prepared as NAVSIM's metric cache and scored. The human scores about 1 where
// nothing fails; standing still scores exactly 7/12 in v1 where PDM-Closed moves; an exported
// scoring case scores exactly like the prepared scene.
#include <array>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <s2sim/maps/map_store.h>
#include <s2sim/scenarios/split_generation.h>
#include <s2sim/scoring/scene_difficulty.h>
#include <s2sim/scoring/scene_preparation.h>
#include <s2sim/scoring/scene_scorer.h>
#include <s2sim/scoring/scoring_case.h>

namespace s2sim::scoring {
namespace {

constexpr auto kV1 = ScorerVersion::kNavsimV1;
constexpr auto kV2 = ScorerVersion::kNavsimV2;

class StoredScenes : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    const std::string net = std::string(S2SIM_SOURCE_DIR) + "/tests/data/maps/grid3.net.xml";
    scenarios::LogSpec log;
    log.name = "grid3-s7";
    log.map_name = "grid3";
    log.net_file = net;
    log.seed = 7;
    log.duration_s = 60.0;
    scenarios::MiningSettings mining;
    mining.warmup_s = 30.0;
    scenes_ = new std::vector<scenarios::Scene>(scenarios::generate_log_scenes(log, mining));
    maps::LoadOptions options;
    options.use_cache = false;
    map_ = new maps::LoadedMap(maps::load_map(net, options));
  }
  static void TearDownTestSuite() {
    delete scenes_;
    delete map_;
  }
  static const std::vector<scenarios::Scene>& scenes() { return *scenes_; }
  static const maps::Map& map() { return map_->map; }

  static std::vector<scenarios::Scene>* scenes_;
  static maps::LoadedMap* map_;
};
std::vector<scenarios::Scene>* StoredScenes::scenes_ = nullptr;
maps::LoadedMap* StoredScenes::map_ = nullptr;

RelativeTrajectory standing_still() {
  RelativeTrajectory t;
  t.poses.assign(8, sim::Pose2{0.0, 0.0, 0.0});
  return t;
}

TEST_F(StoredScenes, EverySceneIsPrepared) {
  ASSERT_GE(scenes().size(), 30u);
  for (const scenarios::Scene& s : scenes()) {
    for (const auto version : {kV1, kV2}) {
      const PreparedScene p = prepare_scene(s, map(), version);
      EXPECT_EQ(p.context.objects.size(), 51u);
      EXPECT_EQ(p.context.pdm_closed_trajectory.size(), 51u);
      EXPECT_GE(p.context.centerline.size(), 2u);
      EXPECT_EQ(p.centerline_speed_limits_mps.size(), p.context.centerline.size());
      for (const double v : p.centerline_speed_limits_mps) EXPECT_GT(v, 0.0);
    }
  }
}

TEST_F(StoredScenes, TheHumanScoresAboutOneWhereNothingFails) {
  int clean = 0;
  double score_sum = 0.0, min_score = 1.0;
  for (const scenarios::Scene& s : scenes()) {
    const PreparedScene p = prepare_scene(s, map(), kV1);
    const SceneScorer scorer(p.context, kV1, p.drivable_map, p.context.pdm_closed_trajectory);
    const SubScores h = scorer.score(p.context.human_trajectory).final;
    if (h.no_at_fault_collisions < 1 || h.drivable_area_compliance < 1 ||
        h.time_to_collision_within_bound < 1 || h.comfort < 1) {
      continue;
    }
    ++clean;
    score_sum += h.score;
    min_score = std::min(min_score, h.score);
  }
  ASSERT_GE(clean, static_cast<int>(scenes().size()) / 2);
  // Only progress can cost the human: a scene where it waits while PDM-Closed creeps forward
  // gives 7/12, the rest are close to 1.
  EXPECT_GE(min_score, 7.0 / 12.0 - 1e-12);
  EXPECT_GT(score_sum / clean, 0.95) << clean << " clean scenes";
}

TEST_F(StoredScenes, StandingStillScoresSevenTwelfthsWherePdmClosedMovesAndOneWhereItWaits) {
  int standing = 0;
  for (const scenarios::Scene& s : scenes()) {
    if (s.ego[scenarios::kCurrentSample].vx != 0.0) continue;
    ++standing;
    const PreparedScene p = prepare_scene(s, map(), kV1);
    const SceneScorer scorer(p.context, kV1, p.drivable_map, p.context.pdm_closed_trajectory);
    const SceneScorer::Result r = scorer.score(standing_still());
    const SubScores& stop = r.final;
    // A stopped ego is never at fault, never has a TTC problem and is comfortable.
    EXPECT_EQ(stop.no_at_fault_collisions, 1.0) << s.token;
    EXPECT_EQ(stop.time_to_collision_within_bound, 1.0) << s.token;
    EXPECT_EQ(stop.comfort, 1.0) << s.token;
    // (The logged acceleration at t0 may move it by millimetres.)
    for (const sim::EgoState& e : r.simulated) {
      EXPECT_NEAR(std::hypot(e.x - p.context.ego.x, e.y - p.context.ego.y), 0.0, 0.01) << s.token;
    }
    if (stop.drivable_area_compliance == 0.0) {
      EXPECT_EQ(stop.score, 0.0);
      continue;
    }
    const ProposalMetrics& pdm = scorer.reference_metrics();
    const double pdm_progress =
        pdm.progress_raw_m * pdm.no_at_fault_collisions * pdm.drivable_area_compliance;
    if (pdm_progress > 5.0) {
      EXPECT_EQ(stop.ego_progress, 0.0) << s.token;
      EXPECT_DOUBLE_EQ(stop.score, 7.0 / 12.0) << s.token;
    } else {
      EXPECT_EQ(stop.score, 1.0) << s.token;  // below 5 m EP is 1
    }
  }
  EXPECT_GT(standing, 0);
  // Standing SUMO egos wait at red lights or in queues, where PDM-Closed waits too, so this log
  // may have no 7/12 case; tests/policy/evaluation_test.cpp anchors 7/12 on a hand-built scene.
}

TEST_F(StoredScenes, AnExportedCaseScoresExactlyLikeThePreparedScene) {
  for (std::size_t i = 0; i < scenes().size(); i += 5) {
    const scenarios::Scene& s = scenes()[i];
    for (const auto version : {kV1, kV2}) {
      const PreparedScene p = prepare_scene(s, map(), version);
      const SceneScorer prepared(p.context, version, p.drivable_map,
                                 p.context.pdm_closed_trajectory);
      const nlohmann::json doc =
          scoring_case_json(p.context, p.context.human_trajectory, "", version);
      const ScoringCase back = parse_scoring_case(nlohmann::json::parse(doc.dump()), "case.json");
      EXPECT_EQ(back.prepared_for, version);
      const SceneScorer from_case(back.context, version);
      for (const double scale : {1.0, 0.6, 1.3}) {
        RelativeTrajectory t = p.context.human_trajectory;
        for (auto& q : t.poses) {
          q.x *= scale;
          q.y *= scale;
        }
        const SceneScorer::Result a = prepared.score(t), b = from_case.score(t);
        EXPECT_EQ(a.final.score, b.final.score) << s.token;
        EXPECT_EQ(a.final.ego_progress, b.final.ego_progress) << s.token;
        EXPECT_EQ(a.scorer.score, b.scorer.score) << s.token;
        EXPECT_EQ(a.final.no_at_fault_collisions, b.final.no_at_fault_collisions) << s.token;
        EXPECT_EQ(a.final.drivable_area_compliance, b.final.drivable_area_compliance) << s.token;
        EXPECT_EQ(a.final.traffic_light_compliance, b.final.traffic_light_compliance) << s.token;
        EXPECT_EQ(a.final.lane_keeping, b.final.lane_keeping) << s.token;
      }
    }
  }
}

TEST_F(StoredScenes, DifficultyFilteringDropsUnsolvableAndTrivialScenes) {
  DifficultyThresholds t;  // navsim-v1, human < 0.8 or constant velocity > 0.8 dropped
  std::array<int, 4> counts{};
  for (const scenarios::Scene& s : scenes()) {
    const DifficultyAssessment a = assess_difficulty(s, map(), t);
    ++counts[static_cast<std::size_t>(a.verdict)];
    ASSERT_NE(a.verdict, DifficultyVerdict::kUnpreparable) << a.reason;
    EXPECT_EQ(a.verdict == DifficultyVerdict::kHumanFails, a.human_score < 0.8) << s.token;
    EXPECT_EQ(a.verdict == DifficultyVerdict::kTrivial,
              a.human_score >= 0.8 && a.constant_velocity_score > 0.8)
        << s.token;
    // The scores are the scorer's for those two trajectories.
    const PreparedScene p = prepare_scene(s, map(), kV1);
    const SceneScorer scorer(p.context, kV1, p.drivable_map, p.context.pdm_closed_trajectory);
    EXPECT_EQ(a.human_score, scorer.score(p.context.human_trajectory).final.score);
  }
  std::printf("difficulty on %zu grid3 scenes: kept %d, human fails %d, trivial %d\n",
              scenes().size(), counts[0], counts[2], counts[3]);
  EXPECT_GT(counts[0], 0);
  EXPECT_GT(counts[2], 0);
  EXPECT_GT(counts[3], 0);
  // A stricter split keeps fewer.
  t.min_human_score = 0.95;
  t.max_constant_velocity_score = 0.5;
  int kept = 0;
  for (const scenarios::Scene& s : scenes()) {
    kept += assess_difficulty(s, map(), t).verdict == DifficultyVerdict::kKept ? 1 : 0;
  }
  EXPECT_LT(kept, counts[0]);
}

TEST(ConstantVelocityOnStoredScenes, NavsimsFloat32Poses) {
  const RelativeTrajectory a = constant_velocity_trajectory(10.0, 0.0);
  ASSERT_EQ(a.poses.size(), 8u);
  for (int i = 0; i < 8; ++i) EXPECT_EQ(a.poses[i].x, 5.0 * (i + 1));
  EXPECT_EQ(a.interval_s, 0.5);
  // 3.3 m/s is not a float: the speed and every pose are rounded to float32 as NAVSIM does.
  const RelativeTrajectory b = constant_velocity_trajectory(3.3, 0.4);
  const float vx = 3.3f, vy = 0.4f;
  const double speed = std::sqrt(static_cast<double>(vx * vx + vy * vy));
  EXPECT_EQ(b.poses[2].x, static_cast<double>(static_cast<float>(3 * 0.5 * speed)));
  EXPECT_NE(b.poses[2].x, 3 * 0.5 * std::hypot(3.3, 0.4));
  EXPECT_EQ(b.poses[2].y, 0.0);
}

}  // namespace
}  // namespace s2sim::scoring
