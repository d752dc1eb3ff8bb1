#include "s2sim/maps/polygon_index.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <unordered_map>

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>

#include "byte_io.h"

namespace s2sim::maps {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using KPoint = Kernel::Point_2;

struct FaceInfo {
  int nesting = -1;
};
using Vb = CGAL::Triangulation_vertex_base_2<Kernel>;
using FbInfo = CGAL::Triangulation_face_base_with_info_2<FaceInfo, Kernel>;
using Fb = CGAL::Constrained_triangulation_face_base_2<Kernel, FbInfo>;
using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
using Cdt = CGAL::Constrained_Delaunay_triangulation_2<Kernel, Tds, CGAL::Exact_predicates_tag>;

// Grid margins: a cell is treated as this much larger than it is, so that rounding in the cell
// index computation can never put a point in a cell whose lists miss its polygon.
constexpr double kCellMargin = 1e-6;
// Bounds on the grid whatever the input: cells along either axis, and (cell, item) list entries
// (8 bytes each while building, 4 after; the bundled maps and LuST need well under 10M), beyond
// which the cells are made coarser.
constexpr double kMaxCellsPerSide = 65536.0;
constexpr std::size_t kMaxGridItems = std::size_t{1} << 25;
// And the summed bounding boxes of the polygons, in cells, which the build walks one by one.
constexpr std::size_t kMaxWindowCells = std::size_t{1} << 30;

struct Box {
  double min_x = std::numeric_limits<double>::infinity();
  double min_y = std::numeric_limits<double>::infinity();
  double max_x = -std::numeric_limits<double>::infinity();
  double max_y = -std::numeric_limits<double>::infinity();
  void add(const Point2& p) {
    min_x = std::min(min_x, p.x);
    min_y = std::min(min_y, p.y);
    max_x = std::max(max_x, p.x);
    max_y = std::max(max_y, p.y);
  }
  // Strictly inside the closed box is necessary for strict interior of the polygon.
  bool may_contain(const Point2& p) const {
    return p.x > min_x && p.x < max_x && p.y > min_y && p.y < max_y;
  }
  bool overlaps_closed(const Point2& lo, const Point2& hi) const {
    return min_x <= hi.x && max_x >= lo.x && min_y <= hi.y && max_y >= lo.y;
  }
};

CGAL::Orientation orientation(const Point2& a, const Point2& b, const Point2& c) {
  return CGAL::orientation(KPoint(a.x, a.y), KPoint(b.x, b.y), KPoint(c.x, c.y));
}

enum class RingSide { kOutside, kInside, kBorder };

// Crossing rule with exact predicates: a point on an edge or vertex is on the border; otherwise
// the parity of exact crossings of the ray to +x decides.
RingSide ring_side(std::span<const Point2> ring, const Point2& p) {
  const std::size_t n = ring.size();
  bool inside = false;
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const Point2& a = ring[j];
    const Point2& b = ring[i];
    const bool a_above = a.y > p.y;
    const bool b_above = b.y > p.y;
    if (a_above != b_above) {
      const CGAL::Orientation o = orientation(a, b, p);
      if (o == CGAL::COLLINEAR) return RingSide::kBorder;
      // Upward edge (b above): p strictly left means the ray crosses it; downward: right.
      if ((b_above && o == CGAL::LEFT_TURN) || (a_above && o == CGAL::RIGHT_TURN)) {
        inside = !inside;
      }
    } else if (a.y == p.y && b.y == p.y) {
      // Horizontal edge on the ray's line: on the border if p lies between its ends.
      if (p.x >= std::min(a.x, b.x) && p.x <= std::max(a.x, b.x)) return RingSide::kBorder;
    } else if ((a.y == p.y && a.x == p.x) || (b.y == p.y && b.x == p.x)) {
      return RingSide::kBorder;
    }
  }
  return inside ? RingSide::kInside : RingSide::kOutside;
}

// Even-odd rule over the outer ring and the holes, borders excluded.
bool polygon_contains(const MapPolygon& poly, const Point2& p) {
  RingSide side = ring_side(poly.ring, p);
  if (side == RingSide::kBorder) return false;
  bool inside = side == RingSide::kInside;
  for (const auto& hole : poly.holes) {
    side = ring_side(hole, p);
    if (side == RingSide::kBorder) return false;
    if (side == RingSide::kInside) inside = !inside;
  }
  return inside;
}

template <typename F>
void for_each_edge(const MapPolygon& poly, F&& f) {
  const auto ring_edges = [&](const std::vector<Point2>& ring) {
    for (std::size_t i = 0, j = ring.size() - 1; i < ring.size(); j = i++) f(ring[j], ring[i]);
  };
  ring_edges(poly.ring);
  for (const auto& hole : poly.holes) ring_edges(hole);
}

