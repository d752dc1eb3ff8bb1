#include <cmath>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <zlib.h>

#include <s2sim/maps/centreline.h>
#include <s2sim/maps/sumo_import.h>
#include <s2sim/sim/input_error.h>

namespace s2sim::maps {
namespace {

const std::string kData = std::string(S2SIM_SOURCE_DIR) + "/tests/data/maps/";

Map load(const std::string& name, ImportOptions options = {}) {
  return Map(import_sumo_network(kData + name, options));
}

std::vector<std::string> ids(const Map& map, const std::vector<MapObjectRef>& refs) {
  std::vector<std::string> out;
  for (const auto& r : refs)
    out.push_back(std::string(layer_name(r.layer)) + ":" + map.object_id(r));
  return out;
}

std::vector<std::string> lane_ids(const Map& map, const std::vector<std::uint32_t>& lanes) {
  std::vector<std::string> out;
  for (std::uint32_t l : lanes) out.push_back(map.lanes()[l].id);
  return out;
}

using Strings = std::vector<std::string>;

// --- straight two-lane road -------------------------------------------------------------------

TEST(SumoImportStraight, LanesRoadblockAndNeighbours) {
  const Map map = load("two_lane_road.net.xml", {.find_additional_files = false});
  EXPECT_EQ(map.count(MapLayer::kLane), 2u);
  EXPECT_EQ(map.count(MapLayer::kRoadblock), 1u);
  EXPECT_EQ(map.count(MapLayer::kLaneConnector), 0u);
  EXPECT_EQ(map.count(MapLayer::kIntersection), 0u);  // dead ends with zero-area shapes
  EXPECT_EQ(map.count(MapLayer::kCarparkArea), 0u);
  const Lane& l0 = map.lanes()[*map.find_lane("E_0")];
  const Lane& l1 = map.lanes()[*map.find_lane("E_1")];
  EXPECT_DOUBLE_EQ(l0.length_m, 100.0);
  EXPECT_DOUBLE_EQ(l0.width_m, 3.2);
  EXPECT_DOUBLE_EQ(l1.speed_limit_mps, 20.0);
  EXPECT_EQ(l0.left, static_cast<std::int32_t>(*map.find_lane("E_1")));
  EXPECT_EQ(l0.right, -1);
  EXPECT_EQ(l1.right, static_cast<std::int32_t>(*map.find_lane("E_0")));
  EXPECT_EQ(l1.left, -1);
  const Roadblock& rb = map.roadblocks()[*map.find_roadblock("E")];
  EXPECT_EQ(lane_ids(map, rb.lanes), (Strings{"E_0", "E_1"}));
  ASSERT_EQ(rb.polygons.size(), 1u);
  EXPECT_EQ(map.polygons()[rb.polygons[0]].id, "E");
  EXPECT_TRUE(map.data().warnings.empty());
}

TEST(SumoImportStraight, DrivableInteriorBorderAndGrowth) {
  const Map map = load("two_lane_road.net.xml", {.find_additional_files = false});
  // Lanes cover y in [-3.2, 3.2], x in [0, 100]; every piece is grown by 1 cm.
  EXPECT_TRUE(map.in_drivable_area({50.0, 0.0}));
  EXPECT_TRUE(map.in_drivable_area({50.0, 3.2}));     // the lane's own edge, inside the growth
  EXPECT_TRUE(map.in_drivable_area({50.0, 3.205}));   // within 1 cm
  EXPECT_FALSE(map.in_drivable_area({50.0, 3.215}));  // beyond it
  EXPECT_FALSE(map.in_drivable_area({50.0, -3.3}));
  EXPECT_TRUE(map.in_drivable_area({-0.005, 1.0}));
  EXPECT_FALSE(map.in_drivable_area({-0.02, 1.0}));
  EXPECT_TRUE(map.in_drivable_area({100.005, -1.0}));
  EXPECT_FALSE(map.in_drivable_area({100.02, -1.0}));
  // The exact grown border: a point on it is outside (strict interior).
  const MapPolygon& rb = map.polygons()[map.roadblocks()[0].polygons[0]];
  double top = -1e9;
  for (const Point2& p : rb.ring) top = std::max(top, p.y);
  EXPECT_NEAR(top, 3.21, 1e-12);
  EXPECT_FALSE(map.in_drivable_area({50.0, top}));
  EXPECT_TRUE(map.in_drivable_area({50.0, std::nextafter(top, 0.0)}));
}

TEST(SumoImportStraight, LaneMembershipOverlapsOnlyAtTheSharedBorder) {
  const Map map = load("two_lane_road.net.xml", {.find_additional_files = false});
  EXPECT_EQ(lane_ids(map, map.lanes_containing({30.0, 1.0})), (Strings{"E_1"}));
  EXPECT_EQ(lane_ids(map, map.lanes_containing({30.0, -1.0})), (Strings{"E_0"}));
  // Both lanes are grown by 1 cm, so their shared border lies in both.
  EXPECT_EQ(lane_ids(map, map.lanes_containing({30.0, 0.0})), (Strings{"E_0", "E_1"}));
  EXPECT_EQ(lane_ids(map, map.lanes_containing({30.0, 0.02})), (Strings{"E_1"}));
  EXPECT_TRUE(map.lanes_containing({30.0, 5.0}).empty());
  EXPECT_EQ(ids(map, map.objects_containing({30.0, 1.0}, kAllLayers)),
            (Strings{"roadblock:E", "lane:E_1"}));
}

TEST(SumoImportStraight, NearestLaneWithHeadingError) {
  const Map map = load("two_lane_road.net.xml", {.find_additional_files = false});
  const auto m = map.nearest_lane({30.0, 1.0, 0.1});
  ASSERT_TRUE(m.has_value());
  EXPECT_EQ(map.lanes()[m->lane].id, "E_1");
  EXPECT_NEAR(m->distance_m, 0.6, 1e-12);
  EXPECT_NEAR(m->lateral_m, -0.6, 1e-12);  // right of E_1's centreline
  EXPECT_NEAR(m->progress_m, 30.0, 1e-12);
  EXPECT_NEAR(m->heading_error_rad, 0.1, 1e-12);
  // Facing backwards: heading error pi; excluded when only small errors are allowed.
  const auto back = map.nearest_lane({30.0, 1.0, M_PI});
  ASSERT_TRUE(back.has_value());
  EXPECT_NEAR(back->heading_error_rad, M_PI, 1e-12);
  EXPECT_FALSE(map.nearest_lane({30.0, 1.0, M_PI}, 10.0, M_PI / 4).has_value());
  EXPECT_FALSE(map.nearest_lane({30.0, 20.0, 0.0}, 10.0).has_value());  // 18.4 m away
  const auto near = map.lanes_near({30.0, 0.5, 0.0}, 5.0);
  ASSERT_EQ(near.size(), 2u);
  EXPECT_EQ(map.lanes()[near[0].lane].id, "E_1");  // 1.1 m
  EXPECT_NEAR(near[1].distance_m, 2.1, 1e-12);     // E_0
}

TEST(SumoImportStraight, ProximalPolygonsIntersectTheSquare) {
  const Map map = load("two_lane_road.net.xml", {.find_additional_files = false});
  const LayerMask layers = layer_bit(MapLayer::kRoadblock) | layer_bit(MapLayer::kLane);
  // The square [40, 60] x [5, 25] misses the road (top at y = 3.21).
  EXPECT_TRUE(map.proximal_polygons({50.0, 15.0}, 10.0, layers).empty());
  // [40, 60] x [2, 22] overlaps the roadblock and E_1 only.
  const auto hits = map.proximal_polygons({50.0, 12.0}, 10.0, layers);
  ASSERT_EQ(hits.size(), 2u);
  EXPECT_EQ(hits[0].id, "E_1");  // Map::polygons() order: lanes before their roadblock
  EXPECT_EQ(hits[1].id, "E");
  // A square far beyond the road's end.
  EXPECT_TRUE(map.proximal_polygons({300.0, 0.0}, 100.0, layers).empty());
  // One enclosing everything: all three polygons.
  EXPECT_EQ(map.proximal_polygons({50.0, 0.0}, 100.0, layers).size(), 3u);
  EXPECT_EQ(map.proximal_objects({50.0, 0.0}, 100.0, kAllLayers).size(), 3u);
}

TEST(SumoImportStraight, ParkingAreaFromTheAdditionalFileBesideTheNetwork) {
  const Map map = load("two_lane_road.net.xml");
  ASSERT_EQ(map.count(MapLayer::kCarparkArea), 1u);
  EXPECT_EQ(map.carparks()[0].id, "P1");
  // Its lane and capacity (roadsideCapacity="4", no explicit spaces), for demand generation.
  ASSERT_GE(map.carparks()[0].lane, 0);
  EXPECT_EQ(map.lanes()[static_cast<std::size_t>(map.carparks()[0].lane)].id, "E_0");
  EXPECT_EQ(map.carparks()[0].capacity, 4);
  // The strip: x in [20, 40], y in [-5.7, -3.2] (E_0's right edge at -3.2, 2.5 m deep).
  const auto in_carpark = [&](double x, double y) {
    return !map.objects_containing({x, y}, layer_bit(MapLayer::kCarparkArea)).empty();
  };
  EXPECT_TRUE(in_carpark(30.0, -4.5));
  EXPECT_TRUE(in_carpark(30.0, -5.69));
  EXPECT_FALSE(in_carpark(30.0, -5.75));
  EXPECT_FALSE(in_carpark(45.0, -4.5));
  EXPECT_FALSE(in_carpark(30.0, -2.0));
  EXPECT_TRUE(map.in_drivable_area({30.0, -4.5}));   // car parks are drivable
  EXPECT_FALSE(map.in_drivable_area({45.0, -4.5}));  // beside the road, off the strip
  EXPECT_TRUE(map.in_drivable_area({30.0, -3.2}));   // the seam between road and strip
}

TEST(SumoImportPermissions, BicyclesAreKeptOffTheMotorway) {
  // maps/highway: the motorway edges disallow "pedestrian bicycle moped", the local roads allow
  // everything.
  const Map map(
      import_sumo_network(std::string(S2SIM_SOURCE_DIR) + "/maps/highway/highway.net.xml"));
  const auto lane = [&](const char* id) { return map.lanes()[map.find_lane(id).value()]; };
  EXPECT_FALSE(lane("h0_h1_0").allows_bicycle);
  EXPECT_TRUE(lane("h0_h1_0").allows_passenger);
  EXPECT_TRUE(lane("l0_l1_1").allows_bicycle);
}

TEST(SumoImportStraight, GzippedNetworkGivesTheSameMap) {
  const std::string plain = kData + "two_lane_road.net.xml";
  const auto dir = std::filesystem::temp_directory_path() / "s2sim_maps_gz_test";
  std::filesystem::create_directories(dir);
  const std::string gz_path = (dir / "two_lane_road.net.xml.gz").string();
  std::ifstream in(plain, std::ios::binary);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  gzFile gz = gzopen(gz_path.c_str(), "wb");
  ASSERT_NE(gz, nullptr);
  ASSERT_EQ(gzwrite(gz, text.data(), static_cast<unsigned>(text.size())),
            static_cast<int>(text.size()));
  gzclose(gz);
  const Map a(import_sumo_network(plain, {.find_additional_files = false}));
  const Map b(import_sumo_network(gz_path));
  EXPECT_EQ(b.name(), "two_lane_road");
  ASSERT_EQ(a.polygons().size(), b.polygons().size());
  for (std::size_t i = 0; i < a.polygons().size(); ++i) {
    ASSERT_EQ(a.polygons()[i].ring.size(), b.polygons()[i].ring.size());
  }
  EXPECT_EQ(a.data().content_hash, b.data().content_hash);  // hash of the decompressed bytes
  std::filesystem::remove_all(dir);
}

// --- T-junction ------------------------------------------------------------------------------

TEST(SumoImportTJunction, LayersAndIds) {
  const Map map = load("signalised_t.net.xml");
  EXPECT_EQ(map.count(MapLayer::kRoadblock), 4u);
  EXPECT_EQ(map.count(MapLayer::kRoadblockConnector), 3u);
  EXPECT_EQ(map.count(MapLayer::kLane), 4u);
  EXPECT_EQ(map.count(MapLayer::kLaneConnector), 3u);
  EXPECT_EQ(map.count(MapLayer::kIntersection), 1u);
  EXPECT_EQ(map.count(MapLayer::kCrosswalk), 1u);
  EXPECT_EQ(map.count(MapLayer::kWalkway), 1u);
  const Intersection& j = map.intersections()[*map.find_intersection("J")];
  EXPECT_TRUE(j.signalised);
  EXPECT_EQ(j.type, "traffic_light");
  EXPECT_EQ(lane_ids(map, j.connectors), (Strings{":J_0_0", ":J_1_0", ":J_2_0"}));
  EXPECT_EQ(map.crosswalks()[0].id, ":J_c0");
  EXPECT_EQ(map.walkways()[0].id, ":J_w0");
}

TEST(SumoImportTJunction, ConnectorsCarrySignalsAndTurns) {
  const Map map = load("signalised_t.net.xml");
  const Lane& straight = map.lanes()[*map.find_lane(":J_0_0")];
  const Lane& right = map.lanes()[*map.find_lane(":J_1_0")];
  const Lane& from_south = map.lanes()[*map.find_lane(":J_2_0")];
  EXPECT_TRUE(straight.is_connector);
  EXPECT_EQ(straight.traffic_light, "J");
  EXPECT_EQ(straight.link_index, 0);
  EXPECT_EQ(straight.turn, TurnDirection::kStraight);
  EXPECT_EQ(right.link_index, 1);
  EXPECT_EQ(right.turn, TurnDirection::kRight);
  EXPECT_EQ(from_south.link_index, 2);
  EXPECT_EQ(straight.intersection, static_cast<std::int32_t>(*map.find_intersection("J")));
  EXPECT_EQ(lane_ids(map, map.lanes()[*map.find_lane("WJ_0")].successors),
            (Strings{":J_0_0", ":J_1_0"}));
  EXPECT_EQ(lane_ids(map, straight.predecessors), (Strings{"WJ_0"}));
  EXPECT_EQ(lane_ids(map, straight.successors), (Strings{"JE_0"}));
  EXPECT_EQ(lane_ids(map, map.lanes()[*map.find_lane("JE_0")].predecessors),
            (Strings{":J_0_0", ":J_2_0"}));
  EXPECT_NEAR(right.length_m, 3.4 * std::sqrt(2.0), 1e-12);
  // Roadblock graph: roadblock -> roadblock connector -> roadblock.
  const auto rb = [&](const char* id) { return *map.find_roadblock(id); };
  EXPECT_EQ(map.roadblocks()[rb("WJ")].successors,
            (std::vector<std::uint32_t>{rb(":J_0"), rb(":J_1")}));
  EXPECT_EQ(map.roadblocks()[rb(":J_1")].successors, (std::vector<std::uint32_t>{rb("JS")}));
  EXPECT_EQ(map.roadblocks()[rb("JE")].predecessors,
            (std::vector<std::uint32_t>{rb(":J_0"), rb(":J_2")}));
  EXPECT_TRUE(map.roadblocks()[rb(":J_0")].is_connector);
  EXPECT_EQ(map.roadblocks()[rb(":J_0")].intersection, straight.intersection);
}

TEST(SumoImportTJunction, DrivableAreaClosesRoundingGapsOnly) {
  const Map map = load("signalised_t.net.xml");
  EXPECT_TRUE(map.in_drivable_area({0.0, 0.0}));
  EXPECT_TRUE(map.in_drivable_area({4.0, 4.0}));    // junction square, north-east corner
  EXPECT_TRUE(map.in_drivable_area({0.0, 5.005}));  // the junction's growth
  EXPECT_FALSE(map.in_drivable_area({0.0, 5.02}));
  EXPECT_FALSE(map.in_drivable_area({-20.0, 1.0}));  // north of the one-way west road
  // The west road ends 1 cm short of the junction: the gap is closed...
  EXPECT_TRUE(map.in_drivable_area({-5.005, -1.6}));
  EXPECT_TRUE(map.in_drivable_area({-5.005, -3.1}));
  // ... the east road starts 10 cm after it: that gap stays (connector ends at x = 5).
  EXPECT_FALSE(map.in_drivable_area({5.05, -1.6}));
  EXPECT_TRUE(map.in_drivable_area({5.2, -1.6}));
  // The walking area [-5, -3] x [3, 5] is cut out of the intersection.
  EXPECT_FALSE(map.in_drivable_area({-4.0, 4.0}));
  EXPECT_EQ(ids(map, map.objects_containing({-4.0, 4.0}, kAllLayers)), (Strings{"walkway::J_w0"}));
  EXPECT_TRUE(map.in_drivable_area({-2.9, 4.0}));
  // The crossing lies on the south road: both crosswalk and drivable.
  EXPECT_EQ(ids(map, map.objects_containing({-1.0, -8.0}, kAllLayers)),
            (Strings{"roadblock:JS", "lane:JS_0", "crosswalk::J_c0"}));
  EXPECT_FALSE(map.in_drivable_area({0.0, -110.0}));
}

TEST(SumoImportTJunction, IntersectionAlsoCoversConnectorsOutsideItsShape) {
  // Junction shapes alone leave gaps where turns cut corners; here every connector is inside the
  // square, so test the union the other way: the connector area is part of the intersection.
  const Map map = load("signalised_t.net.xml");
  const auto in = map.objects_containing({-3.3, -3.3}, kAllLayers);  // on the right turn
  EXPECT_EQ(ids(map, in),
            (Strings{"lane_connector::J_1_0", "intersection:J", "roadblock_connector::J_1"}));
}

// --- bends ------------------------------------------------------------------------------------

TEST(SumoImportBend, MitredOuterCornerAndInnerSide) {
  // SUMO's polyline as it is: this is about the band's mitres, not the smoothing.
  const Map map = load("bend.net.xml", {.smoothing_chord_error_m = 0.0});
  const std::uint32_t b = *map.find_lane("B_0");
  const auto in_b = [&](double x, double y) {
    const auto lanes = map.lanes_containing({x, y});
    return std::find(lanes.begin(), lanes.end(), b) != lanes.end();
  };
  EXPECT_DOUBLE_EQ(map.lanes()[b].length_m, 100.0);  // the repeated point is dropped
  EXPECT_EQ(map.lanes()[b].centreline.size(), 3u);
  EXPECT_TRUE(in_b(25.0, 1.5));
  EXPECT_TRUE(in_b(51.5, -1.5));  // the mitre square at the outer corner (51.6, -1.6)
  EXPECT_FALSE(in_b(51.7, -1.7));
  EXPECT_TRUE(in_b(48.5, 1.5));   // inner corner region (48.4, 1.6)
  EXPECT_FALSE(in_b(47.0, 2.0));  // inside the bend, off the lane
  EXPECT_TRUE(in_b(49.0, 40.0));
  // Every point of the centreline, and up to 1.5 m either side, is in the lane.
  const Centreline c(map.lanes()[b].centreline);
  for (double s = 0.0; s <= c.length(); s += 0.5) {
    const Pose2 p = c.pose_at(s);
    for (double off : {-1.5, 0.0, 1.5}) {
      const Point2 q{p.x - std::sin(p.heading) * off, p.y + std::cos(p.heading) * off};
      EXPECT_TRUE(in_b(q.x, q.y)) << s << " " << off;
    }
  }
}

TEST(SumoImportBend, HairpinStaysCoveredWithoutASpike) {
  // SUMO's polyline as it is: this is about the band's mitres, not the smoothing.
  const Map map = load("bend.net.xml", {.smoothing_chord_error_m = 0.0});
  const std::uint32_t h = *map.find_lane("H_0");
  const Lane& lane = map.lanes()[h];
  ASSERT_EQ(lane.polygons.size(), 1u);
  const Centreline c(lane.centreline);
  for (double s = 0.0; s <= c.length(); s += 0.25) {
    const Pose2 p = c.pose_at(s);
    EXPECT_TRUE(map.polygon_index().contains(lane.polygons[0], {p.x, p.y})) << s;
  }
  // The mitre at (50, 100) would reach ~32 m beyond the vertex; it is cut off to a bevel whose
  // edge crosses y = 100.5 at x = 50.105.
  EXPECT_TRUE(map.lanes_containing({52.0, 101.0}).empty());
  EXPECT_TRUE(map.lanes_containing({60.0, 99.0}).empty());
  EXPECT_FALSE(map.lanes_containing({50.08, 100.5}).empty());
  EXPECT_TRUE(map.lanes_containing({50.3, 100.5}).empty());
}

TEST(SumoImportBend, ZeroLengthLaneIsKeptWithAWarning) {
  const Map map = load("bend.net.xml");
  const auto z = map.find_lane("Z_0");
  ASSERT_TRUE(z.has_value());
  EXPECT_TRUE(map.lanes()[*z].polygons.empty());
  EXPECT_DOUBLE_EQ(map.lanes()[*z].length_m, 0.0);
  ASSERT_EQ(map.data().warnings.size(), 1u);
  EXPECT_NE(map.data().warnings[0].find("bend.net.xml:14: lane 'Z_0' has no length"),
            std::string::npos)
      << map.data().warnings[0];
}

// --- bad input --------------------------------------------------------------------------------

std::string import_error(const std::string& file) {
  try {
    import_sumo_network(kData + "bad/" + file);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(SumoImportBadInput, MessagesNameFileLineElementAndProblem) {
  EXPECT_EQ(import_error("malformed.net.xml"),
            kData + "bad/malformed.net.xml:5: malformed XML: Start-end tags mismatch");
  EXPECT_EQ(import_error("missing_shape.net.xml"),
            kData + "bad/missing_shape.net.xml:4: <lane id=\"E_0\">: missing attribute 'shape'");
  EXPECT_EQ(import_error("non_numeric_shape.net.xml"),
            kData +
                "bad/non_numeric_shape.net.xml:4: <lane id=\"E_0\">: attribute 'shape': "
                "\"100.00,abc\" is not an x,y point");
  EXPECT_EQ(import_error("one_point_lane.net.xml"),
            kData +
                "bad/one_point_lane.net.xml:7: <lane id=\"F_0\">: attribute 'shape' has 1 "
                "point(s); a lane needs at least 2");
  EXPECT_EQ(import_error("old_version.net.xml"),
            kData +
                "bad/old_version.net.xml:2: <net>: unsupported network version \"0.27\" "
                "(supported: SUMO 1.x networks, versions 1.0 to 1.20)");
  EXPECT_EQ(import_error("no_version.net.xml"),
            kData +
                "bad/no_version.net.xml:2: <net>: missing attribute 'version' (networks "
                "from SUMO before 1.0 are not supported)");
  EXPECT_EQ(import_error("bad_speed.net.xml"),
            kData +
                "bad/bad_speed.net.xml:4: <lane id=\"E_0\">: attribute 'speed' is not a "
                "finite number: \"fast\"");
  EXPECT_EQ(import_error("not_a_net.net.xml"),
            kData +
                "bad/not_a_net.net.xml: not a SUMO network: the root element is <routes>, "
                "expected <net>");
  EXPECT_EQ(import_error("parking_unknown_lane.net.xml"),
            kData +
                "bad/parking_unknown_lane.add.xml:4: <parkingArea id=\"P2\">: unknown road "
                "lane 'X_0'");
  EXPECT_EQ(import_error("does_not_exist.net.xml"),
            kData + "bad/does_not_exist.net.xml: cannot open file: No such file or directory");
}

TEST(SumoImportBadInput, SelfIntersectingJunctionIsRepairedWithAWarning) {
  const Map map(import_sumo_network(kData + "bad/self_intersecting_junction.net.xml"));
  ASSERT_EQ(map.data().warnings.size(), 1u);
  EXPECT_NE(map.data().warnings[0].find("self_intersecting_junction.net.xml:9: junction 'J' has "
                                        "a self-intersecting shape"),
            std::string::npos)
      << map.data().warnings[0];
  // Even-odd fill of the bow tie (-5,-5) (5,5) (5,-5) (-5,5): the left and right triangles.
  EXPECT_TRUE(map.in_drivable_area({-4.0, 0.0}));
  EXPECT_TRUE(map.in_drivable_area({4.0, 0.0}));
  EXPECT_FALSE(map.in_drivable_area({0.0, 4.0}));
  EXPECT_FALSE(map.in_drivable_area({0.0, -4.0}));
}

}  // namespace
}  // namespace s2sim::maps
