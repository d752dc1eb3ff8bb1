#include <random>

#include <gtest/gtest.h>

#include <s2sim/maps/polygon_index.h>

namespace s2sim::maps {
namespace {

MapPolygon square(std::string id, MapLayer layer, double x0, double y0, double x1, double y1) {
  return {std::move(id), layer, {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}};
}

TEST(PolygonIndex, StrictInteriorBordersAndVertices) {
  const PolygonIndex index({square("a", MapLayer::kRoadblock, 0, 0, 10, 4)});
  EXPECT_TRUE(index.any_contains({5, 2}, kAllLayers));
  EXPECT_FALSE(index.any_contains({5, 0}, kAllLayers));   // bottom edge
  EXPECT_FALSE(index.any_contains({10, 2}, kAllLayers));  // right edge
  EXPECT_FALSE(index.any_contains({0, 0}, kAllLayers));   // vertex
  EXPECT_FALSE(index.any_contains({10.000000000000002, 2}, kAllLayers));
  EXPECT_TRUE(index.any_contains({9.999999999999998, 2}, kAllLayers));
  EXPECT_FALSE(index.any_contains({-1, 2}, kAllLayers));
}

TEST(PolygonIndex, PointOnSharedBorderIsInNeither) {
  const PolygonIndex index({square("left", MapLayer::kRoadblock, 0, 0, 10, 4),
                            square("right", MapLayer::kRoadblock, 10, 0, 20, 4)});
  std::vector<std::uint32_t> hits;
  index.polygons_containing({10, 1}, kAllLayers, hits);
  EXPECT_TRUE(hits.empty());
  index.polygons_containing({10.5, 1}, kAllLayers, hits);
  ASSERT_EQ(hits.size(), 1u);
  EXPECT_EQ(index.polygon(hits[0]).id, "right");
}

TEST(PolygonIndex, SlantedEdgeIsExact) {
  // The edge from (0, 0) to (3, 1) passes through (0.3, 0.1) only in real arithmetic: in doubles
  // 0.3 and 0.1 are not on it, and the exact predicate must say on which side they fall.
  const PolygonIndex index({{"t", MapLayer::kLane, {{0, 0}, {3, 1}, {0, 1}}}});
  const bool inside = index.any_contains({0.3, 0.1}, kAllLayers);
  // 0.1 (double) > 0.3 (double) / 3 exactly, so the point lies above the edge: inside.
  EXPECT_EQ(inside, 0.1 * 3.0 > 0.3);
  EXPECT_FALSE(index.any_contains({1.5, 0.5}, kAllLayers));  // exactly on the edge
}

TEST(PolygonIndex, LayerMaskFiltersAndNonConvex) {
  // An L-shaped lane and a roadblock square.
  const PolygonIndex index(
      {{"L", MapLayer::kLane, {{0, 0}, {4, 0}, {4, 1}, {1, 1}, {1, 4}, {0, 4}}},
       square("rb", MapLayer::kRoadblock, 0, 0, 4, 4)});
  EXPECT_TRUE(index.any_contains({0.5, 3}, layer_bit(MapLayer::kLane)));
  EXPECT_FALSE(index.any_contains({3, 3}, layer_bit(MapLayer::kLane)));  // in the notch
  EXPECT_TRUE(index.any_contains({3, 3}, kDrivableLayers));
  EXPECT_FALSE(index.any_contains({0.5, 3}, layer_bit(MapLayer::kIntersection)));
  EXPECT_EQ(index.find("rb"), std::optional<std::size_t>(1));
  EXPECT_FALSE(index.find("nope").has_value());
}

TEST(PolygonIndex, AgreesWithBruteForceOnRandomPoints) {
  std::vector<MapPolygon> polys;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.0, 200.0);
  for (int i = 0; i < 200; ++i) {
    const double x = u(rng), y = u(rng);
    polys.push_back({"p" + std::to_string(i),
                     MapLayer::kRoadblock,
                     {{x, y}, {x + 7, y + 1}, {x + 5, y + 6}, {x - 1, y + 4}}});
  }
  const PolygonIndex index(polys);
  for (int k = 0; k < 20000; ++k) {
    const Point2 p{u(rng), u(rng)};
    bool brute = false;
    for (std::size_t i = 0; i < index.size(); ++i) brute = brute || index.contains(i, p);
    ASSERT_EQ(brute, index.any_contains(p, kAllLayers)) << p.x << "," << p.y;
  }
}

TEST(PolygonIndex, ABuiltStateRestoresTheSameIndex) {
  std::vector<MapPolygon> polys;
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0.0, 100.0);
  for (int i = 0; i < 60; ++i) {
    const double x = u(rng), y = u(rng);
    polys.push_back({"p" + std::to_string(i),
                     i % 3 ? MapLayer::kRoadblock : MapLayer::kLane,
                     {{x, y}, {x + 7, y + 1}, {x + 5, y + 6}, {x + 2, y + 2}, {x - 1, y + 4}}});
  }
  const PolygonIndex built(polys, 2.0);
  const std::string state = built.built_state();
  const PolygonIndex restored = PolygonIndex::from_built_state(polys, state);
  EXPECT_EQ(restored.built_state(), state);
  EXPECT_EQ(restored.stats().triangles, built.stats().triangles);
  EXPECT_EQ(restored.stats().cell_size_m, 2.0);
  EXPECT_EQ(restored.find("p7"), std::optional<std::size_t>(7));
  std::vector<std::uint32_t> a, b;
  for (int k = 0; k < 5000; ++k) {
    const Point2 p{u(rng), u(rng)};
    a.clear(), b.clear();
    built.polygons_containing(p, kAllLayers, a);
    restored.polygons_containing(p, kAllLayers, b);
    ASSERT_EQ(a, b) << p.x << "," << p.y;
    ASSERT_EQ(built.any_contains(p, layer_bit(MapLayer::kLane)),
              restored.any_contains(p, layer_bit(MapLayer::kLane)));
  }
  // A state is for its polygons: other polygons, a cut or a lengthened state are refused.
  std::vector<MapPolygon> fewer(polys.begin(), polys.end() - 1);
  EXPECT_THROW(PolygonIndex::from_built_state(fewer, state), std::invalid_argument);
  std::vector<MapPolygon> moved = polys;
  for (Point2& p : moved[0].ring) p.x -= 500.0;  // moves the grid's origin
  EXPECT_THROW(PolygonIndex::from_built_state(moved, state), std::invalid_argument);
  EXPECT_THROW(PolygonIndex::from_built_state(polys, state.substr(0, state.size() - 4)),
               std::invalid_argument);
  EXPECT_THROW(PolygonIndex::from_built_state(polys, state + "x"), std::invalid_argument);
  EXPECT_THROW(PolygonIndex::from_built_state(polys, ""), std::invalid_argument);
}