// polygon_contains for polygons with many vertices: the crossing rule needs only the edges
// whose y-span includes p.y (no other edge can cross p's ray or hold p), and horizontal bands
// find those, so a query costs ~O(1) instead of O(vertices). The answer is exactly
// polygon_contains's: the same predicates on the same edges (parity over all rings at once is
// the even-odd rule over the outer ring and the holes).
class BandedRingTest {
 public:
  explicit BandedRingTest(const MapPolygon& poly) : poly_(poly) {
    std::size_t n = 0;
    for_each_edge(poly, [&](const Point2&, const Point2&) { ++n; });
    if (n <= kDirectEdges) return;
    double span_sum = 0.0;
    for_each_edge(poly, [&](const Point2& a, const Point2& b) {
      y0_ = std::min({y0_, a.y, b.y});
      y1_ = std::max({y1_, a.y, b.y});
      span_sum += std::abs(b.y - a.y);
    });
    // Bands so that the edges, each listed in every band its span meets, take ~5n entries.
    const double height = y1_ - y0_;
    const double want = span_sum > 0.0 ? 4.0 * static_cast<double>(n) * height / span_sum : 1.0;
    bands_ = static_cast<std::size_t>(std::clamp(want, 1.0, static_cast<double>(n)));
    inv_h_ = height > 0.0 ? static_cast<double>(bands_) / height : 0.0;
    std::vector<std::size_t> count(bands_ + 1, 0);
    for_each_edge(poly, [&](const Point2& a, const Point2& b) {
      for (std::size_t k = band(std::min(a.y, b.y)); k <= band(std::max(a.y, b.y)); ++k) {
        ++count[k + 1];
      }
    });
    for (std::size_t k = 1; k <= bands_; ++k) count[k] += count[k - 1];
    start_ = count;
    edges_.resize(count[bands_]);
    for_each_edge(poly, [&](const Point2& a, const Point2& b) {
      for (std::size_t k = band(std::min(a.y, b.y)); k <= band(std::max(a.y, b.y)); ++k) {
        edges_[count[k]++] = {a, b};
      }
    });
  }

  bool contains(const Point2& p) const {
    if (bands_ == 0) return polygon_contains(poly_, p);
    if (!(p.y >= y0_ && p.y <= y1_)) return false;
    const std::size_t k = band(p.y);
    bool inside = false;
    for (std::size_t e = start_[k]; e < start_[k + 1]; ++e) {
      const Point2& a = edges_[e].first;
      const Point2& b = edges_[e].second;
      // The body of ring_side, edge by edge.
      const bool a_above = a.y > p.y;
      const bool b_above = b.y > p.y;
      if (a_above != b_above) {
        const CGAL::Orientation o = orientation(a, b, p);
        if (o == CGAL::COLLINEAR) return false;
        if ((b_above && o == CGAL::LEFT_TURN) || (a_above && o == CGAL::RIGHT_TURN)) {
          inside = !inside;
        }
      } else if (a.y == p.y && b.y == p.y) {
        if (p.x >= std::min(a.x, b.x) && p.x <= std::max(a.x, b.x)) return false;
      } else if ((a.y == p.y && a.x == p.x) || (b.y == p.y && b.x == p.x)) {
        return false;
      }
    }
    return inside;
  }

 private:
  static constexpr std::size_t kDirectEdges = 64;
  // Monotone in y (a subtraction and a multiplication by a positive constant, each rounded), so
  // an edge spanning y is listed in y's band.
  std::size_t band(double y) const {
    const double f = std::floor((y - y0_) * inv_h_);
    return f <= 0.0 ? 0 : std::min(static_cast<std::size_t>(f), bands_ - 1);
  }

  const MapPolygon& poly_;
  double y0_ = std::numeric_limits<double>::infinity();
  double y1_ = -std::numeric_limits<double>::infinity();
  double inv_h_ = 0.0;
  std::size_t bands_ = 0;  // 0: few edges, test the rings directly
  std::vector<std::size_t> start_;
  std::vector<std::pair<Point2, Point2>> edges_;
};

double point_segment_distance(const Point2& p, const Point2& a, const Point2& b) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double len2 = dx * dx + dy * dy;
  double t = len2 > 0.0 ? ((p.x - a.x) * dx + (p.y - a.y) * dy) / len2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  return std::hypot(p.x - (a.x + t * dx), p.y - (a.y + t * dy));
}

// A triangle of a polygon's triangulation, counter-clockwise. Bit k of `open_edges` marks edge
// k (ab, bc, ca) as part of the polygon's border, where containment is strict; the other edges
// are shared with a neighbouring triangle of the same polygon and count as inside.
struct Triangle {
  Point2 a, b, c;
  std::uint32_t polygon = 0;
  std::uint8_t open_edges = 0;
  std::uint8_t layer = 0;
  bool ring_test = false;  // stand-in for a polygon tested by its rings (no exact triangulation)
};

bool edge_admits(const Point2& a, const Point2& b, const Point2& p, bool open, bool& on_edge) {
  const CGAL::Orientation o = orientation(a, b, p);
  if (o == CGAL::RIGHT_TURN) return false;
  if (o == CGAL::COLLINEAR) {
    if (open) return false;
    on_edge = true;
  }
  return true;
}

