#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <s2sim/maps/map_polygon.h>

namespace s2sim::maps {

// Exact point-in-polygon queries over many polygons with shapely's `contains` semantics: strict
// interior, so a point on a polygon's border (outer ring or hole) is outside it. Predicates are
// exact (no epsilon): a corner placed on a shared border is in neither polygon, as in NAVSIM.
//
// Each polygon is triangulated (constrained Delaunay, no Steiner points); a triangle edge that is
// not on the polygon's border counts as closed, so the triangles of one polygon answer exactly
// like the polygon. A uniform grid lists, per cell, the triangles that may touch it and the
// polygons that cover the whole cell, so most queries inside roads cost one array read.
// Immutable after construction: one index may be shared by any number of threads.
class PolygonIndex {
 public:
  // `cell_size_m` <= 0: 1 m cells, coarser where the polygons' extent would need more than 4M.
  explicit PolygonIndex(std::vector<MapPolygon> polygons, double cell_size_m = 0.0);
  ~PolygonIndex();
  PolygonIndex(PolygonIndex&&) noexcept;
  PolygonIndex& operator=(PolygonIndex&&) noexcept;

  std::size_t size() const;
  const MapPolygon& polygon(std::size_t index) const;
  const std::vector<MapPolygon>& polygons() const;
  // The first polygon with this id (an object split into parts has several).
  std::optional<std::size_t> find(std::string_view id) const;

  // Whether polygon `index` strictly contains `p` (tests its rings directly).
  bool contains(std::size_t index, const Point2& p) const;
  // Whether some polygon of a layer in `layers` strictly contains `p`.
  bool any_contains(const Point2& p, LayerMask layers) const;
  // Indices (ascending, unique) of the polygons of `layers` that strictly contain `p`, appended
  // to `out`.
  void polygons_containing(const Point2& p, LayerMask layers,
                           std::vector<std::uint32_t>& out) const;
  // Indices (ascending) of the polygons of `layers` that intersect the closed axis-aligned box
  // [min, max] (touching counts, as shapely's `intersects`), appended to `out`.
  void polygons_intersecting_box(const Point2& min, const Point2& max, LayerMask layers,
                                 std::vector<std::uint32_t>& out) const;
  // Euclidean distance from `p` to polygon `index` (0 inside or on the border).
  double distance(std::size_t index, const Point2& p) const;

  // The built triangulation and grid as bytes, and an index made from those bytes and the same
  // polygons without triangulating again: the compiled-map cache keeps them, since building is
  // most of a cached map's load. Answers are the built index's. from_built_state throws
  // std::invalid_argument when the bytes are not an intact state for these polygons.
  std::string built_state() const;
  static PolygonIndex from_built_state(std::vector<MapPolygon> polygons, std::string_view state);

  // Size figures for reports and benchmarks.
  struct Stats {
    std::size_t triangles = 0;
    std::size_t ring_tested_polygons = 0;  // polygons too irregular to triangulate exactly
    std::size_t cells = 0;
    double cell_size_m = 0.0;
    std::size_t cell_items = 0;
    std::size_t covered_cells = 0;
  };
  Stats stats() const;

 private:
  PolygonIndex();
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace s2sim::maps