TEST(PolygonIndex, RejectsDegenerateInput) {
  EXPECT_THROW(PolygonIndex({{"x", MapLayer::kLane, {{0, 0}, {1, 1}}}}), std::invalid_argument);
}

}  // namespace
}  // namespace s2sim::maps

namespace s2sim::maps {
namespace {

// Random simple polygons on an integer lattice (star-shaped around a centre, so non-convex),
// queried on a half-integer lattice: many points fall exactly on edges, on vertices and on the
// diagonals the triangulation adds, where only exact predicates and the closed/open edge rule
// give the ring test's answer.
std::vector<MapPolygon> lattice_polygons(std::mt19937& rng, int count) {
  std::vector<MapPolygon> polys;
  std::uniform_int_distribution<int> centre(10, 90), radius(2, 9), sides(3, 12);
  for (int i = 0; i < count; ++i) {
    const int cx = centre(rng), cy = centre(rng), n = sides(rng);
    MapPolygon p{"p" + std::to_string(i), static_cast<MapLayer>(i % 3), {}};
    for (int k = 0; k < n; ++k) {
      const double a = 2.0 * M_PI * k / n;
      const int r = radius(rng);
      const Point2 v{std::round(cx + r * std::cos(a)), std::round(cy + r * std::sin(a))};
      if (!p.ring.empty() && p.ring.back().x == v.x && p.ring.back().y == v.y) continue;
      p.ring.push_back(v);
    }
    if (p.ring.size() >= 3 &&
        !(p.ring.front().x == p.ring.back().x && p.ring.front().y == p.ring.back().y)) {
      polys.push_back(std::move(p));
    }
  }
  return polys;
}

TEST(PolygonIndex, TriangulatedAnswersEqualRingTestOnLatticePoints) {
  std::mt19937 rng(11);
  const PolygonIndex index(lattice_polygons(rng, 150));
  const auto s = index.stats();
  EXPECT_GT(s.triangles, index.size());
  std::size_t inside = 0, checked = 0;
  for (double x = 0.0; x <= 100.0; x += 0.5) {
    for (double y = 0.0; y <= 100.0; y += 0.5) {
      const Point2 p{x, y};
      std::vector<std::uint32_t> brute;
      for (std::uint32_t i = 0; i < index.size(); ++i) {
        if (index.contains(i, p)) brute.push_back(i);
      }
      std::vector<std::uint32_t> fast;
      index.polygons_containing(p, kAllLayers, fast);
      ASSERT_EQ(brute, fast) << x << "," << y;
      ASSERT_EQ(!brute.empty(), index.any_contains(p, kAllLayers)) << x << "," << y;
      const LayerMask lane_only = layer_bit(MapLayer::kLane);
      bool brute_lane = false;
      for (std::uint32_t i : brute) brute_lane |= index.polygon(i).layer == MapLayer::kLane;
      ASSERT_EQ(brute_lane, index.any_contains(p, lane_only)) << x << "," << y;
      inside += !brute.empty();
      ++checked;
    }
  }
  EXPECT_GT(inside, checked / 10);  // the test exercises both answers
}

TEST(PolygonIndex, HolesAreOutsideAndTheirBordersToo) {
  // A 10 x 10 square with a 2 x 2 hole in the middle.
  MapPolygon donut{"d", MapLayer::kIntersection, {{0, 0}, {10, 0}, {10, 10}, {0, 10}}};
  donut.holes.push_back({{4, 4}, {4, 6}, {6, 6}, {6, 4}});
  const PolygonIndex index({donut});
  EXPECT_TRUE(index.any_contains({1, 1}, kAllLayers));
  EXPECT_TRUE(index.any_contains({3.999, 5}, kAllLayers));
  EXPECT_FALSE(index.any_contains({5, 5}, kAllLayers));  // in the hole
  EXPECT_FALSE(index.any_contains({4, 5}, kAllLayers));  // on the hole's border
  EXPECT_FALSE(index.any_contains({4, 4}, kAllLayers));  // on a hole vertex
  EXPECT_FALSE(index.contains(0, {5, 5}));
  EXPECT_TRUE(index.contains(0, {5, 3}));
  EXPECT_DOUBLE_EQ(index.distance(0, {5, 5}), 1.0);
  EXPECT_DOUBLE_EQ(index.distance(0, {5, 3}), 0.0);
  EXPECT_DOUBLE_EQ(index.distance(0, {13, 14}), 5.0);
}

TEST(PolygonIndex, LargePolygonsAnswerFromCoveredCells) {
  // A long thin road polygon: most of its interior is whole grid cells.
  const PolygonIndex index({square("road", MapLayer::kRoadblock, 0, 0, 2000, 20)});
  const auto s = index.stats();
  EXPECT_GT(s.covered_cells, 0u);
  EXPECT_TRUE(index.any_contains({1000, 10}, kDrivableLayers));
  EXPECT_FALSE(index.any_contains({1000, 10}, layer_bit(MapLayer::kLane)));
  EXPECT_FALSE(index.any_contains({1000, 20}, kAllLayers));
  EXPECT_TRUE(index.any_contains({1000, std::nextafter(20.0, 0.0)}, kAllLayers));
  std::vector<std::uint32_t> hits;
  index.polygons_containing({1000, 10}, kAllLayers, hits);
  EXPECT_EQ(hits, std::vector<std::uint32_t>{0});
}

TEST(PolygonIndex, BoxIntersectionCountsTouching) {
  const PolygonIndex index({square("a", MapLayer::kLane, 0, 0, 10, 10),
                            {"tri", MapLayer::kLane, {{20, 0}, {30, 0}, {20, 10}}},
                            square("far", MapLayer::kLane, 100, 100, 110, 110)});
  std::vector<std::uint32_t> hits;
  index.polygons_intersecting_box({10, 2}, {12, 3}, kAllLayers, hits);  // touches a's right edge
  EXPECT_EQ(hits, std::vector<std::uint32_t>{0});
  hits.clear();
  // The box [26, 30] x [6, 10] lies beyond the triangle's hypotenuse x + y = 30 (touching it
  // only at (26, 4)? no: the nearest box corner (26, 6) has x + y = 32).
  index.polygons_intersecting_box({26, 6}, {30, 10}, kAllLayers, hits);
  EXPECT_TRUE(hits.empty());
  index.polygons_intersecting_box({24, 6}, {30, 10}, kAllLayers, hits);  // corner (24, 6) on it
  EXPECT_EQ(hits, std::vector<std::uint32_t>{1});
  hits.clear();
  index.polygons_intersecting_box({2, 2}, {3, 3}, kAllLayers, hits);  // box inside a
  EXPECT_EQ(hits, std::vector<std::uint32_t>{0});
  hits.clear();
  index.polygons_intersecting_box({-50, -50}, {200, 200}, kAllLayers, hits);  // around all
  EXPECT_EQ(hits, (std::vector<std::uint32_t>{0, 1, 2}));
  hits.clear();
  index.polygons_intersecting_box({-50, -50}, {200, 200}, layer_bit(MapLayer::kRoadblock), hits);
  EXPECT_TRUE(hits.empty());
}

TEST(PolygonIndex, SelfIntersectingRingFallsBackToTheRingTest) {
  // A bow tie cannot be triangulated without a new vertex at the crossing.
  const PolygonIndex index({{"bow", MapLayer::kLane, {{-5, -5}, {5, 5}, {5, -5}, {-5, 5}}}});
  EXPECT_EQ(index.stats().ring_tested_polygons, 1u);
  EXPECT_TRUE(index.any_contains({-4, 0}, kAllLayers));
  EXPECT_FALSE(index.any_contains({0, 4}, kAllLayers));
  EXPECT_FALSE(index.any_contains({0, 0}, kAllLayers));  // the crossing is on the border
}

}  // namespace
}  // namespace s2sim::maps