bool triangle_contains(const Triangle& t, const Point2& p) {
  // Outside the box is outside the closed triangle: exact comparisons that spare most of a
  // cell's triangles the three orientation predicates.
  if (p.x < std::min({t.a.x, t.b.x, t.c.x}) || p.x > std::max({t.a.x, t.b.x, t.c.x}) ||
      p.y < std::min({t.a.y, t.b.y, t.c.y}) || p.y > std::max({t.a.y, t.b.y, t.c.y})) {
    return false;
  }
  bool on_edge = false;
  if (!edge_admits(t.a, t.b, p, t.open_edges & 1, on_edge)) return false;
  if (!edge_admits(t.b, t.c, p, t.open_edges & 2, on_edge)) return false;
  if (!edge_admits(t.c, t.a, p, t.open_edges & 4, on_edge)) return false;
  // Every triangle vertex is a polygon vertex, and polygon vertices are on the border.
  if (on_edge) {
    const auto same = [&](const Point2& v) { return v.x == p.x && v.y == p.y; };
    if (same(t.a) || same(t.b) || same(t.c)) return false;
  }
  return true;
}

// Triangulates `poly` exactly: every triangle vertex is a ring vertex and the triangles cover
// exactly the even-odd interior. Returns false when that is impossible without new vertices
// (crossing rings) or when the result disagrees with the ring test; the caller then falls back
// to testing the rings.
bool triangulate(const MapPolygon& poly, std::uint32_t index, std::vector<Triangle>& out) {
  Cdt cdt;
  // Distinct input points, to detect vertices the triangulation had to invent.
  std::size_t distinct_points = 0;
  {
    std::vector<std::pair<double, double>> pts;
    const auto collect = [&](const std::vector<Point2>& ring) {
      for (const Point2& p : ring) pts.emplace_back(p.x, p.y);
    };
    collect(poly.ring);
    for (const auto& h : poly.holes) collect(h);
    std::sort(pts.begin(), pts.end());
    distinct_points = std::unique(pts.begin(), pts.end()) - pts.begin();
  }
  // All points first (CGAL sorts them spatially), then the edges between them: inserting
  // constraint by constraint in ring order flips quadratically many edges on long smooth rings
  // (100,000 points: 17 s, now well under a second). The triangles may differ where points are
  // cocircular, the covered area and every answer do not.
  std::vector<KPoint> points;
  std::vector<std::pair<std::size_t, std::size_t>> edges;
  const auto add_ring = [&](const std::vector<Point2>& ring) {
    const std::size_t base = points.size();
    for (const Point2& p : ring) points.emplace_back(p.x, p.y);
    for (std::size_t i = 0, j = ring.size() - 1; i < ring.size(); j = i++) {
      if (ring[j].x != ring[i].x || ring[j].y != ring[i].y) edges.emplace_back(base + j, base + i);
    }
  };
  add_ring(poly.ring);
  for (const auto& h : poly.holes) add_ring(h);
  bool ok = true;
  try {
    cdt.insert_constraints(points.begin(), points.end(), edges.begin(), edges.end());
  } catch (...) {
    ok = false;
  }
  if (!ok || cdt.number_of_vertices() != distinct_points || cdt.dimension() != 2) return false;

  // Nesting level by breadth-first search from the infinite face, +1 across each constrained
  // edge: odd levels are inside by the even-odd rule.
  for (auto f = cdt.all_faces_begin(); f != cdt.all_faces_end(); ++f) f->info().nesting = -1;
  std::vector<Cdt::Face_handle> queue{cdt.infinite_face()};
  cdt.infinite_face()->info().nesting = 0;
  std::vector<Cdt::Face_handle> next_level;
  int level = 0;
  while (!queue.empty()) {
    while (!queue.empty()) {
      Cdt::Face_handle f = queue.back();
      queue.pop_back();
      for (int i = 0; i < 3; ++i) {
        Cdt::Face_handle n = f->neighbor(i);
        if (n->info().nesting != -1) continue;
        if (cdt.is_constrained(Cdt::Edge(f, i))) {
          next_level.push_back(n);
        } else {
          n->info().nesting = level;
          queue.push_back(n);
        }
      }
    }
    ++level;
    for (Cdt::Face_handle f : next_level) {
      if (f->info().nesting == -1) {
        f->info().nesting = level;
        queue.push_back(f);
      }
    }
    next_level.clear();
  }

  const auto inside = [&](Cdt::Face_handle f) {
    return !cdt.is_infinite(f) && f->info().nesting % 2 == 1;
  };
  const BandedRingTest ring_test(poly);
  const std::size_t first = out.size();
  for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
    const Point2 a{f->vertex(0)->point().x(), f->vertex(0)->point().y()};
    const Point2 b{f->vertex(1)->point().x(), f->vertex(1)->point().y()};
    const Point2 c{f->vertex(2)->point().x(), f->vertex(2)->point().y()};
    const bool in = inside(f);
    // Cross-check the nesting rule against the ring test where the centroid is safely inside
    // the triangle (rings that traverse an edge twice make the two rules differ).
    const Point2 g{(a.x + b.x + c.x) / 3.0, (a.y + b.y + c.y) / 3.0};
    if (orientation(a, b, g) == CGAL::LEFT_TURN && orientation(b, c, g) == CGAL::LEFT_TURN &&
        orientation(c, a, g) == CGAL::LEFT_TURN && ring_test.contains(g) != in) {
      out.resize(first);
      return false;
    }
    if (!in) continue;
    Triangle t{a, b, c, index, 0, static_cast<std::uint8_t>(poly.layer), false};
    // Edge k of the face is opposite vertex k: ab is edge 2, bc edge 0, ca edge 1.
    const auto open = [&](int k) {
      return cdt.is_constrained(Cdt::Edge(f, k)) || !inside(f->neighbor(k));
    };
    t.open_edges =
        static_cast<std::uint8_t>((open(2) ? 1 : 0) | (open(0) ? 2 : 0) | (open(1) ? 4 : 0));
    out.push_back(t);
  }
  return true;
}

