#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include <s2sim/scenarios/scene_sequence.h>
#include <s2sim/scenarios/scene_store.h>
#include <s2sim/scenarios/split_definition.h>
#include <s2sim/scenarios/split_generation.h>
#include <s2sim/sim/input_error.h>

#include "test_scenes.h"

namespace s2sim::scenarios {
namespace {

namespace fs = std::filesystem;

MapSearchPath test_maps() {
  return {{std::string(S2SIM_SOURCE_DIR) + "/tests/data/maps"}};
}

std::string write_file(const testing::TempDir& dir, const std::string& name,
                       const std::string& text) {
  const std::string path = dir.file(name);
  std::ofstream(path) << text;
  return path;
}

constexpr const char* kTinySplit = R"(name: tiny
target_scenes: 60
scene_spacing_s: 1.5
burst_scenes: 2
warmup_s: 20
logs:
  - map: grid3
    seeds: "1-2"
    duration_s: 45
  - map: spider5
    seeds: [3]
    duration_s: 45
    demand: {vehicles_per_hour: 1500, pacifica_share: 0.5, closed_lanes: 2}
)";

std::string definition_error(const std::string& yaml) {
  testing::TempDir dir;
  try {
    load_split_definition(write_file(dir, "bad.yaml", yaml), test_maps());
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(SplitDefinition, ParsesLogsSeedsAndDemand) {
  testing::TempDir dir;
  const SplitDefinition def =
      load_split_definition(write_file(dir, "t.yaml", kTinySplit), test_maps());
  EXPECT_EQ(def.name, "tiny");
  EXPECT_EQ(def.target_scenes, 60u);
  EXPECT_DOUBLE_EQ(def.mining.scene_spacing_s, 1.5);
  EXPECT_DOUBLE_EQ(def.mining.warmup_s, 20.0);
  EXPECT_EQ(def.mining.burst_scenes, 2);
  ASSERT_EQ(def.logs.size(), 3u);
  EXPECT_EQ(def.logs[0].name, "grid3-s1");
  EXPECT_EQ(def.logs[1].name, "grid3-s2");
  EXPECT_EQ(def.logs[2].name, "spider5-s3");
  EXPECT_EQ(def.logs[2].demand.closed_lanes, 2);
  EXPECT_DOUBLE_EQ(def.logs[2].demand.pacifica_share, 0.5);
  EXPECT_DOUBLE_EQ(def.logs[0].demand.pacifica_share, DemandSettings{}.pacifica_share);
  EXPECT_TRUE(def.logs[0].net_file.ends_with("tests/data/maps/grid3.net.xml"));
  EXPECT_EQ(def.definition_hash.size(), 64u);
  // Comments and key order do not change the definition hash; a seed does.
  const SplitDefinition same = load_split_definition(
      write_file(dir, "u.yaml", std::string("# comment\n") + kTinySplit), test_maps());
  EXPECT_EQ(same.definition_hash, def.definition_hash);
  std::string other = kTinySplit;
  other.replace(other.find("[3]"), 3, "[4]");
  EXPECT_NE(load_split_definition(write_file(dir, "v.yaml", other), test_maps()).definition_hash,
            def.definition_hash);
}

TEST(SplitDefinition, DifficultyThresholdsAreParsedAndPartOfTheHash) {
  testing::TempDir dir;
  const SplitDefinition plain =
      load_split_definition(write_file(dir, "t.yaml", kTinySplit), test_maps());
  EXPECT_FALSE(plain.difficulty.has_value());
  const std::string curated = std::string(kTinySplit) +
                              "difficulty: {scorer: navsim-v2, min_human_score: 0.7, "
                              "max_constant_velocity_score: 0.9}\n";
  const SplitDefinition def =
      load_split_definition(write_file(dir, "c.yaml", curated), test_maps());
  ASSERT_TRUE(def.difficulty.has_value());
  EXPECT_EQ(def.difficulty->scorer, "navsim-v2");
  EXPECT_DOUBLE_EQ(def.difficulty->min_human_score, 0.7);
  EXPECT_DOUBLE_EQ(def.difficulty->max_constant_velocity_score, 0.9);
  EXPECT_NE(def.definition_hash, plain.definition_hash);
  const SplitDefinition defaults = load_split_definition(
      write_file(dir, "d.yaml", std::string(kTinySplit) + "difficulty: {}\n"), test_maps());
  EXPECT_EQ(defaults.difficulty->scorer, "navsim-v1");
  EXPECT_DOUBLE_EQ(defaults.difficulty->min_human_score, 0.8);
  EXPECT_DOUBLE_EQ(defaults.difficulty->max_constant_velocity_score, 0.8);
  const std::string bad =
      definition_error(std::string(kTinySplit) + "difficulty:\n  scorer: navsim-v3\n");
  EXPECT_NE(bad.find("difficulty.scorer: unknown scorer \"navsim-v3\""), std::string::npos) << bad;
  const std::string range =
      definition_error(std::string(kTinySplit) + "difficulty:\n  min_human_score: 1.5\n");
  EXPECT_NE(range.find("difficulty.min_human_score"), std::string::npos) << range;
}

TEST(SplitDefinition, BadDefinitionsNameFileLineAndKey) {
  EXPECT_NE(definition_error("name: x\ntarget_scenes: 5\ncolour: red\nlogs: []\n")
                .find("bad.yaml:3: colour: unknown key"),
            std::string::npos)
      << definition_error("name: x\ntarget_scenes: 5\ncolour: red\nlogs: []\n");
  const std::string unknown_map = definition_error(
      "name: x\ntarget_scenes: 5\nlogs:\n  - map: atlantis\n    seeds: [1]\n"
      "    duration_s: 60\n");
  EXPECT_NE(unknown_map.find("bad.yaml:4: logs[0].map: unknown map \"atlantis\""),
            std::string::npos)
      << unknown_map;
  // Found by fuzz_split_yaml: a complex key ("? name: x") escaped as yaml-cpp's bad conversion.
  const std::string complex_key = definition_error("? name: x\ntarget_scenes: 5\nlogs: []\n");
  EXPECT_NE(complex_key.find("bad.yaml:1: (top level): a key must be a plain name"),
            std::string::npos)
      << complex_key;
  const std::string demand_key = definition_error(
      "name: x\ntarget_scenes: 5\nlogs:\n  - map: grid3\n    seeds: [1]\n    duration_s: 60\n"
      "    demand: {cars: 3}\n");
  EXPECT_NE(demand_key.find("logs[0].demand.cars: unknown key"), std::string::npos) << demand_key;
  EXPECT_NE(
      definition_error("name: x\ntarget_scenes: 5\nlogs:\n  - map: grid3\n    seeds: \"5-2\"\n"
                       "    duration_s: 60\n")
          .find("logs[0].seeds"),
      std::string::npos);
  EXPECT_NE(definition_error("name: x\ntarget_scenes: 5\nlogs:\n  - map: grid3\n    seeds: [1, 1]\n"
                             "    duration_s: 60\n")
                .find("appears twice"),
            std::string::npos);
  EXPECT_NE(definition_error("name: x\ntarget_scenes: -5\nlogs:\n  - map: grid3\n    seeds: [1]\n"
                             "    duration_s: 60\n")
                .find("target_scenes: out of range"),
            std::string::npos);
  EXPECT_NE(definition_error("name: x\ntarget_scenes: 5\nscene_spacing_s: 0.7\nlogs:\n  - map: "
                             "grid3\n    seeds: [1]\n    duration_s: 60\n")
                .find("multiple of 0.5"),
            std::string::npos);
  EXPECT_NE(definition_error("name: [x\n").find("bad.yaml:"), std::string::npos);
  EXPECT_NE(definition_error("target_scenes: 5\n").find("name: missing"), std::string::npos);
  EXPECT_THROW(load_split_definition("/nonexistent/split.yaml", test_maps()), InputError);
}

TEST(SplitGeneration, QuotasAreEvenAndCapped) {
  EXPECT_EQ(scene_quotas({10, 10, 10}, 12), (std::vector<std::size_t>{4, 4, 4}));
  EXPECT_EQ(scene_quotas({2, 10, 10}, 12), (std::vector<std::size_t>{2, 5, 5}));
  EXPECT_EQ(scene_quotas({2, 10, 10}, 13), (std::vector<std::size_t>{2, 6, 5}));
  EXPECT_EQ(scene_quotas({2, 3, 0}, 100), (std::vector<std::size_t>{2, 3, 0}));
  EXPECT_EQ(scene_quotas({}, 5), (std::vector<std::size_t>{}));
  EXPECT_EQ(evenly_spaced(10, 3), (std::vector<std::size_t>{1, 5, 8}));
  EXPECT_EQ(evenly_spaced(4, 4), (std::vector<std::size_t>{0, 1, 2, 3}));
  EXPECT_EQ(evenly_spaced(4, 9), (std::vector<std::size_t>{0, 1, 2, 3}));
  EXPECT_TRUE(evenly_spaced(0, 3).empty());
}

TEST(SplitGeneration, WholeBurstsAreSelectedAndTrimmedAtTheEnd) {
  // 4 bursts of 2, quota 5: the 3 evenly spaced bursts 0, 2, 3 hold 6; the last loses its
  // second scene.
  EXPECT_EQ(select_bursts({2, 2, 2, 2}, 5), (std::vector<std::size_t>{2, 0, 2, 1}));
  EXPECT_EQ(select_bursts({2, 2, 2, 2}, 4), (std::vector<std::size_t>{0, 2, 0, 2}));
  EXPECT_EQ(select_bursts({1, 1, 1, 1}, 2), (std::vector<std::size_t>{0, 1, 0, 1}));
  // Singletons (a burst's first scene filtered out) among pairs: still whole pairs where picked.
  EXPECT_EQ(select_bursts({1, 2, 2, 1, 2, 2, 2, 1}, 6),
            (std::vector<std::size_t>{0, 2, 0, 0, 2, 0, 2, 0}));
  EXPECT_EQ(select_bursts({2, 1, 2}, 9), (std::vector<std::size_t>{2, 1, 2}));
  EXPECT_EQ(select_bursts({3, 3}, 1), (std::vector<std::size_t>{0, 1}));
  EXPECT_TRUE(select_bursts({}, 3).empty());
}

TEST(SceneSequence, PredecessorIsSameLogSameEgoHalfASecondEarlier) {
  const auto summary = [](std::string log, std::string ego, std::int64_t t0) {
    SceneSummary s;
    s.log_name = std::move(log);
    s.ego_vehicle_id = std::move(ego);
    s.t0_us = t0;
    return s;
  };
  const std::vector<SceneSummary> scenes = {
      summary("a", "ego.1", 2'500'000), summary("a", "ego.1", 2'000'000),
      summary("a", "ego.2", 3'000'000), summary("b", "ego.1", 3'000'000),
      summary("a", "ego.1", 3'500'000)};
  EXPECT_EQ(predecessor_indices(scenes), (std::vector<std::int64_t>{1, -1, -1, -1, -1}));
  EXPECT_EQ(scenes_with_predecessor(scenes), 1u);
}

GenerationReport generate(const SplitDefinition& def, const std::string& out, int jobs,
                          SceneFilterStage filter = {}) {
  GenerationOptions options;
  options.jobs = jobs;
  options.output_file = out;
  options.filter = std::move(filter);
  return generate_split(def, options);
}

TEST(SplitGeneration, SameDefinitionSameHashWhateverTheWorkerCount) {
  testing::TempDir dir;
  const SplitDefinition def =
      load_split_definition(write_file(dir, "tiny.yaml", kTinySplit), test_maps());
  const GenerationReport one = generate(def, dir.file("one/tiny.sqlite"), 1);
  const GenerationReport again = generate(def, dir.file("again/tiny.sqlite"), 1);
  const GenerationReport two = generate(def, dir.file("two/tiny.sqlite"), 2);
  EXPECT_EQ(one.scenes, 60u);
  EXPECT_GT(one.mined, 60u);
  EXPECT_EQ(one.split_hash, again.split_hash);
  EXPECT_EQ(one.split_hash, two.split_hash);
  const SceneStore store = SceneStore::open(dir.file("two/tiny.sqlite"));
  EXPECT_EQ(store.metadata().split_hash, one.split_hash);
  EXPECT_EQ(store.metadata().definition_hash, def.definition_hash);
  EXPECT_EQ(store.metadata().sumo_version, "SUMO 1.15.0");
  EXPECT_EQ(store.size(), 60u);
  // Every log contributes; the first scenes start after the warm-up.
  std::map<std::string, int> per_log;
  for (const SceneSummary& s : store.list()) {
    ++per_log[s.log_name];
    EXPECT_GE(s.t0_us, 20'000'000);
    EXPECT_EQ(s.t0_us % 500'000, 0);
  }
  EXPECT_EQ(per_log.size(), 3u);
  // Bursts of 2 scenes 0.5 s apart: most scenes after the first of a burst have a predecessor.
  const std::vector<SceneSummary> listed = store.list();
  EXPECT_GE(scenes_with_predecessor(listed), 24u);
  EXPECT_LE(scenes_with_predecessor(listed), 30u);
  store.verify();
  // No work files are left beside the store.
  for (const auto& entry : fs::directory_iterator(dir.file("two"))) {
    EXPECT_EQ(entry.path().filename(), "tiny.sqlite");
  }
}

TEST(SplitGeneration, FilterStageDropsScenes) {
  testing::TempDir dir;
  const SplitDefinition def =
      load_split_definition(write_file(dir, "tiny.yaml", kTinySplit), test_maps());
  const auto straight_only = [](const Scene& s, const maps::Map& map) -> std::string {
    EXPECT_FALSE(map.lanes().empty());
    return s.driving_command == DrivingCommand::kStraight ? "" : "turns";
  };
  const GenerationReport r = generate(def, dir.file("f/tiny.sqlite"), 2, straight_only);
  EXPECT_GT(r.dropped_by_filter_stage, 0u);
  EXPECT_EQ(r.dropped_by_rule.at("turns"), r.dropped_by_filter_stage);
  // Each log stops assessing after twice its share of the target passed (2 x 20 here).
  EXPECT_GT(r.not_assessed, 0u);
  EXPECT_EQ(r.counts.kept, r.mined + r.dropped_by_filter_stage + r.not_assessed);
  EXPECT_GE(r.mined, 60u);
  EXPECT_LE(r.mined, 3u * (40u + 1u));  // a burst may overshoot by one scene
  const SceneStore store = SceneStore::open(dir.file("f/tiny.sqlite"));
  EXPECT_EQ(store.size(), 60u);
  for (const SceneSummary& s : store.list()) {
    EXPECT_EQ(s.driving_command, DrivingCommand::kStraight);
  }
  // The store records the funnel for `s2sim scenes stats`.
  const std::string& counts = store.metadata().generation_counts;
  EXPECT_NE(counts.find("dropped.turns=" + std::to_string(r.dropped_by_filter_stage)),
            std::string::npos)
      << counts;
  EXPECT_NE(counts.find("passed=" + std::to_string(r.mined)), std::string::npos) << counts;
  // The same filter with 1 worker gives the same split.
  EXPECT_EQ(generate(def, dir.file("g/tiny.sqlite"), 1, straight_only).split_hash, r.split_hash);
}

TEST(SplitGeneration, ProgressiveOrderSpreadsEveryPrefix) {
  EXPECT_EQ(progressive_order(0), std::vector<std::size_t>{});
  EXPECT_EQ(progressive_order(1), std::vector<std::size_t>{0});
  EXPECT_EQ(progressive_order(5), (std::vector<std::size_t>{0, 4, 2, 1, 3}));
  EXPECT_EQ(progressive_order(8), (std::vector<std::size_t>{0, 4, 2, 6, 1, 5, 3, 7}));
  std::vector<std::size_t> all = progressive_order(1000);
  std::sort(all.begin(), all.end());
  for (std::size_t i = 0; i < all.size(); ++i) ASSERT_EQ(all[i], i);
}

TEST(SplitGeneration, AFailingLogWritesNothing) {
  testing::TempDir dir;
  fs::create_directories(dir.file("maps"));
  fs::copy_file(std::string(S2SIM_SOURCE_DIR) + "/tests/data/maps/grid3.net.xml",
                dir.file("maps/grid3.net.xml"));
  write_file(dir, "maps/broken.net.xml", "<net><edge id=\"a\"><lane id=\"a_0\"");
  const MapSearchPath maps{{dir.file("maps")}};
  const SplitDefinition def = load_split_definition(
      write_file(dir, "s.yaml",
                 "name: s\ntarget_scenes: 10\nlogs:\n  - map: grid3\n    seeds: [1]\n"
                 "    duration_s: 30\n  - map: broken\n    seeds: [1]\n    duration_s: 30\n"),
      maps);
  fs::create_directories(dir.file("out"));
  try {
    generate(def, dir.file("out/s.sqlite"), 2);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("broken.net.xml:1: malformed XML"), std::string::npos)
        << e.what();
  }
  EXPECT_TRUE(fs::is_empty(dir.file("out")));
}

}  // namespace
}  // namespace s2sim::scenarios
