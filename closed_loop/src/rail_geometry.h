#pragma once

// Geometry of the IDM agents' occupancy map: shapes as unions of convex quads (nuPlan uses
// shapely polygons), lane paths with arc lengths and their flat-capped buffers.

#include <algorithm>
#include <cmath>
#include <limits>
#include <span>
#include <vector>

#include <s2sim/scoring/polygon_predicates.h>
#include <s2sim/sim/oriented_box.h>

namespace s2sim::closed_loop {

using scoring::Bounds;
using scoring::Quad;
using sim::Point2;
using sim::Pose2;

// A geometry of the occupancy map: a union of convex quads with their joint bounds.
struct Shape {
  std::vector<Quad> quads;
  Bounds bounds;
};

inline void close_bounds(Shape& s) {
  s.bounds = scoring::bounds_of(s.quads.front());
  for (const Quad& q : s.quads) {
    const Bounds b = scoring::bounds_of(q);
    s.bounds = {std::min(s.bounds.min_x, b.min_x), std::min(s.bounds.min_y, b.min_y),
                std::max(s.bounds.max_x, b.max_x), std::max(s.bounds.max_y, b.max_y)};
  }
}

inline bool shapes_intersect(const Shape& a, const Shape& b) {
  if (!scoring::bounds_overlap(a.bounds, b.bounds)) return false;
  for (const Quad& qa : a.quads) {
    const Bounds ba = scoring::bounds_of(qa);
    for (const Quad& qb : b.quads) {
      if (scoring::bounds_overlap(ba, scoring::bounds_of(qb)) && scoring::quads_intersect(qa, qb))
        return true;
    }
  }
  return false;
}

inline double shape_distance(const Shape& a, const Shape& b) {
  double best = std::numeric_limits<double>::infinity();
  for (const Quad& qa : a.quads) {
    for (const Quad& qb : b.quads) {
      best = std::min(best, scoring::ring_distance(qa, qb));
      if (best == 0.0) return 0.0;
    }
  }
  return best;
}

inline Shape box_shape(const Pose2& center, double length, double width) {
  Shape s;
  s.quads.push_back(sim::OrientedBox{center, length, width}.corners());
  close_bounds(s);
  return s;
}

// A polyline with its arc lengths.
struct Path {
  std::vector<Point2> points;
  std::vector<double> s;  // arc length at each point

  double length() const { return s.empty() ? 0.0 : s.back(); }

  void append(std::span<const Point2> more) {
    for (const Point2& p : more) {
      if (!points.empty() && p.x == points.back().x && p.y == points.back().y) continue;
      const double ds =
          points.empty() ? 0.0 : std::hypot(p.x - points.back().x, p.y - points.back().y);
      s.push_back(s.empty() ? 0.0 : s.back() + ds);
      points.push_back(p);
    }
  }

  std::size_t segment_at(double at) const {
    const auto it = std::upper_bound(s.begin(), s.end(), at);
    const std::size_t i = it == s.begin() ? 0 : static_cast<std::size_t>(it - s.begin()) - 1;
    return std::min(i, points.size() - 2);
  }

  Pose2 pose_at(double at) const {
    const std::size_t i = segment_at(at);
    const Point2& a = points[i];
    const Point2& b = points[i + 1];
    const double len = s[i + 1] - s[i];
    const double f = len > 0.0 ? std::clamp((at - s[i]) / len, 0.0, 1.0) : 0.0;
    return {a.x + f * (b.x - a.x), a.y + f * (b.y - a.y), std::atan2(b.y - a.y, b.x - a.x)};
  }

  // The part [from, to] of the path buffered by half_width with flat caps, one quad per segment.
  void buffer(double from, double to, double half_width, std::vector<Quad>& out) const {
    from = std::clamp(from, 0.0, length());
    to = std::clamp(to, 0.0, length());
    if (to <= from) return;
    for (std::size_t i = segment_at(from); i + 1 < points.size() && s[i] < to; ++i) {
      const double a = std::max(from, s[i]);
      const double b = std::min(to, s[i + 1]);
      if (b <= a) continue;
      const Pose2 pa = pose_at(a);
      const Pose2 pb = pose_at(b);
      const double h = std::atan2(points[i + 1].y - points[i].y, points[i + 1].x - points[i].x);
      const double nx = -std::sin(h) * half_width;
      const double ny = std::cos(h) * half_width;
      // FL, RL, RR, FR as a box would be.
      out.push_back(Quad{Point2{pb.x + nx, pb.y + ny}, Point2{pa.x + nx, pa.y + ny},
                         Point2{pa.x - nx, pa.y - ny}, Point2{pb.x - nx, pb.y - ny}});
    }
  }
};

// Nearest point of a polyline: arc length and the heading of its segment.
struct Projection {
  double s = 0.0;
  double heading = 0.0;
  double distance = std::numeric_limits<double>::infinity();
};

inline Projection project(std::span<const Point2> line, const Point2& p) {
  Projection best;
  double at = 0.0;
  for (std::size_t i = 0; i + 1 < line.size(); ++i) {
    const Point2& a = line[i];
    const Point2& b = line[i + 1];
    const double dx = b.x - a.x, dy = b.y - a.y;
    const double len2 = dx * dx + dy * dy;
    const double len = std::sqrt(len2);
    const double f =
        len2 > 0.0 ? std::clamp(((p.x - a.x) * dx + (p.y - a.y) * dy) / len2, 0.0, 1.0) : 0.0;
    const double d = std::hypot(a.x + f * dx - p.x, a.y + f * dy - p.y);
    if (d < best.distance) best = {at + f * len, std::atan2(dy, dx), d};
    at += len;
  }
  return best;
}

}  // namespace s2sim::closed_loop