// The x-interval of the part of segment ab inside the horizontal band [y_lo, y_hi]; false if
// the segment misses the band.
bool clip_to_band(const Point2& a, const Point2& b, double y_lo, double y_hi, double& x_lo,
                  double& x_hi) {
  if (a.y == b.y) {
    if (a.y < y_lo || a.y > y_hi) return false;
    x_lo = std::min(a.x, b.x);
    x_hi = std::max(a.x, b.x);
    return true;
  }
  double t0 = (y_lo - a.y) / (b.y - a.y);
  double t1 = (y_hi - a.y) / (b.y - a.y);
  if (t0 > t1) std::swap(t0, t1);
  t0 = std::max(t0, 0.0);
  t1 = std::min(t1, 1.0);
  if (t0 > t1) return false;
  const double xa = a.x + t0 * (b.x - a.x);
  const double xb = a.x + t1 * (b.x - a.x);
  x_lo = std::min(xa, xb);
  x_hi = std::max(xa, xb);
  return true;
}

}  // namespace

struct PolygonIndex::Impl {
  std::vector<MapPolygon> polygons;
  std::vector<Box> boxes;
  std::vector<std::uint8_t> layers;
  std::unordered_map<std::string, std::size_t> by_id;
  std::vector<Triangle> triangles;
  std::size_t ring_tested = 0;

  // Uniform grid in CSR form: cell c holds items[start[c] .. start[c + 1]); an item is a
  // triangle index, or (with kCoverBit) a polygon that covers the whole cell. `covered` holds the
  // layer bits of the covering polygons, so most on-road queries end after reading one byte.
  static constexpr std::uint32_t kCoverBit = 0x80000000u;
  double origin_x = 0.0, origin_y = 0.0, cell = 1.0, inv_cell = 1.0;
  int nx = 1, ny = 1;
  std::vector<std::uint8_t> covered{0};
  std::vector<std::uint32_t> start{0, 0};
  std::vector<std::uint32_t> items;
  // One flag per block of kBlock x kBlock cells: whether any cell in it has something. Small
  // enough to stay in cache, it answers queries in empty space without touching `cells`.
  static constexpr int kBlockShift = 3;
  int bx = 1;
  std::vector<std::uint8_t> block_used{1};
  Box extent;

  // Clamped before the conversion: a far-away or NaN coordinate must not overflow the int.
  static int clamped_cell(double f, int n) {
    return f >= 0.0 ? (f < n - 1 ? static_cast<int>(f) : n - 1) : 0;
  }
  int cell_x(double x) const { return clamped_cell(std::floor((x - origin_x) * inv_cell), nx); }
  int cell_y(double y) const { return clamped_cell(std::floor((y - origin_y) * inv_cell), ny); }

