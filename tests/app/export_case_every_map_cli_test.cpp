// Every scene of a small split on every bundled map and on LuST, exported as a scoring case and
// scored back, in navsim-v1 and navsim-v2: the case scores exactly like the stored scene. The
// split includes scenes on split edges, whose SUMO junction has the edge's id (one id, a roadblock
// and an intersection), which `score --case` once rejected.
//
// The export and the stored-scene score of every scene run in-process through the functions the
// two commands call (the binary costs ~0.4 s a start); the real `score --case` then checks every
// case against those values in one run per version, and the commands themselves run end to end
// on the split-edge scenes.

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <unistd.h>

#include <s2sim/scenarios/scene_store.h>
#include <s2sim/scoring/scene_maps.h>
#include <s2sim/scoring/scene_preparation.h>
#include <s2sim/scoring/scene_scorer.h>
#include <s2sim/scoring/score_columns.h>
#include <s2sim/scoring/scoring_case.h>

#include "cli_run.h"

namespace s2sim {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using Result = cli_test::CommandResult;
using scoring::ScorerVersion;
using scoring::ScoringMode;

const std::string kLust = std::string(S2SIM_SHARED_DIR) + "/data/maps/lust_city_centre.net.xml";

class ExportCaseEveryMap : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new fs::path(fs::temp_directory_path() /
                        ("s2sim-export-every-map-" + std::to_string(::getpid())));
    fs::create_directories(*dir_);
    // One short log per map; no difficulty filter (which would only cost time here).
    std::ofstream(*dir_ / "every_map.yaml")
        << "name: every_map\ntarget_scenes: 40\nscene_spacing_s: 5.0\nwarmup_s: 20\nlogs:\n"
           "  - {map: urban_grid, seeds: [1], duration_s: 30}\n"
           "  - {map: arterial, seeds: [1], duration_s: 30}\n"
           "  - {map: roundabouts, seeds: [1], duration_s: 30}\n"
           "  - {map: highway, seeds: [1], duration_s: 30}\n"
           "  - {map: lust_city_centre, seeds: [1], duration_s: 30}\n";
    if (fs::exists(kLust)) {
      generate_ = new Result(run("scenes generate --split " + (*dir_ / "every_map.yaml").string() +
                                 " --jobs 2 --out " + dir_->string() + " --quiet"));
    }
  }
  static void TearDownTestSuite() {
    fs::remove_all(*dir_);
    delete generate_;
    delete dir_;
  }
  // The maps' compiled cache is the user's default one, shared with the other tests that import
  // LuST (its import is the expensive part).
  static Result run(const std::string& args) {
    return cli_test::run_s2sim(args, *dir_, "S2SIM_ROOT=" + std::string(S2SIM_SOURCE_DIR));
  }
  static std::string store() { return (*dir_ / "every_map.sqlite").string(); }

  static fs::path* dir_;
  static Result* generate_;
};
fs::path* ExportCaseEveryMap::dir_ = nullptr;
Result* ExportCaseEveryMap::generate_ = nullptr;

// An id of the case's map that is both a roadblock and an intersection, or "".
std::string roadblock_and_intersection(const scoring::ScoringContext& c) {
  std::set<std::string> roadblocks, intersections;
  for (const maps::MapPolygon& p : c.map_polygons) {
    if (p.layer == maps::MapLayer::kRoadblock) roadblocks.insert(p.id);
    if (p.layer == maps::MapLayer::kIntersection) intersections.insert(p.id);
  }
  for (const std::string& id : roadblocks) {
    if (intersections.contains(id)) return id;
  }
  return "";
}

