// The second real city: West Oakland (maps/west_oakland, OpenStreetMap data converted with
// netconvert's usual OSM options, junctions joined). Every Pacifica box along every lane and
// connector is inside the drivable area or has a geometric reason, as on LuST.

#include <algorithm>
#include <cstdio>

#include <gtest/gtest.h>

#include <s2sim/maps/coverage.h>
#include <s2sim/maps/sumo_import.h>

namespace s2sim::maps {
namespace {

const std::string kWestOakland =
    std::string(S2SIM_SOURCE_DIR) + "/maps/west_oakland/west_oakland.net.xml";

TEST(OsmCityCoverage, WestOaklandEveryBoxIsInsideOrExplained) {
  const Map map(import_sumo_network(kWestOakland));
  EXPECT_TRUE(map.data().warnings.empty());
  EXPECT_EQ(map.count(MapLayer::kLane), 84u);
  EXPECT_EQ(map.count(MapLayer::kIntersection), 41u);
  EXPECT_EQ(map.count(MapLayer::kCrosswalk), 40u);
  // netconvert joined 2 groups of nearby OSM nodes into cluster junctions (dual carriageways).
  const auto clusters =
      std::count_if(map.intersections().begin(), map.intersections().end(),
                    [](const Intersection& i) { return i.id.starts_with("cluster_"); });
  EXPECT_EQ(clusters, 2);
  const CoverageReport r = check_coverage(map);
  const auto reason = [&](CoverageReason c) { return r.failures_by_reason[static_cast<int>(c)]; };
  EXPECT_EQ(reason(CoverageReason::kUnexplained), 0u);
  EXPECT_GT(r.boxes, 15000u);
  EXPECT_GT(r.percent_inside(), 97.0);
  std::printf(
      "West Oakland coverage: %.2f%% (%zu of %zu boxes; %zu lanes and connectors): curve %zu, "
      "turnaround %zu, map_edge %zu, unexplained %zu\n",
      r.percent_inside(), r.boxes_inside, r.boxes, r.lanes_checked, reason(CoverageReason::kCurve),
      reason(CoverageReason::kTurnaround), reason(CoverageReason::kMapEdge),
      reason(CoverageReason::kUnexplained));
}

}  // namespace
}  // namespace s2sim::maps