  // Lays the grid out with the current `cell` and lists (cell, triangle) and (cell, polygon |
  // kCoverBit) pairs; false when they would exceed kMaxGridItems.
  bool fill_grid(double w, double h, std::vector<std::pair<std::uint32_t, std::uint32_t>>& pairs) {
    pairs.clear();
    // At the coarsest grid (2 x 2 cells) every triangle and cover fits 4 times: the doubling of
    // `cell` in build() always ends.
    const std::size_t budget = std::max(kMaxGridItems, 4 * (triangles.size() + polygons.size()));
    std::size_t window_cells = 0;
    const auto over_budget = [&](const auto& covers) {
      return pairs.size() + covers.size() > budget ||
             window_cells > std::max(kMaxWindowCells, 4 * polygons.size());
    };
    inv_cell = 1.0 / cell;
    origin_x = extent.min_x;
    origin_y = extent.min_y;
    nx = std::max(1, static_cast<int>(std::ceil(w * inv_cell)) + 1);
    ny = std::max(1, static_cast<int>(std::ceil(h * inv_cell)) + 1);
    const std::size_t n_cells = static_cast<std::size_t>(nx) * ny;
    covered.assign(n_cells, 0);
    std::vector<std::pair<std::uint32_t, std::uint32_t>> covers;  // (cell, polygon)
    std::vector<std::vector<std::uint32_t>> tris_of(polygons.size());
    for (std::uint32_t t = 0; t < triangles.size(); ++t) tris_of[triangles[t].polygon].push_back(t);

    std::vector<std::uint8_t> window;  // per polygon: 0 free, 1 touched by border, 2 covered
    std::vector<int> row_lo, row_hi;
    for (std::uint32_t pi = 0; pi < polygons.size(); ++pi) {
      const Box& b = boxes[pi];
      const int x0 = cell_x(b.min_x - kCellMargin), x1 = cell_x(b.max_x + kCellMargin);
      const int y0 = cell_y(b.min_y - kCellMargin), y1 = cell_y(b.max_y + kCellMargin);
      const int ww = x1 - x0 + 1;
      window_cells += static_cast<std::size_t>(ww) * (y1 - y0 + 1);
      const auto cell_of = [&](int ix, int iy) {
        return static_cast<std::uint32_t>(static_cast<std::size_t>(iy) * nx + ix);
      };
      // Cells a convex piece (segment or triangle) may touch, row by row, conservatively.
      const auto for_piece_cells = [&](std::span<const Point2> pts, auto&& f) {
        double py0 = pts[0].y, py1 = pts[0].y;
        for (const Point2& p : pts) py0 = std::min(py0, p.y), py1 = std::max(py1, p.y);
        const int r0 = std::max(y0, cell_y(py0 - kCellMargin));
        const int r1 = std::min(y1, cell_y(py1 + kCellMargin));
        for (int iy = r0; iy <= r1; ++iy) {
          const double band_lo = origin_y + iy * cell - kCellMargin;
          const double band_hi = origin_y + (iy + 1) * cell + kCellMargin;
          double lo = std::numeric_limits<double>::infinity(), hi = -lo;
          for (std::size_t k = 0; k < pts.size(); ++k) {
            const Point2& a = pts[k];
            const Point2& c = pts[(k + 1) % pts.size()];
            double xl, xh;
            if (clip_to_band(a, c, band_lo, band_hi, xl, xh)) {
              lo = std::min(lo, xl);
              hi = std::max(hi, xh);
            }
            if (pts.size() == 2) break;
          }
          for (const Point2& p : pts) {
            if (p.y >= band_lo && p.y <= band_hi) lo = std::min(lo, p.x), hi = std::max(hi, p.x);
          }
          if (lo > hi) continue;
          const int c0 = std::max(x0, cell_x(lo - kCellMargin));
          const int c1 = std::min(x1, cell_x(hi + kCellMargin));
          for (int ix = c0; ix <= c1; ++ix) f(ix, iy);
        }
      };

      if (tris_of[pi].size() == 1 && triangles[tris_of[pi][0]].ring_test) {
        for (int iy = y0; iy <= y1; ++iy) {
          for (int ix = x0; ix <= x1; ++ix) pairs.emplace_back(cell_of(ix, iy), tris_of[pi][0]);
        }
        if (over_budget(covers)) return false;
        continue;
      }
      window.assign(static_cast<std::size_t>(ww) * (y1 - y0 + 1), 0);
      const BandedRingTest ring_test(polygons[pi]);
      const auto win = [&](int ix, int iy) -> std::uint8_t& {
        return window[static_cast<std::size_t>(iy - y0) * ww + (ix - x0)];
      };
      // Per row, the first and last column the border touches: the polygon lies between them.
      row_lo.assign(static_cast<std::size_t>(y1 - y0 + 1), x1 + 1);
      row_hi.assign(static_cast<std::size_t>(y1 - y0 + 1), x0 - 1);
      for_each_edge(polygons[pi], [&](const Point2& a, const Point2& c) {
        const std::array<Point2, 2> seg{a, c};
        for_piece_cells(seg, [&](int ix, int iy) {
          win(ix, iy) = 1;
          row_lo[iy - y0] = std::min(row_lo[iy - y0], ix);
          row_hi[iy - y0] = std::max(row_hi[iy - y0], ix);
        });
      });
      // Cells the border does not touch are wholly inside or wholly outside; runs of them along
      // a row share one answer.
      for (int iy = y0; iy <= y1; ++iy) {
        int run_state = -1;
        for (int ix = row_lo[iy - y0]; ix <= row_hi[iy - y0]; ++ix) {
          if (win(ix, iy) == 1) {
            run_state = -1;
            continue;
          }
          if (run_state < 0) {
            const Point2 centre{origin_x + (ix + 0.5) * cell, origin_y + (iy + 0.5) * cell};
            run_state = ring_test.contains(centre) ? 1 : 0;
          }
          if (run_state == 1) {
            win(ix, iy) = 2;
            covered[cell_of(ix, iy)] |= static_cast<std::uint8_t>(1u << layers[pi]);
            covers.emplace_back(cell_of(ix, iy), pi);
          }
        }
      }
      for (std::uint32_t t : tris_of[pi]) {
        const std::array<Point2, 3> tri{triangles[t].a, triangles[t].b, triangles[t].c};
        for_piece_cells(tri, [&](int ix, int iy) {
          if (win(ix, iy) != 2) pairs.emplace_back(cell_of(ix, iy), t);
        });
        if (over_budget(covers)) return false;
      }
      if (over_budget(covers)) return false;
    }
    for (const auto& [c, poly] : covers) pairs.emplace_back(c, kCoverBit | poly);
    covers.clear();
    covers.shrink_to_fit();
    return true;
  }

