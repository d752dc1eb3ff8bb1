// Discrete baseline headings as nuPlan's map API derives them (compute_linestring_heading):
// forward differences, the last point repeating the one before; no smoothing at kinks.
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include <s2sim/scoring/lane_baseline.h>

namespace s2sim::scoring {
namespace {

TEST(ForwardDifferenceHeadings, AnLTurnsAtItsCornerAndTheLastPointRepeats) {
  // (0,0) -> (10,0) -> (10,10): the corner looks up the second leg (pi/2, not the pi/4 a mean
  // of the two legs would give), and the end point repeats it.
  const std::vector<sim::Point2> l = {{0, 0}, {10, 0}, {10, 10}};
  const std::vector<double> h = forward_difference_headings(l);
  ASSERT_EQ(h.size(), 3u);
  EXPECT_EQ(h[0], 0.0);
  EXPECT_DOUBLE_EQ(h[1], M_PI / 2);
  EXPECT_DOUBLE_EQ(h[2], M_PI / 2);
}

TEST(ForwardDifferenceHeadings, ZigzagRepeatedPointAndDegenerateInputs) {
  // The last point takes the last segment's heading (-pi/4), not the first's.
  const std::vector<double> z =
      forward_difference_headings(std::vector<sim::Point2>{{0, 0}, {1, 1}, {2, 1}, {3, 0}});
  ASSERT_EQ(z.size(), 4u);
  EXPECT_DOUBLE_EQ(z[0], M_PI / 4);
  EXPECT_EQ(z[1], 0.0);
  EXPECT_DOUBLE_EQ(z[2], -M_PI / 4);
  EXPECT_DOUBLE_EQ(z[3], -M_PI / 4);
  // numpy's arctan2(0, 0) = 0 for a repeated point (nuPlan does not skip it).
  const std::vector<double> r =
      forward_difference_headings(std::vector<sim::Point2>{{0, 0}, {0, 1}, {0, 1}, {-1, 1}});
  EXPECT_DOUBLE_EQ(r[0], M_PI / 2);
  EXPECT_EQ(r[1], 0.0);
  EXPECT_DOUBLE_EQ(r[2], M_PI);
  EXPECT_DOUBLE_EQ(r[3], M_PI);
  EXPECT_EQ(forward_difference_headings(std::vector<sim::Point2>{{3, 4}}),
            std::vector<double>{0.0});
  EXPECT_TRUE(forward_difference_headings(std::vector<sim::Point2>{}).empty());
}

TEST(DiscreteBaseline, DensifiesTheShapeAndTurnsAtTheVertex) {
  maps::Lane lane;
  lane.centreline = {{0, 0}, {10, 0}, {10, 10}};
  const std::vector<sim::Pose2> path = discrete_baseline(lane, 4.0);
  // Each 10 m leg in ceil(10 / 4) = 3 equal steps.
  ASSERT_EQ(path.size(), 7u);
  EXPECT_DOUBLE_EQ(path[1].x, 10.0 / 3.0);
  EXPECT_EQ(path[2].heading, 0.0);  // the last point before the corner: still along +x
  EXPECT_EQ(path[3].x, 10.0);       // the corner itself is kept exactly
  EXPECT_EQ(path[3].y, 0.0);
  EXPECT_DOUBLE_EQ(path[3].heading, M_PI / 2);
  EXPECT_DOUBLE_EQ(path[6].heading, M_PI / 2);
  EXPECT_DOUBLE_EQ(path[6].y, 10.0);
}

}  // namespace
}  // namespace s2sim::scoring
