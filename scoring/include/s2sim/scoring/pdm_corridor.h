#pragma once

#include <array>
#include <span>
#include <vector>

#include <s2sim/maps/map_polygon.h>
#include <s2sim/scoring/polygon_predicates.h>

namespace s2sim::scoring {

// The driving corridor PDM-Closed searches leading agents in: a path substring buffered by half
// the ego width with square caps (NAVSIM: `LineString.buffer(width / 2, cap_style=square)`).
// Round joins are modelled exactly (a point is inside when its distance to the polyline is at most
// the radius); GEOS approximates them by 16 segments per quadrant, which differs only for
// objects grazing a bend's outer edge. A one-point line is GEOS's axis-aligned square.
class PdmCorridor {
 public:
  // `line` must have at least one point; consecutive duplicates are dropped.
  PdmCorridor(std::vector<Point2> line, double radius_m);

  // Whether the closed corridor meets the closed polygon `ring` (shapely `intersects`).
  bool intersects(std::span<const Point2> ring) const;
  // The same for a map polygon: it must meet the outer ring's area and the corridor must not lie
  // in the open interior of one of its holes.
  bool intersects(const maps::MapPolygon& polygon) const;

  // The corridor's envelope (what NAVSIM's STRtree compares first): the line's box grown by the
  // radius, joined with the square caps, whose outer corners reach radius * sqrt(2) beyond the
  // line's ends.
  const Bounds& bounds() const { return bounds_; }
  // The square caps beyond the first and the last point.
  const std::array<Quad, 2>& caps() const { return caps_; }

 private:
  bool inside_ring(std::span<const Point2> ring) const;
  Quad cap(const Point2& from, const Point2& end) const;

  std::vector<Point2> line_;
  double radius_m_;
  std::array<Quad, 2> caps_{};
  Bounds bounds_{};
};

}  // namespace s2sim::scoring
