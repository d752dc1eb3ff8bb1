#include "s2sim/scoring/centerline.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <s2sim/maps/centreline.h>

namespace s2sim::scoring {
namespace {

using maps::projection_factor;

constexpr std::size_t kChunkSegments = 16;

double point_distance(const Point2& a, const Point2& b) {
  const double dx = a.x - b.x;
  const double dy = a.y - b.y;
  return std::sqrt(dx * dx + dy * dy);
}

// Distance from p to an axis-aligned box, slightly shrunk so rounding can never make it exceed
// the computed distance to a segment inside the box.
double box_lower_bound(const Point2& p, double min_x, double min_y, double max_x, double max_y) {
  const double dx = std::max({min_x - p.x, 0.0, p.x - max_x});
  const double dy = std::max({min_y - p.y, 0.0, p.y - max_y});
  return std::sqrt(dx * dx + dy * dy) * (1.0 - 1e-9);
}

}  // namespace

Centerline::Centerline(std::vector<Point2> points) : points_(std::move(points)) {
  if (points_.size() < 2) throw std::invalid_argument("Centerline: needs at least 2 points");
  const std::size_t segments = points_.size() - 1;
  segment_start_.resize(segments);
  double measure = 0.0;
  for (std::size_t i = 0; i < segments; ++i) {
    segment_start_[i] = measure;
    measure += point_distance(points_[i], points_[i + 1]);
  }
  length_ = measure;
  for (std::size_t first = 0; first < segments; first += kChunkSegments) {
    const std::size_t last = std::min(first + kChunkSegments, segments);
    Chunk c{points_[first].x, points_[first].y, points_[first].x, points_[first].y, first, last};
    for (std::size_t i = first; i <= last; ++i) {
      c.min_x = std::min(c.min_x, points_[i].x);
      c.min_y = std::min(c.min_y, points_[i].y);
      c.max_x = std::max(c.max_x, points_[i].x);
      c.max_y = std::max(c.max_y, points_[i].y);
    }
    chunks_.push_back(c);
  }
}

std::size_t Centerline::nearest_segment(const Point2& p, double& distance) const {
  // The chunk nearest by box first: its distance then prunes most other chunks, where scanning
  // from the start would search every chunk until one near p. The result is still the first
  // nearest segment, as a scan in order gives (GEOS): ties go to the lower index.
  std::size_t seed = 0;
  double seed_bound = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < chunks_.size(); ++k) {
    const Chunk& c = chunks_[k];
    const double bound = box_lower_bound(p, c.min_x, c.min_y, c.max_x, c.max_y);
    if (bound < seed_bound) {
      seed_bound = bound;
      seed = k;
    }
  }
  double best = std::numeric_limits<double>::infinity();
  std::size_t best_index = 0;
  const auto scan = [&](const Chunk& c) {
    for (std::size_t i = c.first; i < c.last; ++i) {
      const double d = point_to_segment_distance(p, points_[i], points_[i + 1]);
      if (d < best || (d == best && i < best_index)) {
        best = d;
        best_index = i;
      }
    }
  };
  if (!chunks_.empty()) scan(chunks_[seed]);
  for (std::size_t k = 0; k < chunks_.size(); ++k) {
    const Chunk& c = chunks_[k];
    if (k == seed || box_lower_bound(p, c.min_x, c.min_y, c.max_x, c.max_y) > best) continue;
    scan(c);
  }
  distance = best;
  return best_index;
}

double Centerline::project(const Point2& p) const {
  if (empty()) return 0.0;
  double d = 0.0;
  const std::size_t i = nearest_segment(p, d);
  const Point2& a = points_[i];
  const Point2& b = points_[i + 1];
  const double factor = projection_factor(p, a, b);
  const double start = segment_start_[i];
  if (factor <= 0.0) return start;
  const double seg_length = point_distance(a, b);
  if (factor <= 1.0) return start + factor * seg_length;
  return start + seg_length;
}

double Centerline::distance(const Point2& p) const {
  if (empty()) return std::numeric_limits<double>::infinity();
  double d = 0.0;
  nearest_segment(p, d);
  return d;
}

}  // namespace s2sim::scoring
