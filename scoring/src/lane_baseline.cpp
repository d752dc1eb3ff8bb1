#include "s2sim/scoring/lane_baseline.h"

#include <cmath>
#include <limits>

#include <s2sim/maps/centreline.h>

namespace s2sim::scoring {

std::vector<double> forward_difference_headings(std::span<const sim::Point2> points) {
  if (points.size() < 2) return std::vector<double>(points.size(), 0.0);
  std::vector<double> heading(points.size());
  for (std::size_t i = 0; i + 1 < points.size(); ++i) {
    // np.arctan2 of np.diff: a repeated point gives atan2(0, 0) = 0, as in nuPlan.
    heading[i] = std::atan2(points[i + 1].y - points[i].y, points[i + 1].x - points[i].x);
  }
  heading.back() = heading[heading.size() - 2];
  return heading;
}

std::vector<sim::Pose2> discrete_baseline(const maps::Lane& lane, double spacing_m) {
  const std::vector<sim::Point2> points = maps::densify_polyline(lane.centreline, spacing_m);
  const std::vector<double> heading = forward_difference_headings(points);
  std::vector<sim::Pose2> out;
  out.reserve(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    out.push_back({points[i].x, points[i].y, heading[i]});
  }
  return out;
}

std::size_t nearest_discrete_point(std::span<const sim::Pose2> path, const sim::Point2& p) {
  std::size_t best = 0;
  double best_d = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < path.size(); ++i) {
    const double dx = path[i].x - p.x, dy = path[i].y - p.y;
    const double d = std::sqrt(dx * dx + dy * dy);
    if (d < best_d) {
      best_d = d;
      best = i;
    }
  }
  return best;
}

}  // namespace s2sim::scoring