  void build(double requested_cell) {
    for (const Box& b : boxes) {
      extent.add({b.min_x, b.min_y});
      extent.add({b.max_x, b.max_y});
    }
    if (boxes.empty()) return;
    const double w = std::max(extent.max_x - extent.min_x, 1e-3);
    const double h = std::max(extent.max_y - extent.min_y, 1e-3);
    // 1 m cells by default (measured on the bundled maps: most road points then fall in cells a
    // polygon covers whole, ~2x faster than 4 m cells), coarser where that would exceed 4M cells
    // (20 MB of grid); never more than 16M cells.
    cell = requested_cell > 0.0 ? requested_cell : std::max(1.0, std::sqrt(w * h / 4.0e6));
    cell = std::max(cell, std::sqrt(w * h / 16.0e6));
    // A long thin extent (one lane 1e7 m long) would pass the area bound with billions of cells
    // along one axis.
    cell = std::max(cell, std::max(w, h) / kMaxCellsPerSide);
    std::vector<std::pair<std::uint32_t, std::uint32_t>> pairs;  // (cell, item)
    // Triangles much larger than the cells (a huge polygon among small ones) list themselves in
    // very many cells: coarser cells until the lists fit the budget, so no input can make the
    // index allocate without bound.
    while (!fill_grid(w, h, pairs)) cell *= 2.0;
    const std::size_t n_cells = static_cast<std::size_t>(nx) * ny;
    std::sort(pairs.begin(), pairs.end());
    pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
    if (pairs.size() >= kCoverBit) throw std::length_error("PolygonIndex: too many grid items");
    start.assign(n_cells + 1, 0);
    for (const auto& [c, item] : pairs) ++start[c + 1];
    for (std::size_t c = 1; c <= n_cells; ++c) start[c] += start[c - 1];
    items.resize(pairs.size());
    for (std::size_t k = 0; k < pairs.size(); ++k) items[k] = pairs[k].second;
    fill_blocks();
  }

  void fill_blocks() {
    bx = ((nx - 1) >> kBlockShift) + 1;
    const int by = ((ny - 1) >> kBlockShift) + 1;
    block_used.assign(static_cast<std::size_t>(bx) * by, 0);
    for (int iy = 0; iy < ny; ++iy) {
      for (int ix = 0; ix < nx; ++ix) {
        const std::size_t c = static_cast<std::size_t>(iy) * nx + ix;
        if (start[c + 1] > start[c] || covered[c]) {
          block_used[static_cast<std::size_t>(iy >> kBlockShift) * bx + (ix >> kBlockShift)] = 1;
        }
      }
    }
  }

  void add_polygons(std::vector<MapPolygon> input);

  // The grid cell of `p`, or -1 when `p` cannot be strictly inside any polygon.
  std::ptrdiff_t query_cell(const Point2& p) const {
    if (!(p.x > extent.min_x && p.x < extent.max_x && p.y > extent.min_y && p.y < extent.max_y)) {
      return -1;  // also rejects NaN
    }
    const int ix = cell_x(p.x), iy = cell_y(p.y);
    if (!block_used[static_cast<std::size_t>(iy >> kBlockShift) * bx + (ix >> kBlockShift)]) {
      return -1;
    }
    return static_cast<std::ptrdiff_t>(iy) * nx + ix;
  }

  bool item_contains(const Triangle& tri, const Point2& p) const {
    if (tri.ring_test) {
      return boxes[tri.polygon].may_contain(p) && polygon_contains(polygons[tri.polygon], p);
    }
    return triangle_contains(tri, p);
  }
};

// Boxes, layers and ids of the polygons, checked; the part of a build that a stored state
// does not hold.
void PolygonIndex::Impl::add_polygons(std::vector<MapPolygon> input) {
  polygons = std::move(input);
  boxes.resize(polygons.size());
  layers.resize(polygons.size());
  for (std::size_t i = 0; i < polygons.size(); ++i) {
    const MapPolygon& poly = polygons[i];
    if (poly.ring.size() < 3) {
      throw std::invalid_argument("polygon '" + poly.id + "' has " +
                                  std::to_string(poly.ring.size()) + " points, needs >= 3");
    }
    for (const auto& hole : poly.holes) {
      if (hole.size() < 3) {
        throw std::invalid_argument("polygon '" + poly.id + "' has a hole with " +
                                    std::to_string(hole.size()) + " points, needs >= 3");
      }
    }
    const auto check = [&](const Point2& p) {
      if (!std::isfinite(p.x) || !std::isfinite(p.y)) {
        throw std::invalid_argument("polygon '" + poly.id + "' has a non-finite coordinate");
      }
      boxes[i].add(p);
    };
    for (const Point2& p : poly.ring) check(p);
    for (const auto& hole : poly.holes) {
      for (const Point2& p : hole) check(p);
    }
    layers[i] = static_cast<std::uint8_t>(poly.layer);
    by_id.emplace(poly.id, i);
  }
}

PolygonIndex::PolygonIndex() : impl_(std::make_unique<Impl>()) {}

