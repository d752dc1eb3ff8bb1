// Centerline::project and ::distance answer as shapely's in-order scan does (the first nearest
// segment wins), although the search starts at the nearest chunk of segments.

#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

#include <gtest/gtest.h>

#include <s2sim/scoring/centerline.h>

namespace s2sim::scoring {
namespace {

// shapely's LineString.project without any pruning: every segment in order, strict <.
double brute_project(const std::vector<Point2>& pts, const Point2& p, double& distance) {
  double best = std::numeric_limits<double>::infinity();
  std::size_t best_i = 0;
  for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
    const double d = point_to_segment_distance(p, pts[i], pts[i + 1]);
    if (d < best) {
      best = d;
      best_i = i;
    }
  }
  distance = best;
  double start = 0.0;
  for (std::size_t i = 0; i < best_i; ++i)
    start += std::hypot(pts[i + 1].x - pts[i].x, pts[i + 1].y - pts[i].y);
  const Point2& a = pts[best_i];
  const Point2& b = pts[best_i + 1];
  const double factor = maps::projection_factor(p, a, b);
  const double length = std::hypot(b.x - a.x, b.y - a.y);
  if (factor <= 0.0) return start;
  return start + std::min(factor, 1.0) * length;
}

// 0..100 m along y = 0 in 1 m steps, up to y = 10, back along y = 10; the way back dips to
// y = 7 at x = 56, so the chunk holding the way back near x = 50 has the box nearest (50, 5).
std::vector<Point2> u_turn() {
  std::vector<Point2> pts;
  for (int x = 0; x <= 100; ++x) pts.push_back({double(x), 0.0});
  for (int x = 100; x >= 0; --x) pts.push_back({double(x), x == 56 ? 7.0 : 10.0});
  return pts;
}

TEST(Centerline, ATieGoesToTheFirstSegmentEvenWhenALaterChunkIsNearer) {
  const Centerline line(u_turn());
  // (50, 5) is 5 m from (50, 0) on the way out and from (50, 10) on the way back.
  EXPECT_EQ(line.project({50.0, 5.0}), 50.0);
  EXPECT_EQ(line.distance({50.0, 5.0}), 5.0);
  // Slightly nearer the way back: it wins, 100 + 10 m and 50 segments along (two of them the
  // dip's, sqrt(10) m each).
  EXPECT_NEAR(line.project({50.0, 5.5}), 158.0 + 2.0 * std::sqrt(10.0), 1e-9);
}

TEST(Centerline, AgreesWithTheInOrderScanEverywhere) {
  const std::vector<Point2> pts = u_turn();
  const Centerline line(pts);
  int checked = 0;
  for (double x = -20.0; x <= 120.0; x += 1.25) {
    for (double y = -15.0; y <= 25.0; y += 0.625) {
      double distance = 0.0;
      const double expected = brute_project(pts, {x, y}, distance);
      ASSERT_EQ(line.project({x, y}), expected) << x << ", " << y;
      ASSERT_EQ(line.distance({x, y}), distance) << x << ", " << y;
      ++checked;
    }
  }
  EXPECT_EQ(checked, 113 * 65);
}

}  // namespace
}  // namespace s2sim::scoring