// Bit-identical (NaN equal to NaN: two-frame comfort of a case without predecessor).
bool same(double a, double b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

TEST_F(ExportCaseEveryMap, EveryCaseScoresLikeItsStoredScene) {
  if (!fs::exists(kLust)) GTEST_SKIP() << kLust << " is not there";
  ASSERT_EQ(generate_->exit_code, 0) << generate_->out << generate_->err;
  const scenarios::SceneStore stored = scenarios::SceneStore::open(store());
  const auto scenes = stored.list();
  scoring::SceneMaps maps(scenarios::MapSearchPath{
      {std::string(S2SIM_SOURCE_DIR) + "/maps", std::string(S2SIM_SHARED_DIR) + "/data/maps"}});

  std::map<std::string, int> scenes_per_map;
  std::vector<std::string> split_edge_tokens;
  const ScoringMode modes[] = {ScoringMode::kNavsimV1, ScoringMode::kNavsimV2};
  for (const ScoringMode mode : modes) fs::create_directories(*dir_ / scoring_mode_name(mode));
  for (const auto& summary : scenes) {
    const scenarios::Scene scene = stored.load(summary.token);
    ++scenes_per_map[scene.map_name];
    for (const ScoringMode mode : modes) {
      const ScorerVersion version = scoring::scorer_version(mode);
      // `score --split --token`: the scene's metric cache prepared, the human trajectory scored.
      const scoring::PreparedScene prepared =
          scoring::prepare_scene(scene, maps.get(scene.map_name), version);
      const scoring::SceneScorer direct_scorer(prepared.context, version, prepared.drivable_map,
                                               prepared.context.pdm_closed_trajectory);
      const scoring::SubScores direct =
          direct_scorer.score(prepared.context.human_trajectory).final;
      if (mode == modes[0] && !roadblock_and_intersection(prepared.context).empty()) {
        split_edge_tokens.push_back(scene.token);
      }
      // `scenes export-case`, then the case read back and scored as `score --case` scores it.
      json doc = scoring::scoring_case_json(prepared.context, prepared.context.human_trajectory,
                                            scene.log_name + "/" + scene.token, version);
      const std::string name = scene.map_name + "_" + scene.token;
      const scoring::ScoringCase sc =
          scoring::parse_scoring_case(json::parse(doc.dump(1)), name + ".json");
      const scoring::SubScores via_case =
          scoring::SceneScorer(sc.context, version).score(sc.trajectory).final;
      for (const scoring::SubScoreField& f : scoring::sub_score_fields()) {
        EXPECT_TRUE(same(direct.*f.member, via_case.*f.member))
            << name << " " << scoring_mode_name(mode) << " " << f.name << ": " << direct.*f.member
            << " stored, " << via_case.*f.member << " as a case";
      }
      // The stored scene's values as the case's expected values, for the real `score --case`.
      json expected = json::object();
      for (const std::string_view column : scoring::score_columns(mode)) {
        const double v = *scoring::score_column_value(direct, column);
        expected[std::string(column)] = std::isnan(v) ? json(nullptr) : json(v);
      }
      doc["expected"] = {{std::string(scoring_mode_name(mode)), expected}};
      std::ofstream(*dir_ / scoring_mode_name(mode) / (name + ".json")) << doc.dump(1);
    }
  }
  EXPECT_EQ(scenes.size(), 40u);
  for (const char* map : {"urban_grid", "arterial", "roundabouts", "highway", "lust_city_centre"}) {
    EXPECT_GE(scenes_per_map[map], 4) << map;
  }
  // Scenes whose map patch has an id that is a roadblock and an intersection (`a0_a1.-40`).
  EXPECT_GE(split_edge_tokens.size(), 1u);

  for (const ScoringMode mode : modes) {
    const std::string mode_name(scoring_mode_name(mode));
    const Result r = run("score --case " + (*dir_ / mode_name).string() + " --scorer " + mode_name);
    EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
    EXPECT_NE(r.out.find("\n" + std::to_string(scenes.size()) + " passed, 0 failed, 0 invalid (" +
                         mode_name + ")\n"),
              std::string::npos)
        << r.out;
  }
  // The two commands end to end on a split-edge scene: byte-identical output.
  ASSERT_FALSE(split_edge_tokens.empty());
  const std::string& token = split_edge_tokens.front();
  for (const ScoringMode mode : modes) {
    const std::string mode_name(scoring_mode_name(mode));
    const fs::path file = *dir_ / (token + "-" + mode_name + ".json");
    const Result exported = run("scenes export-case " + store() + " " + token + " --scorer " +
                                mode_name + " -o " + file.string());
    ASSERT_EQ(exported.exit_code, 0) << exported.err;
    const Result direct =
        run("score --split " + store() + " --token " + token + " --scorer " + mode_name);
    const Result via_case = run("score --case " + file.string() + " --scorer " + mode_name);
    ASSERT_EQ(direct.exit_code, 0) << direct.err;
    ASSERT_EQ(via_case.exit_code, 0) << via_case.err;
    EXPECT_EQ(direct.out, via_case.out) << token << " " << mode_name;
  }
}

}  // namespace
}  // namespace s2sim