PolygonIndex::PolygonIndex(std::vector<MapPolygon> polygons, double cell_size_m)
    : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.add_polygons(std::move(polygons));
  for (std::size_t i = 0; i < m.polygons.size(); ++i) {
    const MapPolygon& poly = m.polygons[i];
    const auto index = static_cast<std::uint32_t>(i);
    if (!triangulate(poly, index, m.triangles)) {
      m.triangles.push_back({poly.ring[0], poly.ring[0], poly.ring[0], index, 0,
                             static_cast<std::uint8_t>(poly.layer), true});
      ++m.ring_tested;
    }
  }
  m.build(cell_size_m);
}

std::string PolygonIndex::built_state() const {
  const Impl& m = *impl_;
  detail::Writer w;
  w.pod(static_cast<std::uint64_t>(m.polygons.size()));
  w.pod(static_cast<std::uint64_t>(m.triangles.size()));
  for (const Triangle& t : m.triangles) {
    // Field by field: the struct's padding must not reach the file.
    for (const Point2* v : {&t.a, &t.b, &t.c}) w.pod(v->x), w.pod(v->y);
    w.pod(t.polygon), w.pod(t.open_edges), w.pod(t.layer);
    w.pod(static_cast<std::uint8_t>(t.ring_test));
  }
  w.pod(m.origin_x), w.pod(m.origin_y), w.pod(m.cell), w.pod(m.inv_cell);
  w.pod(static_cast<std::int32_t>(m.nx)), w.pod(static_cast<std::int32_t>(m.ny));
  w.pods(m.covered);
  w.pods(m.start);
  w.pods(m.items);
  return w.take();
}

PolygonIndex PolygonIndex::from_built_state(std::vector<MapPolygon> polygons,
                                            std::string_view state) {
  PolygonIndex index;
  Impl& m = *index.impl_;
  m.add_polygons(std::move(polygons));
  const auto bad = [](const char* what) {
    throw std::invalid_argument(std::string("PolygonIndex: stored state ") + what);
  };
  detail::Reader r(state);
  if (r.pod<std::uint64_t>() != m.polygons.size()) bad("is for another number of polygons");
  const auto n_triangles = r.pod<std::uint64_t>();
  // 55 bytes a triangle: no count larger than the input can hold is believed.
  if (!r.ok() || n_triangles > state.size() / 55) bad("is truncated");
  m.triangles.resize(static_cast<std::size_t>(n_triangles));
  m.ring_tested = 0;
  for (Triangle& t : m.triangles) {
    for (Point2* v : {&t.a, &t.b, &t.c}) v->x = r.pod<double>(), v->y = r.pod<double>();
    t.polygon = r.pod<std::uint32_t>();
    t.open_edges = r.pod<std::uint8_t>();
    t.layer = r.pod<std::uint8_t>();
    t.ring_test = r.pod<std::uint8_t>() != 0;
    if (t.polygon >= m.polygons.size() || t.layer != m.layers[t.polygon] || t.open_edges > 7) {
      bad("has a triangle of no polygon");
    }
    for (const Point2* v : {&t.a, &t.b, &t.c}) {
      if (!std::isfinite(v->x) || !std::isfinite(v->y)) bad("has a non-finite triangle corner");
    }
    m.ring_tested += t.ring_test ? 1 : 0;
  }
  m.origin_x = r.pod<double>(), m.origin_y = r.pod<double>();
  m.cell = r.pod<double>(), m.inv_cell = r.pod<double>();
  m.nx = r.pod<std::int32_t>(), m.ny = r.pod<std::int32_t>();
  m.covered = r.pods<std::uint8_t>();
  m.start = r.pods<std::uint32_t>();
  m.items = r.pods<std::uint32_t>();
  if (!r.ok() || !r.at_end()) bad("is truncated or too long");
  if (m.nx < 1 || m.ny < 1 || !(m.cell > 0.0) || m.inv_cell != 1.0 / m.cell) bad("has no grid");
  const std::size_t n_cells = static_cast<std::size_t>(m.nx) * static_cast<std::size_t>(m.ny);
  if (m.covered.size() != n_cells || m.start.size() != n_cells + 1 || m.start.front() != 0 ||
      m.start.back() != m.items.size()) {
    bad("has a grid of the wrong size");
  }
  for (std::size_t c = 0; c < n_cells; ++c) {
    if (m.start[c] > m.start[c + 1]) bad("has a grid of the wrong size");
  }
  for (const std::uint32_t item : m.items) {
    const bool cover = (item & Impl::kCoverBit) != 0;
    const std::uint32_t i = item & ~Impl::kCoverBit;
    if (cover ? i >= m.polygons.size() : i >= m.triangles.size()) bad("lists no such item");
  }
  // What build() derives from the polygons and the grid.
  for (const Box& b : m.boxes) {
    m.extent.add({b.min_x, b.min_y});
    m.extent.add({b.max_x, b.max_y});
  }
  if (!m.boxes.empty() && (m.origin_x != m.extent.min_x || m.origin_y != m.extent.min_y)) {
    bad("is for other polygons");
  }
  m.fill_blocks();
  return index;
}

