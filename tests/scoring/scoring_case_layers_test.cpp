// Map object ids in scoring cases are unique per layer only (nuPlan's map tables): SUMO names the
// junction of a split edge like the edge, so one id is both a roadblock and an intersection.
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include <s2sim/scoring/drivable_map.h>
#include <s2sim/scoring/scene_scorer.h>
#include <s2sim/scoring/scoring_case.h>

namespace s2sim::scoring {
namespace {

using nlohmann::json;

json reference_case() {
  std::ifstream in(std::string(S2SIM_SHARED_DIR) +
                   "/reference/vectors/scoring_cases/008_nc_static_cone_half.json");
  return json::parse(in);
}

TEST(ScoringCaseLayers, AnIdMayBeARoadblockAndAnIntersection) {
  json doc = reference_case();
  // An intersection over the start of roadblock rb1, named like it (as `a0_a1.-40` on arterial).
  doc["map"]["polygons"].push_back({{"id", "rb1"},
                                    {"type", "intersection"},
                                    {"points",
                                     {{664100.0, 3996994.75},
                                      {664120.0, 3996994.75},
                                      {664120.0, 3997005.25},
                                      {664100.0, 3997005.25}}}});
  const ScoringCase sc = parse_scoring_case(doc, "layers.json");
  ASSERT_EQ(sc.context.map_polygons.size(), 12u);

  const DrivableMap map(sc.context.map_polygons, sc.context.route_lane_ids);
  EXPECT_EQ(map.num_objects(), 12u);
  const auto roadblock = map.find_object("rb1", maps::MapLayer::kRoadblock);
  const auto intersection = map.find_object("rb1", maps::MapLayer::kIntersection);
  ASSERT_TRUE(roadblock.has_value());
  ASSERT_TRUE(intersection.has_value());
  EXPECT_NE(*roadblock, *intersection);
  ASSERT_EQ(map.object_polygons(*intersection).size(), 1u);
  EXPECT_EQ(map.polygon(map.object_polygons(*intersection)[0]).layer,
            maps::MapLayer::kIntersection);
  EXPECT_FALSE(map.find_object("rb1", maps::MapLayer::kLane).has_value());
  EXPECT_TRUE(map.in_intersection({664110.0, 3997000.0}));
  EXPECT_FALSE(map.in_intersection({664130.0, 3997000.0}));

  // More drivable area where the case already stays on the road: NAVSIM's v1 values unchanged.
  const SceneScorer scorer(sc.context, ScorerVersion::kNavsimV1);
  const SubScores s = scorer.score(sc.trajectory).final;
  EXPECT_EQ(s.no_at_fault_collisions, 0.5);
  EXPECT_EQ(s.drivable_area_compliance, 1.0);
  EXPECT_NEAR(s.score, 0.2916666666666667, 1e-12);
}

TEST(ScoringCaseLayers, WritingAndReadingKeepsBothObjects) {
  json doc = reference_case();
  doc["map"]["polygons"].push_back(
      {{"id", "rb0"},
       {"type", "intersection"},
       {"points", {{663920.0, 3996994.75}, {663940.0, 3996994.75}, {663940.0, 3997005.25}}}});
  const ScoringCase sc = parse_scoring_case(doc, "layers.json");
  const ScoringCase again =
      parse_scoring_case(scoring_case_json(sc.context, sc.trajectory), "again.json");
  ASSERT_EQ(again.context.map_polygons.size(), 12u);
  EXPECT_EQ(again.context.map_polygons.back().id, "rb0");
  EXPECT_EQ(again.context.map_polygons.back().layer, maps::MapLayer::kIntersection);
  EXPECT_EQ(again.context.map_polygons.front().id, "rb0");
  EXPECT_EQ(again.context.map_polygons.front().layer, maps::MapLayer::kRoadblock);
}

}  // namespace
}  // namespace s2sim::scoring
