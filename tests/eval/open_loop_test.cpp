#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include <s2sim/eval/open_loop.h>
#include <s2sim/scenarios/scene_codec.h>
#include <s2sim/scenarios/scene_store.h>
#include <s2sim/sim/input_error.h>

#include "../scenarios/test_scenes.h"

namespace s2sim::eval {
namespace {

namespace fs = std::filesystem;
using scenarios::Scene;

using scenarios::testing::TempDir;

std::string read(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// A scene on tests/data/maps/straight.net.xml: a 2 km road along +x whose car lane AB_1 runs
// along y = -1.6 (3.2 m wide). The ego drives at `speed` along y = `y`, with no other objects.
Scene straight_scene(const std::string& token, double speed, double y, std::int64_t t0_us) {
  Scene s;
  s.token = token;
  s.log_name = "straight-hand";
  s.map_name = "straight";
  s.ego_vehicle_id = "pacifica.0";
  s.t0_us = t0_us;
  for (int i = 0; i < scenarios::kNumSamples; ++i) {
    const double t = (i - scenarios::kCurrentSample) * 0.1;
    auto& e = s.ego[static_cast<std::size_t>(i)];
    e.x = 100.0 + speed * t;
    e.y = y;
    e.vx = speed;
  }
  s.route_roadblock_ids = {"AB", ":B_0", "BC"};
  s.driving_command = scenarios::DrivingCommand::kStraight;
  s.ego_at_t0 = {"ego", "pacifica", "AB_1", 100.0 + 4.049, speed, {"AB", "BC"}, std::nullopt};
  scenarios::quantise_for_storage(s);
  return s;
}

// rest: standing in its lane; cruise: 10 m/s in its lane; offroad: 3 m left of the road's edge.
std::string make_store(const TempDir& dir) {
  const std::string path = dir.file("hand.sqlite");
  scenarios::StoreMetadata meta;
  meta.split_name = "hand";
  scenarios::SceneStoreWriter writer(path, meta);
  writer.add(straight_scene("00000000000000a1", 0.0, -1.6, 10'000'000));
  writer.add(straight_scene("00000000000000b2", 10.0, -1.6, 20'000'000));
  writer.add(straight_scene("00000000000000c3", 0.0, 3.0, 30'000'000));
  writer.commit();
  return path;
}

EvaluationOptions options(const std::string& store, const std::string& run_dir,
                          const std::string& policy) {
  EvaluationOptions o;
  o.store_path = store;
  o.split_label = "hand";
  o.policy = policy;
  o.run_dir = run_dir;
  o.jobs = 2;
  o.progress = ProgressDisplay::kNone;
  return o;
}

const SceneResult& by_token(const EvaluationResult& r, const std::string& token) {
  for (const auto& s : r.scenes) {
    if (s.token == token) return s;
  }
  throw std::runtime_error("no scene " + token);
}

TEST(Evaluation, KnownScoresOnHandBuiltScenes) {
  TempDir dir;
  const std::string store = make_store(dir);
  const EvaluationResult r = run_evaluation(options(store, dir.file("cv"), "constant_velocity"));
  ASSERT_EQ(r.scenes.size(), 3u);

  // Standing still, the constant-velocity plan is "stay": no collision, on the road, no TTC hit
  // (a stopped ego is never checked), comfortable, and no progress while PDM-Closed pulls away
  // (> 5 m), so EP = 0 and PDMS = (5 * 0 + 5 + 2) / 12 = 7/12 (spec 8.2's sanity anchor).
  const SceneResult& rest = by_token(r, "00000000000000a1");
  ASSERT_TRUE(rest.valid) << rest.reason;
  EXPECT_EQ(rest.scores.no_at_fault_collisions, 1.0);
  EXPECT_EQ(rest.scores.drivable_area_compliance, 1.0);
  EXPECT_EQ(rest.scores.ego_progress, 0.0);
  EXPECT_EQ(rest.scores.time_to_collision_within_bound, 1.0);
  EXPECT_EQ(rest.scores.comfort, 1.0);
  EXPECT_DOUBLE_EQ(rest.scores.score, 7.0 / 12.0);

  // Cruising on an empty road: everything 1 but EP, which compares with PDM-Closed's progress.
  const SceneResult& cruise = by_token(r, "00000000000000b2");
  ASSERT_TRUE(cruise.valid) << cruise.reason;
  EXPECT_EQ(cruise.scores.no_at_fault_collisions, 1.0);
  EXPECT_EQ(cruise.scores.drivable_area_compliance, 1.0);
  EXPECT_EQ(cruise.scores.time_to_collision_within_bound, 1.0);
  EXPECT_EQ(cruise.scores.comfort, 1.0);
  EXPECT_GT(cruise.scores.ego_progress, 0.6);
  EXPECT_LE(cruise.scores.ego_progress, 1.0);
  EXPECT_DOUBLE_EQ(cruise.scores.score, (5.0 * cruise.scores.ego_progress + 7.0) / 12.0);
  ASSERT_EQ(cruise.poses.size(), 8u);
  EXPECT_FLOAT_EQ(cruise.poses[7].x, 40.0f);

  // Off the road from the start: DAC 0 zeroes the score.
  const SceneResult& offroad = by_token(r, "00000000000000c3");
  ASSERT_TRUE(offroad.valid) << offroad.reason;
  EXPECT_EQ(offroad.scores.drivable_area_compliance, 0.0);
  EXPECT_EQ(offroad.scores.score, 0.0);

  // The score table: NAVSIM's layout, the rest scene's row and the average over the 3 scenes.
  const std::string csv = read(dir.file("cv/scores.csv"));
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            ",token,valid,no_at_fault_collisions,drivable_area_compliance,ego_progress,"
            "time_to_collision_within_bound,comfort,driving_direction_compliance,score");
  EXPECT_NE(csv.find("0,00000000000000a1,True,1.0,1.0,0.0,1.0,1.0,1.0,0.5833333333333334\n"),
            std::string::npos)
      << csv;
  EXPECT_NE(csv.find("\n3,average,True,"), std::string::npos) << csv;
  EXPECT_NEAR(r.summary["metrics"]["score"].get<double>(),
              (rest.scores.score + cruise.scores.score + 0.0) / 3.0, 1e-15);
  for (const char* f :
       {"manifest.json", "summary.json", "trajectories.json", "run.log", "journal.jsonl"}) {
    EXPECT_TRUE(fs::exists(dir.file(std::string("cv/") + f))) << f;
  }
}

TEST(Evaluation, HumanAndPdmClosedFollowTheRoad) {
  TempDir dir;
  const std::string store = make_store(dir);
  for (const char* policy : {"human", "pdm_closed", "idm_lane_follow"}) {
    const EvaluationResult r = run_evaluation(options(store, dir.file(policy), policy));
    const SceneResult& cruise = by_token(r, "00000000000000b2");
    ASSERT_TRUE(cruise.valid) << policy << ": " << cruise.reason;
    EXPECT_EQ(cruise.scores.no_at_fault_collisions, 1.0) << policy;
    EXPECT_EQ(cruise.scores.drivable_area_compliance, 1.0) << policy;
    EXPECT_GT(cruise.scores.score, 0.8) << policy;
  }
}

// NAVSIM pairs a scene with the previous frame of its log; an s2sim log holds many egos, so the
// pair must also share the ego. Scenes a1 and b2 are one ego 0.5 s apart; c3 is another ego
// 0.2 s after a1 and has no predecessor of its own.
TEST(Evaluation, TwoFrameComfortPairsConsecutiveScenesOfOneEgo) {
  TempDir dir;
  const std::string path = dir.file("pairs.sqlite");
  scenarios::StoreMetadata meta;
  meta.split_name = "pairs";
  {
    scenarios::SceneStoreWriter writer(path, meta);
    writer.add(straight_scene("00000000000000a1", 10.0, -1.6, 10'000'000));
    writer.add(straight_scene("00000000000000b2", 10.0, -1.6, 10'500'000));
    scenarios::Scene other = straight_scene("00000000000000c3", 10.0, -1.6, 10'200'000);
    other.ego_vehicle_id = "pacifica.1";
    scenarios::quantise_for_storage(other);
    writer.add(other);
    writer.commit();
  }
  EvaluationOptions o = options(path, dir.file("v2"), "constant_velocity");
  o.mode = scoring::ScoringMode::kNavsimV2;
  const EvaluationResult r = run_evaluation(o);
  // Both plans of the ego at constant speed agree: EC = 1.
  EXPECT_EQ(by_token(r, "00000000000000b2").scores.two_frame_extended_comfort, 1.0);
  EXPECT_TRUE(std::isnan(by_token(r, "00000000000000a1").scores.two_frame_extended_comfort));
  EXPECT_TRUE(std::isnan(by_token(r, "00000000000000c3").scores.two_frame_extended_comfort));
  // Only b2's EC counts in the mean.
  EXPECT_EQ(r.summary["metrics"]["two_frame_extended_comfort"], 1.0);
}

TEST(Evaluation, ResumeAfterAnInterruptionGivesTheSameFiles) {
  TempDir dir;
  const std::string store = make_store(dir);
  run_evaluation(options(store, dir.file("full"), "constant_velocity"));

  // An interrupted run: the manifest, one finished scene and a line cut off mid-write.
  fs::create_directories(dir.file("cut"));
  fs::copy_file(dir.file("full/manifest.json"), dir.file("cut/manifest.json"));
  const std::string journal = read(dir.file("full/journal.jsonl"));
  const std::string first = journal.substr(0, journal.find('\n') + 1);
  std::ofstream(dir.file("cut/journal.jsonl")) << first << journal.substr(first.size(), 40);

  EvaluationOptions o = options(store, dir.file("cut"), "constant_velocity");
  EXPECT_THROW(run_evaluation(o), InputError);  // not without --resume
  o.resume = true;
  o.jobs = 1;
  const EvaluationResult r = run_evaluation(o);
  EXPECT_EQ(r.resumed, 1u);
  for (const char* f : {"scores.csv", "trajectories.json"}) {
    EXPECT_EQ(read(dir.file(std::string("full/") + f)), read(dir.file(std::string("cut/") + f)))
        << f;
  }
  // A different configuration is refused, naming what differs.
  EvaluationOptions other = o;
  other.mode = scoring::ScoringMode::kNavsimV2;
  try {
    run_evaluation(other);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("scorer.mode: the run has \"navsim-v1\""),
              std::string::npos)
        << e.what();
  }
}

TEST(Evaluation, FailingPolicyMarksItsScenesInvalidAndTheRunGoesOn) {
  TempDir dir;
  const std::string store = make_store(dir);
  EvaluationOptions o = options(store, dir.file("err"),
                                std::string(S2SIM_BINARY_DIR) + "/test_plugins/libmisbehaving.so");
  o.policy_config = {"mode=error"};
  const EvaluationResult r = run_evaluation(o);
  ASSERT_EQ(r.scenes.size(), 3u);
  for (const auto& s : r.scenes) {
    EXPECT_FALSE(s.valid);
    EXPECT_NE(s.reason.find("planner diverged on scene " + s.token), std::string::npos) << s.reason;
  }
  EXPECT_EQ(r.summary["invalid"].get<int>(), 3);
  const std::string csv = read(dir.file("err/scores.csv"));
  EXPECT_NE(csv.find("0,00000000000000a1,False,,,,,,,\n"), std::string::npos) << csv;
  EXPECT_NE(csv.find("3,average,False,,,,,,,\n"), std::string::npos) << csv;
}

// The input side of what a scene may fail on: bad input (here its map) is an invalid row with
// the input's message, and the other scenes are scored (a bug instead ends the run:
// fill_run_folder_test.cpp).
TEST(Evaluation, ASceneWithBadInputIsInvalidWithItsMessage) {
  TempDir dir;
  const std::string path = dir.file("lost.sqlite");
  scenarios::StoreMetadata meta;
  meta.split_name = "lost";
  scenarios::SceneStoreWriter writer(path, meta);
  writer.add(straight_scene("00000000000000a1", 10.0, -1.6, 10'000'000));
  Scene elsewhere = straight_scene("00000000000000b2", 10.0, -1.6, 20'000'000);
  elsewhere.map_name = "no_such_map";
  writer.add(elsewhere);
  writer.commit();
  const EvaluationResult r = run_evaluation(options(path, dir.file("run"), "constant_velocity"));
  ASSERT_EQ(r.scenes.size(), 2u);
  EXPECT_TRUE(r.scenes[0].valid) << r.scenes[0].reason;
  EXPECT_FALSE(r.scenes[1].valid);
  EXPECT_EQ(r.scenes[1].reason.rfind("map 'no_such_map': ", 0), 0u) << r.scenes[1].reason;
  EXPECT_FALSE(r.scenes[1].lost);
}

TEST(Evaluation, SelectionAndBadInput) {
  TempDir dir;
  const std::string store = make_store(dir);
  EvaluationOptions o = options(store, dir.file("sel"), "constant_velocity");
  o.tokens = {"00000000000000c3", "00000000000000a1"};
  const EvaluationResult r = run_evaluation(o);
  ASSERT_EQ(r.scenes.size(), 2u);
  EXPECT_EQ(r.scenes[0].token, "00000000000000a1");  // split order, not the order given
  o.run_dir = dir.file("sel2");
  o.tokens = {"ffffffffffffffff"};
  EXPECT_THROW(run_evaluation(o), InputError);
  o.tokens = {};
  o.policy = "no_such_policy";
  EXPECT_THROW(run_evaluation(o), InputError);
  o.policy = "constant_velocity";
  o.store_path = dir.file("missing.sqlite");
  EXPECT_THROW(run_evaluation(o), InputError);
}

TEST(Evaluation, RescoreGivesWhatAFreshRunOfThatScorerGives) {
  TempDir dir;
  const std::string store = make_store(dir);
  run_evaluation(options(store, dir.file("v1"), "constant_velocity"));
  EvaluationOptions v2 = options(store, dir.file("v2"), "constant_velocity");
  v2.mode = scoring::ScoringMode::kNavsimV2;
  run_evaluation(v2);
  rescore_run(dir.file("v1"), scoring::ScoringMode::kNavsimV2, dir.file("v1/rescored"), 2,
              ProgressDisplay::kNone);
  EXPECT_EQ(read(dir.file("v2/scores.csv")), read(dir.file("v1/rescored/scores.csv")));
}

// --reference-cache: the same scores.csv cold and warm, for 1 and 2 jobs, and the same cache file.
TEST(Evaluation, RescoreWithAReferenceCacheGivesTheSameFiles) {
  TempDir dir;
  const std::string store = make_store(dir);
  run_evaluation(options(store, dir.file("run"), "constant_velocity"));
  for (const auto mode : {scoring::ScoringMode::kNavsimV1, scoring::ScoringMode::kNavsimV2}) {
    const std::string plain = dir.file("run/plain");
    rescore_run(dir.file("run"), mode, plain, 2, ProgressDisplay::kNone);
    const std::string expected = read(plain + "/scores.csv");
    ASSERT_NE(expected.find("00000000000000b2,True"), std::string::npos) << expected;
    const std::string cache = dir.file("refs");
    rescore_run(dir.file("run"), mode, dir.file("run/cold"), 2, ProgressDisplay::kNone, cache);
    ASSERT_EQ(std::distance(fs::directory_iterator(cache), fs::directory_iterator()),
              mode == scoring::ScoringMode::kNavsimV1 ? 1 : 2);
    const std::string suffix = mode == scoring::ScoringMode::kNavsimV1 ? "-v1.s2ref" : "-v2.s2ref";
    std::string file;
    for (const auto& e : fs::directory_iterator(cache)) {
      if (e.path().string().ends_with(suffix)) file = e.path().string();
    }
    ASSERT_FALSE(file.empty());
    const std::string cold_file = read(file);
    rescore_run(dir.file("run"), mode, dir.file("run/warm"), 1, ProgressDisplay::kNone, cache);
    EXPECT_EQ(read(dir.file("run/cold/scores.csv")), expected);
    EXPECT_EQ(read(dir.file("run/warm/scores.csv")), expected);
    EXPECT_EQ(read(file), cold_file);  // nothing planned, nothing rewritten
    fs::remove(file);
    rescore_run(dir.file("run"), mode, dir.file("run/cold1"), 1, ProgressDisplay::kNone, cache);
    EXPECT_EQ(read(file), cold_file);  // the same bytes for 1 job as for 2
  }
}

}  // namespace
}  // namespace s2sim::eval
