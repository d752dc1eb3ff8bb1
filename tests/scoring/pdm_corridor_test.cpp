// PDM-Closed's leader corridor (NAVSIM: the path substring buffered by half the ego width with
// square caps): its envelope includes the caps' outer corners, so an object touching only such a
// corner is a leader candidate, as it is for NAVSIM's STRtree query with `intersects`.
#include <cmath>
#include <memory>
#include <vector>

#include <gtest/gtest.h>

#include <s2sim/scoring/pdm_closed.h>
#include <s2sim/scoring/pdm_corridor.h>
#include <s2sim/scoring/polygon_predicates.h>
#include <s2sim/sim/oriented_box.h>
#include <s2sim/sim/vehicle_parameters.h>

namespace s2sim::scoring {
namespace {

Quad square(double cx, double cy, double half) {
  return {Point2{cx + half, cy + half}, Point2{cx - half, cy + half}, Point2{cx - half, cy - half},
          Point2{cx + half, cy - half}};
}

TEST(PdmCorridor, EnvelopeReachesTheSquareCapsOuterCorners) {
  // A diagonal line: the caps' outer corners lie radius * sqrt(2) beyond its ends along the
  // axes, farther than the line's box grown by the radius (-1 .. 11).
  const PdmCorridor corridor({{0, 0}, {10, 10}}, 1.0);
  EXPECT_NEAR(corridor.bounds().min_x, -std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(corridor.bounds().min_y, -std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(corridor.bounds().max_x, 10.0 + std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(corridor.bounds().max_y, 10.0 + std::sqrt(2.0), 1e-12);
  // Along an axis the caps add nothing beyond the grown box.
  const PdmCorridor straight({{0, 0}, {10, 0}}, 1.0);
  EXPECT_EQ(straight.bounds().max_x, 11.0);
  EXPECT_EQ(straight.bounds().max_y, 1.0);
  EXPECT_EQ(straight.bounds().min_x, -1.0);
}

TEST(PdmCorridor, AnObjectTouchingOnlyACapCornerIntersects) {
  const PdmCorridor corridor({{0, 0}, {10, 10}}, 1.0);
  // The end cap's outer corner (10, 10 + sqrt 2) pokes 0.01 m into this square, which is 1.40 m
  // from the line's end: outside the round buffer, inside the square cap.
  const double corner_y = 10.0 + std::sqrt(2.0);
  EXPECT_TRUE(corridor.intersects(square(10.0, corner_y - 0.01 + 0.1, 0.1)));
  EXPECT_FALSE(corridor.intersects(square(10.0, corner_y + 0.01 + 0.1, 0.1)));
  // The start cap's corner (-sqrt 2, 0) likewise.
  EXPECT_TRUE(corridor.intersects(square(-std::sqrt(2.0) + 0.01 - 0.1, 0.0, 0.1)));
  EXPECT_FALSE(corridor.intersects(square(-std::sqrt(2.0) - 0.01 - 0.1, 0.0, 0.1)));
  // Beside the cap, where the cap is cut off by its side: exact, not a bounding-box answer.
  EXPECT_FALSE(corridor.intersects(square(10.0 + 1.2, 10.0 + 1.2, 0.05)));
}

// A one-lane road at 45 degrees (lane half-width 2 m, so the +-1 m offset paths leave it) with a
// centreline point every metre, the ego 0.5 m along it at 10 m/s, limit 15 m/s. The corridor is
// the path's own points 0.5 .. 75.5 m along (PDMPath.substring), so it ends at E = 75 (c, c).
// (Half a metre keeps the ends off the points: at 0 m the 75 m point falls just outside.)
PdmClosedInputs diagonal_road() {
  const double c = std::sqrt(0.5);
  const auto rotated = [c](std::string id, maps::MapLayer layer, double along0, double across0,
                           double along1, double across1) {
    maps::MapPolygon p{std::move(id), layer, {}};
    for (const auto& [a, b] : {std::pair{along0, across0}, std::pair{along1, across0},
                               std::pair{along1, across1}, std::pair{along0, across1}}) {
      p.ring.push_back({c * (a - b), c * (a + b)});
    }
    return p;
  };
  const std::vector<maps::MapPolygon> polygons = {
      rotated("rb", maps::MapLayer::kRoadblock, -50, -2, 250, 2),
      rotated("lane", maps::MapLayer::kLane, -50, -2, 250, 2)};
  PdmClosedInputs in;
  in.map = std::make_shared<DrivableMap>(polygons, std::vector<std::string>{"lane"});
  for (int i = -40; i <= 240; ++i) in.centerline.push_back({c * i, c * i, M_PI / 4});
  in.ego.x = 0.5 * c;
  in.ego.y = 0.5 * c;
  in.ego.heading = M_PI / 4;
  in.ego.vx = 10.0;
  in.speed_limit_mps = 15.0;
  return in;
}

double speed_between(const PdmClosedPlan& plan, int k) {
  return std::hypot(plan.trajectory[k + 1].x - plan.trajectory[k].x,
                    plan.trajectory[k + 1].y - plan.trajectory[k].y) /
         0.1;
}

TEST(PdmClosed, AConeTouchingOnlyTheCorridorsCapCornerIsTheLeader) {
  PdmClosedInputs in = diagonal_road();
  const PdmClosedPlan free_plan = plan_pdm_closed(in);
  const double c = std::sqrt(0.5);
  const double radius = sim::pacifica_parameters().width / 2.0;
  // A 0.5 m cone whose lower edge is 0.02 m below the end cap's outer corner (E.x, E.y + r sqrt 2)
  // and 0.46 m above the line's box grown by the radius.
  const double cone_y = 75.0 * c + radius * std::sqrt(2.0) - 0.02 + 0.25;
  in.objects.push_back({"cone", ObjectType::kTrafficCone, {75.0 * c, cone_y, 0.0}, 0.5, 0.5});
  const PdmClosedPlan plan = plan_pdm_closed(in);
  ASSERT_EQ(plan.chosen_proposal, 4);  // the centreline at the full limit, with and without
  ASSERT_EQ(free_plan.chosen_proposal, 4);

  // Steps 0 and 1 are the same (the zero-leader quirk); at step 2 NAVSIM's IDM sees the cone as
  // leader: progress = ego progress + polygon distance from the ego at step 1, speed 0.
  EXPECT_NEAR(speed_between(plan, 1), 9.7, 1e-9);
  const double progress_1 = 40.5 + 1.0;  // the path starts 40.5 m behind the ego; 10 m/s for 0.1 s
  const sim::EgoFootprint ego_1 =
      sim::ego_footprint(plan.trajectory[1], sim::pacifica_parameters());
  const Quad cone = square(75.0 * c, cone_y, 0.25);
  const double gap_m = ring_distance(ego_1.corners, cone);
  // About the cap's far end (75 m + r) minus the ego's front bumper at step 1 (1.5 m + 4.049 m).
  EXPECT_NEAR(gap_m, 75.0 + radius - 1.5 - sim::pacifica_parameters().front_length, 0.3);
  const IdmPolicy fastest{15.0, 1.0, 1.5, 1.5, 3.0};
  const IdmState expected =
      idm_step({progress_1, 9.7}, {progress_1 + gap_m, 0.0, 0.0}, fastest, 0.1);
  EXPECT_NEAR(speed_between(plan, 2), expected.velocity_mps, 1e-9);
  // Without the cone the road is free up to the path's end (280 m), a different number.
  EXPECT_GT(speed_between(free_plan, 2) - speed_between(plan, 2), 0.03);
  // Following a standing leader, the plan ends well short of the free one.
  const auto travelled = [](const PdmClosedPlan& p) {
    return std::hypot(p.trajectory.back().x, p.trajectory.back().y);  // from the path's 0 m
  };
  EXPECT_LT(travelled(plan), travelled(free_plan) - 5.0);
}

}  // namespace
}  // namespace s2sim::scoring
