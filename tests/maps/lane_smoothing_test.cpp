// Lane smoothing at import (SUMO's kinked polylines become arcs) and the removal of zero-length
// internal lanes.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>

#include <gtest/gtest.h>

#include <s2sim/maps/centreline.h>
#include <s2sim/maps/sumo_import.h>

namespace s2sim::maps {
namespace {

const std::string kData = std::string(S2SIM_SOURCE_DIR) + "/tests/data/maps/";

bool same(const Point2& a, const Point2& b) {
  return a.x == b.x && a.y == b.y;
}

double turn_between(const Point2& a, const Point2& b, const Point2& c) {
  const double h1 = std::atan2(b.y - a.y, b.x - a.x), h2 = std::atan2(c.y - b.y, c.x - b.x);
  return std::remainder(h2 - h1, 2 * std::numbers::pi);
}

double max_turn(const std::vector<Point2>& line) {
  double worst = 0.0;
  for (std::size_t i = 1; i + 1 < line.size(); ++i) {
    worst = std::max(worst, std::abs(turn_between(line[i - 1], line[i], line[i + 1])));
  }
  return worst;
}

TEST(LaneSmoothing, RightAngleBendBecomesAQuarterCircle) {
  // B_0: (0,0) -> (50,0) -> (50,50). The arc may use half of each 50 m segment: radius 25 m
  // about (25, 25); chords within 3 cm of it turn at most 2 acos(1 - 0.03/25) = 0.098 rad, so
  // 17 chords of pi/34.
  const Map map(import_sumo_network(kData + "bend.net.xml"));
  const Lane& b = map.lanes()[*map.find_lane("B_0")];
  ASSERT_EQ(b.centreline.size(), 20u);
  EXPECT_TRUE(same(b.centreline.front(), {0.0, 0.0}));
  EXPECT_TRUE(same(b.centreline.back(), {50.0, 50.0}));
  EXPECT_NEAR(b.centreline[1].x, 25.0, 1e-12);
  EXPECT_NEAR(b.centreline[18].y, 25.0, 1e-12);
  for (std::size_t i = 1; i < 19; ++i) {
    EXPECT_NEAR(std::hypot(b.centreline[i].x - 25.0, b.centreline[i].y - 25.0), 25.0, 1e-9) << i;
  }
  EXPECT_NEAR(max_turn(b.centreline), std::numbers::pi / 34, 1e-9);
  const double chords = 17 * 2 * 25.0 * std::sin(std::numbers::pi / 68);
  EXPECT_NEAR(b.length_m, 50.0 + chords, 1e-9);  // was 100 m on the polyline
  // The lane's area follows the arc: the polyline's outer corner is not in the lane, the arc's
  // outer edge (radius 26.6 m) and inner edge (23.4 m) are just inside. The drivable area (the
  // roadblock) also covers the polyline's band, which SUMO's vehicles drive.
  const std::uint32_t bi = *map.find_lane("B_0");
  const auto in_lane = [&](double x, double y) {
    const auto lanes = map.lanes_containing({x, y});
    return std::find(lanes.begin(), lanes.end(), bi) != lanes.end();
  };
  EXPECT_FALSE(in_lane(51.0, -1.0));
  EXPECT_TRUE(map.in_drivable_area({51.0, -1.0}));
  const double r45 = std::sqrt(0.5);
  EXPECT_TRUE(in_lane(25.0 + 26.55 * r45, 25.0 - 26.55 * r45));
  EXPECT_FALSE(in_lane(25.0 + 26.65 * r45, 25.0 - 26.65 * r45));
  EXPECT_TRUE(in_lane(25.0 + 23.45 * r45, 25.0 - 23.45 * r45));
  EXPECT_FALSE(in_lane(25.0 + 23.3 * r45, 25.0 - 23.3 * r45));
  EXPECT_FALSE(map.in_drivable_area({25.0 + 23.3 * r45, 25.0 - 23.3 * r45}));
}

TEST(LaneSmoothing, ZeroChordErrorKeepsSumosPolylines) {
  const Map map(import_sumo_network(kData + "bend.net.xml", {.smoothing_chord_error_m = 0.0}));
  const Lane& b = map.lanes()[*map.find_lane("B_0")];
  ASSERT_EQ(b.centreline.size(), 3u);
  EXPECT_TRUE(same(b.centreline[1], {50.0, 0.0}));
  EXPECT_DOUBLE_EQ(b.length_m, 100.0);
}

// A two-lane ramp as netconvert draws it: the edge turns 0.13 rad left every 20 m, each lane the
// edge line offset by 1.6 m (mitred at the vertices) and rounded to 0.01 m.
std::string kinked_ramp_net() {
  constexpr int kVertices = 9;
  std::vector<Point2> edge;
  double h = 0.0;
  Point2 p{0.0, 0.0};
  for (int k = 0; k < kVertices; ++k) {
    edge.push_back(p);
    p = {p.x + 20.0 * std::cos(h), p.y + 20.0 * std::sin(h)};
    h += 0.13;
  }
  const auto lane_shape = [&](double offset) {
    std::ostringstream out;
    out.setf(std::ios::fixed);
    out.precision(2);
    for (int k = 0; k < kVertices; ++k) {
      const double h_in = k > 0 ? 0.13 * (k - 1) : 0.0;
      const double h_out = k + 1 < kVertices ? 0.13 * k : h_in;
      const double bis = (h_in + h_out) / 2, scale = 1.0 / std::cos((h_out - h_in) / 2);
      const Point2& e = edge[static_cast<std::size_t>(k)];
      out << (k ? " " : "") << e.x - std::sin(bis) * offset * scale << ","
          << e.y + std::cos(bis) * offset * scale;
    }
    return out.str();
  };
  return "<net version=\"1.9\">\n"
         "  <location netOffset=\"0.00,0.00\" convBoundary=\"0,0,200,200\"/>\n"
         "  <edge id=\"R\" from=\"A\" to=\"B\" priority=\"1\">\n"
         "    <lane id=\"R_0\" index=\"0\" speed=\"20.00\" length=\"160\" shape=\"" +
         lane_shape(-1.6) +
         "\"/>\n"
         "    <lane id=\"R_1\" index=\"1\" speed=\"20.00\" length=\"160\" shape=\"" +
         lane_shape(1.6) +
         "\"/>\n"
         "  </edge>\n"
         "  <junction id=\"A\" type=\"dead_end\" x=\"0\" y=\"0\" incLanes=\"\" intLanes=\"\"/>\n"
         "  <junction id=\"B\" type=\"dead_end\" x=\"1\" y=\"1\" incLanes=\"R_0 R_1\" "
         "intLanes=\"\"/>\n"
         "</net>\n";
}

TEST(LaneSmoothing, LanesOfAKinkedRampStayParallelWithoutGaps) {
  const auto dir = std::filesystem::temp_directory_path() / "s2sim_lane_smoothing_test";
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "ramp.net.xml").string();
  std::ofstream(path) << kinked_ramp_net();
  const Map raw(import_sumo_network(path, {.smoothing_chord_error_m = 0.0}));
  const Map map(import_sumo_network(path));
  EXPECT_TRUE(map.data().warnings.empty());
  for (const char* id : {"R_0", "R_1"}) {
    const Lane& before = raw.lanes()[*raw.find_lane(id)];
    const Lane& after = map.lanes()[*map.find_lane(id)];
    EXPECT_NEAR(max_turn(before.centreline), 0.13, 0.002) << id;
    // 7 vertices, each an arc of radius ~154 m (10 m tangents) in 4 chords of 0.0325 rad (a
    // chord of 0.0395 rad is 3 cm from such an arc): 5 points per vertex.
    EXPECT_NEAR(max_turn(after.centreline), 0.13 / 4, 0.001) << id;
    EXPECT_TRUE(same(after.centreline.front(), before.centreline.front())) << id;
    EXPECT_TRUE(same(after.centreline.back(), before.centreline.back())) << id;
    EXPECT_EQ(after.centreline.size(), 2 + 7 * 5u) << id;
    // The arcs cut the kinks: ~0.33 m inside each vertex (t tan(theta / 4) for t = 10 m).
    const Point2 vertex = before.centreline[4];
    EXPECT_NEAR(Centreline(after.centreline).distance(vertex), 10.0 * std::tan(0.13 / 4), 0.01)
        << id;
  }
  // Concentric arcs: the lanes stay 3.2 m apart, and their shared border (1.6 m left of R_0's
  // centreline) is on the road everywhere, as is the whole width of both lanes.
  const Centreline right(map.lanes()[*map.find_lane("R_0")].centreline);
  const Centreline left(map.lanes()[*map.find_lane("R_1")].centreline);
  for (double s = 0.05; s < right.length(); s += 0.1) {
    const Pose2 p = right.pose_at(s);
    for (double off : {-1.58, 0.0, 1.6, 3.0}) {
      const Point2 q{p.x - std::sin(p.heading) * off, p.y + std::cos(p.heading) * off};
      EXPECT_TRUE(map.in_drivable_area(q)) << s << " " << off;
    }
    const PolylinePosition on_left = left.locate({p.x, p.y});
    EXPECT_NEAR(on_left.distance_m, 3.2, 0.012) << s;
  }
  std::filesystem::remove_all(dir);
}

TEST(ZeroLengthConnectors, DroppedOnArterialWithTheirLinksJoined) {
  // netconvert splits a3_a4 at junction a3_a4.-40 (no area) with an internal edge of three
  // lanes whose points are all equal.
  const Map map(
      import_sumo_network(std::string(S2SIM_SOURCE_DIR) + "/maps/arterial/arterial.net.xml"));
  for (const char* id : {":a3_a4.-40_0_0", ":a3_a4.-40_0_1", ":a3_a4.-40_0_2"}) {
    EXPECT_FALSE(map.find_lane(id).has_value()) << id;
  }
  EXPECT_FALSE(map.find_roadblock(":a3_a4.-40_0").has_value());
  for (const Lane& l : map.lanes()) EXPECT_GT(l.length_m, 0.0) << l.id;
  // SUMO: a3_a4_1 -> :a3_a4.-40_0_0 -> a3_a4.-40_1, and so on for lanes 2 and 3.
  for (int k = 1; k <= 3; ++k) {
    const Lane& from = map.lanes()[*map.find_lane("a3_a4_" + std::to_string(k))];
    const std::uint32_t to = *map.find_lane("a3_a4.-40_" + std::to_string(k));
    ASSERT_EQ(from.successors.size(), 1u) << k;
    EXPECT_EQ(from.successors[0], to) << k;
    const auto& pred = map.lanes()[to].predecessors;
    EXPECT_EQ(pred, (std::vector<std::uint32_t>{*map.find_lane("a3_a4_" + std::to_string(k))}));
  }
  const Roadblock& rb = map.roadblocks()[*map.find_roadblock("a3_a4")];
  EXPECT_EQ(rb.successors, (std::vector<std::uint32_t>{*map.find_roadblock("a3_a4.-40")}));
  // Every lane's roadblock lists it, and graph links point at lanes that exist.
  for (std::uint32_t li = 0; li < map.lanes().size(); ++li) {
    const Roadblock& owner = map.roadblocks()[map.lanes()[li].roadblock];
    EXPECT_NE(std::find(owner.lanes.begin(), owner.lanes.end(), li), owner.lanes.end());
    for (std::uint32_t s : map.lanes()[li].successors) EXPECT_LT(s, map.lanes().size());
  }
  EXPECT_TRUE(map.data().warnings.empty());  // a documented repair
  // The joint, where the lanes now meet directly, is drivable across its width.
  const Lane& a = map.lanes()[*map.find_lane("a3_a4_2")];
  const Point2 end = a.centreline.back();
  EXPECT_TRUE(map.in_drivable_area(end));
  EXPECT_EQ(map.lanes_containing(end).size(), 2u);
}

}  // namespace
}  // namespace s2sim::maps
