// Reading and writing `s2sim-scoring-case/1`: bad input gives one InputError naming the file and
// the field; writing then reading gives the same context back.
#include <fstream>
#include <functional>
#include <string>

#include <gtest/gtest.h>

#include <s2sim/scoring/scene_scorer.h>
#include <s2sim/scoring/scoring_case.h>
#include <s2sim/sim/input_error.h>

#include "test_scenes.h"

namespace s2sim::scoring {
namespace {

using nlohmann::json;

json reference_case() {
  std::ifstream in(std::string(S2SIM_SHARED_DIR) +
                   "/reference/vectors/scoring_cases/008_nc_static_cone_half.json");
  return json::parse(in);
}

std::string error_of(const json& doc) {
  try {
    parse_scoring_case(doc, "bad.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(ScoringCaseIo, ReadsTheReferenceCases) {
  const ScoringCase sc =
      read_scoring_case(std::string(S2SIM_SHARED_DIR) +
                        "/reference/vectors/scoring_cases/008_nc_static_cone_half.json");
  EXPECT_EQ(sc.context.objects.size(), 51u);
  EXPECT_EQ(sc.context.pdm_closed_trajectory.size(), 41u);
  EXPECT_EQ(sc.trajectory.poses.size(), 8u);
  EXPECT_EQ(sc.context.ego_history.size(), 4u);
  EXPECT_EQ(sc.context.ego_history.front().timestamp_us, sc.context.timestamp_us - 1'500'000);
  EXPECT_TRUE(sc.expected.contains("navsim-v1"));
  EXPECT_FALSE(sc.fragile);
}

TEST(ScoringCaseIo, BadInputNamesTheFileAndTheField) {
  const json good = reference_case();
  ASSERT_EQ(error_of(good), "");
  struct Mutation {
    std::function<void(json&)> apply;
    std::string message;
  };
  const std::vector<Mutation> mutations = {
      {[](json& d) { d.erase("centerline"); }, "bad.json: centerline: missing field"},
      {[](json& d) { d["format"] = "other/1"; },
       "bad.json: format: expected \"s2sim-scoring-case/1\""},
      {[](json& d) { d["ego_initial"]["vx"] = "NaN"; },
       "bad.json: ego_initial.vx: expected a finite number, got the string \"NaN\""},
      {[](json& d) {
         d["map"]["polygons"][2]["points"] = json::array({{0, 0}, {1, 1}});
       },
       "bad.json: map.polygons[2].points: needs at least 3 points, got 2"},
      {[](json& d) { d["map"]["polygons"][0]["type"] = "sidewalk"; },
       "bad.json: map.polygons[0].type: unknown polygon type 'sidewalk'"},
      {[](json& d) {
         d["trajectory"]["poses"][3] = json::array({1.0, 2.0});
       },
       "bad.json: trajectory.poses[3]: expected 3 numbers, got 2"},
      {[](json& d) { d["trajectory"]["interval"] = 0.0; },
       "bad.json: trajectory.interval: must be positive"},
      {[](json& d) { d["pdm_closed_trajectory"].erase(40); },
       "bad.json: pdm_closed_trajectory: expected 41 poses"},
      {[](json& d) { d["objects"].erase(50); }, "bad.json: objects: expected 51 frames"},
      {[](json& d) { d["objects"][3]["t_index"] = 4; }, "bad.json: objects[3].t_index: expected 3"},
      {[](json& d) { d["objects"][0]["boxes"][0]["type"] = "tram"; },
       "bad.json: objects[0].boxes[0].type: unknown object type 'tram'"},
      {[](json& d) { d["objects"][0]["boxes"][0]["width"] = -1.0; },
       "bad.json: objects[0].boxes[0].width: must be positive"},
      {[](json& d) { d["objects"][0]["boxes"].push_back(d["objects"][0]["boxes"][0]); },
       "bad.json: objects[0].boxes[1].token: 'cone_1' appears twice in this frame"},
      {[](json& d) {
         d["red_lights"] = json::array({{{"t_index", 2}, {"lane_connector_ids", {"nowhere"}}}});
       },
       "bad.json: red_lights[0].lane_connector_ids[0]: 'nowhere' is not a lane_connector polygon"},
      {[](json& d) {
         d["red_lights"] = json::array({{{"t_index", 41}, {"lane_connector_ids", json::array()}}});
       },
       "bad.json: red_lights[0].t_index: expected an integer in 0 .. 40"},
      {[](json& d) { d["ego_history"][3]["t"] = -0.5; },
       "bad.json: ego_history[3].t: times must increase"},
      {[](json& d) {
         d["map"]["polygons"][1]["holes"] = json::array({{{0, 0}, {1, 1}}});
       },
       "bad.json: map.polygons[1].holes[0]: needs at least 3 points, got 2"},
  };
  for (const Mutation& m : mutations) {
    json doc = good;
    m.apply(doc);
    const std::string error = error_of(doc);
    EXPECT_NE(error.find(m.message), std::string::npos) << "got: " << error;
    EXPECT_EQ(error.find('\n'), std::string::npos) << error;
  }
}

TEST(ScoringCaseIo, SyntaxErrorsNameLineAndColumn) {
  const std::string path = std::string(S2SIM_BINARY_DIR) + "/broken_case.json";
  std::ofstream(path) << "{\n  \"format\": \"s2sim-scoring-case/1\",\n  \"token\": ,\n}";
  try {
    read_scoring_case(path);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(path + ":3:"), std::string::npos) << e.what();
  }
}

TEST(ScoringCaseIo, WritingThenReadingGivesTheSameScores) {
  ScoringContext c = test::straight_road();
  test::add_object(c, "lead", ObjectType::kVehicle, {25.0, -1.75, 0.1}, 4.5, 1.9, 3.0, 0.2);
  c.map_polygons.push_back(test::rectangle("lc", maps::MapLayer::kLaneConnector, 30, -3.5, 40, 0));
  c.red_lights[7] = {"lc"};
  RelativeTrajectory t;
  for (int i = 1; i <= 8; ++i) t.poses.push_back({3.7 * i, 0.01 * i * i, 0.002 * i});
  const json doc = scoring_case_json(c, t, "roundtrip");
  const ScoringCase back = parse_scoring_case(json::parse(doc.dump()), "roundtrip.json");
  EXPECT_EQ(back.name, "roundtrip");
  EXPECT_EQ(back.context.objects[9][0].center.x, c.objects[9][0].center.x);
  EXPECT_EQ(back.context.red_lights[7], std::vector<std::string>{"lc"});
  EXPECT_EQ(back.context.ego_history[0].timestamp_us, c.ego_history[0].timestamp_us);
  for (const auto version : {ScorerVersion::kNavsimV1, ScorerVersion::kNavsimV2}) {
    const auto a = SceneScorer(c, version).score(t).final;
    const auto b = SceneScorer(back.context, version).score(back.trajectory).final;
    EXPECT_EQ(a.score, b.score);
    EXPECT_EQ(a.ego_progress, b.ego_progress);
  }
}

}  // namespace
}  // namespace s2sim::scoring