PolygonIndex::~PolygonIndex() = default;
PolygonIndex::PolygonIndex(PolygonIndex&&) noexcept = default;
PolygonIndex& PolygonIndex::operator=(PolygonIndex&&) noexcept = default;

std::size_t PolygonIndex::size() const {
  return impl_->polygons.size();
}
const MapPolygon& PolygonIndex::polygon(std::size_t index) const {
  return impl_->polygons.at(index);
}
const std::vector<MapPolygon>& PolygonIndex::polygons() const {
  return impl_->polygons;
}

std::optional<std::size_t> PolygonIndex::find(std::string_view id) const {
  const auto it = impl_->by_id.find(std::string(id));
  if (it == impl_->by_id.end()) return std::nullopt;
  return it->second;
}

bool PolygonIndex::contains(std::size_t index, const Point2& p) const {
  return impl_->boxes[index].may_contain(p) && polygon_contains(impl_->polygons[index], p);
}

bool PolygonIndex::any_contains(const Point2& p, LayerMask layers) const {
  const Impl& m = *impl_;
  const std::ptrdiff_t c = m.query_cell(p);
  if (c < 0) return false;
  if (m.covered[c] & layers) return true;
  for (std::uint32_t k = m.start[c], end = m.start[c + 1]; k < end; ++k) {
    const std::uint32_t item = m.items[k];
    if (item & Impl::kCoverBit) continue;  // already answered by `covered`
    const Triangle& t = m.triangles[item];
    if ((layer_bit(static_cast<MapLayer>(t.layer)) & layers) && m.item_contains(t, p)) {
      return true;
    }
  }
  return false;
}

void PolygonIndex::polygons_containing(const Point2& p, LayerMask layers,
                                       std::vector<std::uint32_t>& out) const {
  const Impl& m = *impl_;
  const std::ptrdiff_t c = m.query_cell(p);
  if (c < 0) return;
  const std::size_t first = out.size();
  for (std::uint32_t k = m.start[c], end = m.start[c + 1]; k < end; ++k) {
    const std::uint32_t item = m.items[k];
    if (item & Impl::kCoverBit) {
      const std::uint32_t pi = item & ~Impl::kCoverBit;
      if (layer_bit(static_cast<MapLayer>(m.layers[pi])) & layers) out.push_back(pi);
      continue;
    }
    const Triangle& t = m.triangles[item];
    if ((layer_bit(static_cast<MapLayer>(t.layer)) & layers) && m.item_contains(t, p)) {
      out.push_back(t.polygon);
    }
  }
  const auto begin = out.begin() + static_cast<std::ptrdiff_t>(first);
  std::sort(begin, out.end());
  out.erase(std::unique(begin, out.end()), out.end());
}

void PolygonIndex::polygons_intersecting_box(const Point2& min, const Point2& max, LayerMask layers,
                                             std::vector<std::uint32_t>& out) const {
  const Impl& m = *impl_;
  const Kernel::Iso_rectangle_2 box(KPoint(min.x, min.y), KPoint(max.x, max.y));
  const std::array<Point2, 4> corners{Point2{min.x, min.y}, Point2{max.x, min.y},
                                      Point2{max.x, max.y}, Point2{min.x, max.y}};
  for (std::uint32_t i = 0; i < m.polygons.size(); ++i) {
    if (!(layer_bit(static_cast<MapLayer>(m.layers[i])) & layers)) continue;
    if (!m.boxes[i].overlaps_closed(min, max)) continue;
    const MapPolygon& poly = m.polygons[i];
    bool hit = false;
    const auto in_box = [&](const Point2& p) {
      return p.x >= min.x && p.x <= max.x && p.y >= min.y && p.y <= max.y;
    };
    for (const Point2& p : poly.ring) hit = hit || in_box(p);
    for (const Point2& c : corners) hit = hit || polygon_contains(poly, c);
    if (!hit) {
      for_each_edge(poly, [&](const Point2& a, const Point2& b) {
        if (!hit) {
          hit = CGAL::do_intersect(Kernel::Segment_2(KPoint(a.x, a.y), KPoint(b.x, b.y)), box);
        }
      });
    }
    if (hit) out.push_back(i);
  }
}

double PolygonIndex::distance(std::size_t index, const Point2& p) const {
  const MapPolygon& poly = impl_->polygons.at(index);
  if (polygon_contains(poly, p)) return 0.0;
  double best = std::numeric_limits<double>::infinity();
  for_each_edge(poly, [&](const Point2& a, const Point2& b) {
    best = std::min(best, point_segment_distance(p, a, b));
  });
  return best;
}

PolygonIndex::Stats PolygonIndex::stats() const {
  const Impl& m = *impl_;
  Stats s;
  s.triangles = m.triangles.size() - m.ring_tested;
  s.ring_tested_polygons = m.ring_tested;
  s.cells = m.covered.size();
  s.cell_size_m = m.cell;
  s.cell_items = m.items.size();
  s.covered_cells = static_cast<std::size_t>(
      std::count_if(m.covered.begin(), m.covered.end(), [](auto v) { return v != 0; }));
  return s;
}

}  // namespace s2sim::maps
