#include "s2sim/scoring/pdm_corridor.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include <s2sim/maps/centreline.h>

namespace s2sim::scoring {
namespace {

Bounds joined(const Bounds& a, const Bounds& b) {
  return {std::min(a.min_x, b.min_x), std::min(a.min_y, b.min_y), std::max(a.max_x, b.max_x),
          std::max(a.max_y, b.max_y)};
}

}  // namespace

PdmCorridor::PdmCorridor(std::vector<Point2> line, double radius_m)
    : line_(std::move(line)), radius_m_(radius_m) {
  // Consecutive duplicates carry no direction.
  line_.erase(
      std::unique(line_.begin(), line_.end(),
                  [](const Point2& a, const Point2& b) { return a.x == b.x && a.y == b.y; }),
      line_.end());
  if (line_.size() >= 2) {
    caps_[0] = cap(line_[1], line_[0]);
    caps_[1] = cap(line_[line_.size() - 2], line_.back());
  } else {
    const Point2 c = line_.front();
    caps_[0] = {Point2{c.x + radius_m_, c.y + radius_m_}, Point2{c.x - radius_m_, c.y + radius_m_},
                Point2{c.x - radius_m_, c.y - radius_m_}, Point2{c.x + radius_m_, c.y - radius_m_}};
    caps_[1] = caps_[0];
  }
  // Everything within the radius of the line lies in the line's box grown by the radius; only
  // the caps' outer corners can stick out of it (on a line not parallel to an axis).
  const Bounds line_bounds = bounds_of(line_);
  bounds_ = {line_bounds.min_x - radius_m_, line_bounds.min_y - radius_m_,
             line_bounds.max_x + radius_m_, line_bounds.max_y + radius_m_};
  bounds_ = joined(bounds_, joined(bounds_of(caps_[0]), bounds_of(caps_[1])));
}

bool PdmCorridor::intersects(std::span<const Point2> ring) const {
  const Bounds rb = bounds_of(ring);
  if (!bounds_overlap(rb, bounds_)) return false;
  if (ring_intersects_quad(ring, caps_[0]) || ring_intersects_quad(ring, caps_[1])) return true;
  if (line_.size() < 2) return false;
  if (ring_strictly_contains(ring, line_[0])) return true;
  for (std::size_t i = 0; i + 1 < line_.size(); ++i) {
    const Bounds sb{std::min(line_[i].x, line_[i + 1].x) - radius_m_,
                    std::min(line_[i].y, line_[i + 1].y) - radius_m_,
                    std::max(line_[i].x, line_[i + 1].x) + radius_m_,
                    std::max(line_[i].y, line_[i + 1].y) + radius_m_};
    if (!bounds_overlap(sb, rb)) continue;
    // Distance from the segment to the polygon: vertex-to-edge distances, then (when they all
    // exceed the radius) a crossing.
    const Point2& a = line_[i];
    const Point2& b = line_[i + 1];
    for (const Point2& v : ring) {
      if (maps::point_to_segment_distance(v, a, b) <= radius_m_) return true;
    }
    for (std::size_t j = 0; j < ring.size(); ++j) {
      const Point2& c = ring[j];
      const Point2& d = ring[(j + 1) % ring.size()];
      if (maps::point_to_segment_distance(a, c, d) <= radius_m_ ||
          maps::point_to_segment_distance(b, c, d) <= radius_m_ || segments_intersect(a, b, c, d)) {
        return true;
      }
    }
  }
  return false;
}

bool PdmCorridor::intersects(const maps::MapPolygon& polygon) const {
  if (!intersects(std::span<const Point2>(polygon.ring))) return false;
  for (const auto& hole : polygon.holes) {
    if (inside_ring(hole)) return false;
  }
  return true;
}

// Whether the whole corridor lies strictly inside `ring`: no edge of the ring comes within the
// corridor and one of its points is inside.
bool PdmCorridor::inside_ring(std::span<const Point2> ring) const {
  if (line_.size() < 2 || !ring_strictly_contains(ring, line_[0])) return false;
  for (std::size_t j = 0; j < ring.size(); ++j) {
    const Point2& c = ring[j];
    const Point2& d = ring[(j + 1) % ring.size()];
    if (segment_intersects_quad(c, d, caps_[0]) || segment_intersects_quad(c, d, caps_[1])) {
      return false;
    }
    for (std::size_t i = 0; i + 1 < line_.size(); ++i) {
      if (segment_distance(line_[i], line_[i + 1], c, d) <= radius_m_) return false;
    }
  }
  return true;
}

// The square cap beyond `end`, coming from `from`.
Quad PdmCorridor::cap(const Point2& from, const Point2& end) const {
  const double dx = end.x - from.x, dy = end.y - from.y;
  const double n = std::sqrt(dx * dx + dy * dy);
  const double ux = dx / n * radius_m_, uy = dy / n * radius_m_;  // along
  const double vx = -uy, vy = ux;                                 // across
  return {Point2{end.x + ux + vx, end.y + uy + vy}, Point2{end.x + vx, end.y + vy},
          Point2{end.x - vx, end.y - vy}, Point2{end.x + ux - vx, end.y + uy - vy}};
}

}  // namespace s2sim::scoring
