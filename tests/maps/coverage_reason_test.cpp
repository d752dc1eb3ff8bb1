// Coverage reasons on a hand-made map: a connector turning 45 degrees left out of a road lane.
// When that lane is a 0.6 m stub (an OSM way cut at the map border, as on the Bavarian osmnx
// extract converted with --no-turnarounds), the box 2 m into the connector is turned against the
// stub and pokes its rear-left corner past the stub's dead-end cap while its axis stays on the
// stub: that is the map's edge, not a defect. The same corner outside a long lane (a hole in
// it) stays unexplained. Also a straight lane that kinks 18 degrees left into such a stub (the
// same joined junction once its lanes are smoothed): the front-left corner passes the stub's cap
// 2.92 m along the path from the box centre, beyond the box's half diagonal.

#include <cmath>

#include <gtest/gtest.h>

#include <s2sim/maps/coverage.h>

namespace s2sim::maps {
namespace {

constexpr double kDiagonal = 0.7071067811865476;  // cos and sin of 45 degrees

// The road lane runs along +x and ends at (0.6, 0); the connector leaves there at 45 degrees,
// inside an intersection that covers x >= 0.6. `hole`: a square hole in the road lane around
// where the box's rear-left corner lands.
Map turning_connector_map(double road_length_m, bool hole) {
  MapData d;
  Lane road;
  road.id = "road_0";
  road.roadblock = 0;
  road.centreline = {{0.6 - road_length_m, 0.0}, {0.6, 0.0}};
  road.length_m = road_length_m;
  road.successors = {1};
  road.polygons = {0};
  Lane connector;
  connector.id = ":J_0_0";
  connector.is_connector = true;
  connector.roadblock = 1;
  connector.centreline = {{0.6, 0.0}, {0.6 + 10.0 * kDiagonal, 10.0 * kDiagonal}};
  connector.length_m = 10.0;
  connector.predecessors = {0};
  connector.turn = TurnDirection::kLeft;
  connector.intersection = 0;
  d.lanes = {road, connector};
  Roadblock road_block;
  road_block.id = "road";
  road_block.lanes = {0};
  road_block.successors = {1};
  road_block.polygons = {0};
  Roadblock connector_block;
  connector_block.id = ":J_0";
  connector_block.is_connector = true;
  connector_block.lanes = {1};
  connector_block.predecessors = {0};
  d.roadblocks = {road_block, connector_block};
  Intersection junction;
  junction.id = "J";
  junction.connectors = {1};
  junction.polygons = {1};
  d.intersections = {junction};
  MapPolygon road_area{
      "road",
      MapLayer::kRoadblock,
      {{0.6 - road_length_m, -1.6}, {0.6, -1.6}, {0.6, 1.6}, {0.6 - road_length_m, 1.6}}};
  if (hole) road_area.holes = {{{-0.8, 0.2}, {-0.8, 0.6}, {-0.4, 0.6}, {-0.4, 0.2}}};
  d.polygons = {road_area, MapPolygon{"J",
                                      MapLayer::kIntersection,
                                      {{0.6, -10.0}, {20.0, -10.0}, {20.0, 20.0}, {0.6, 20.0}}}};
  d.polygon_owner = {0, 0};
  return Map(std::move(d));
}

const CoverageFailure* failure_at(const CoverageReport& r, std::uint32_t lane, double progress_m) {
  for (const CoverageFailure& f : r.failures) {
    if (f.lane == lane && std::abs(f.progress_m - progress_m) < 1e-9) return &f;
  }
  return nullptr;
}

TEST(CoverageReason, ACornerPastTheCapOfAShortDeadEndStubIsTheMapEdge) {
  const CoverageReport r = check_coverage(turning_connector_map(0.6, false));
  const CoverageFailure* f = failure_at(r, 1, 2.0);
  ASSERT_NE(f, nullptr);
  // Only the rear-left corner, at (-0.628, 0.397): 0.628 m behind the stub's start.
  EXPECT_EQ(f->outside, 0b00010);
  EXPECT_NEAR(f->worst_distance_m, 0.628, 0.002);
  // The axis sample 2.588 m back lies 0.012 m inside the stub, 0.415 m from the box axis: within
  // the lane's slack of 0.4515 m, so no curve either; before, this box was unexplained.
  EXPECT_NEAR(f->path_deviation_m, 0.415, 0.001);
  EXPECT_EQ(f->reason, CoverageReason::kMapEdge);
  EXPECT_EQ(r.failures_by_reason[static_cast<int>(CoverageReason::kUnexplained)], 0u);
}

TEST(CoverageReason, TheSameCornerInAHoleOfALongLaneStaysUnexplained) {
  const CoverageReport without_hole = check_coverage(turning_connector_map(10.0, false));
  EXPECT_EQ(failure_at(without_hole, 1, 2.0), nullptr);
  const CoverageReport r = check_coverage(turning_connector_map(10.0, true));
  const CoverageFailure* f = failure_at(r, 1, 2.0);
  ASSERT_NE(f, nullptr);
  EXPECT_EQ(f->outside, 0b00010);
  EXPECT_EQ(f->reason, CoverageReason::kUnexplained);
}

// Lane 0 runs along +x to (0, 0), lane 1 (a 0.6 m dead-end stub) on from there, turned 18 degrees
// left. Lane 0's area includes the wedge on the outer side of the kink, as the importer's joint
// pieces do.
Map kinked_stub_map() {
  const double c = std::cos(18.0 * M_PI / 180.0), s = std::sin(18.0 * M_PI / 180.0);
  MapData d;
  Lane road;
  road.id = "road_0";
  road.centreline = {{-10.31, 0.0}, {0.0, 0.0}};
  road.length_m = 10.31;
  road.successors = {1};
  road.polygons = {0};
  Lane stub;
  stub.id = "stub_0";
  stub.roadblock = 1;
  stub.centreline = {{0.0, 0.0}, {0.6 * c, 0.6 * s}};
  stub.length_m = 0.6;
  stub.predecessors = {0};
  stub.polygons = {1};
  d.lanes = {road, stub};
  Roadblock road_block;
  road_block.id = "road";
  road_block.lanes = {0};
  road_block.successors = {1};
  road_block.polygons = {0};
  Roadblock stub_block;
  stub_block.id = "stub";
  stub_block.lanes = {1};
  stub_block.predecessors = {0};
  stub_block.polygons = {1};
  d.roadblocks = {road_block, stub_block};
  const Point2 left{-1.6 * s, 1.6 * c}, end{0.6 * c, 0.6 * s};
  d.polygons = {MapPolygon{"road",
                           MapLayer::kRoadblock,
                           {{-10.31, -1.6},
                            {-left.x, -left.y},
                            {end.x - left.x, end.y - left.y},
                            {0.0, 0.0},
                            {0.0, 1.6},
                            {-10.31, 1.6}}},
                MapPolygon{"stub",
                           MapLayer::kRoadblock,
                           {{-left.x, -left.y},
                            {end.x - left.x, end.y - left.y},
                            {end.x + left.x, end.y + left.y},
                            {left.x, left.y}}}};
  d.polygon_owner = {0, 1};
  return Map(std::move(d));
}

TEST(CoverageReason, ACornerInsideAKinkPastTheCapOfAShortDeadEndStubIsTheMapEdge) {
  const CoverageReport r = check_coverage(kinked_stub_map());
  // The box 2.31 m before the kink: its front-left corner (0.278, 1.1485) lies 0.619 m along the
  // stub, 1.006 m left of it, i.e. 0.019 m past its cap; the path ends 2.91 m ahead.
  const CoverageFailure* f = failure_at(r, 0, 8.0);
  ASSERT_NE(f, nullptr);
  EXPECT_EQ(f->outside, 0b00001);
  EXPECT_NEAR(f->worst_distance_m, 0.019, 0.002);
  EXPECT_LT(f->path_deviation_m, 0.1);
  EXPECT_EQ(f->reason, CoverageReason::kMapEdge);
  EXPECT_EQ(r.failures_by_reason[static_cast<int>(CoverageReason::kUnexplained)], 0u);
}

}  // namespace
}  // namespace s2sim::maps
