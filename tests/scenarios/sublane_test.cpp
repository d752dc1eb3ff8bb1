// Lane changes under SUMO's sublane model: a SUMO log with the demand of a split (grid3, three
// lanes per roadblock) is scanned for lane changes (a vehicle's lane becomes another lane of the
// same roadblock from one 0.1 s step to the next). Without the sublane model SUMO moves the
// vehicle a whole lane width (3.2 m) sideways in that one step; with it the vehicle drifts over
// at its bounded lateral speed (maxSpeedLat) for seconds.

#include <algorithm>
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include <s2sim/scenarios/demand.h>
#include <s2sim/scenarios/sumo_conversion.h>
#include <s2sim/scenarios/traffic_run.h>

#include "../support/mined_log.h"

namespace s2sim::scenarios {
namespace {

struct LaneChangeScan {
  int lane_changes = 0;
  // The largest sideways motion (across the vehicle's heading) of a front bumper in one step
  // within +-5 s of a lane change on its roadblock, and the fewest steps of such a window
  // that move it sideways by more than 2 cm.
  double max_lateral_step_m = 0.0;
  int min_moving_steps = 1 << 30;
};

std::string roadblock_of(const std::string& lane) {
  return lane.substr(0, lane.rfind('_'));
}

// Sideways motion of the front bumper from step k to k + 1, across the heading at step k.
double lateral_step_m(const RecordedActor& a, int k) {
  const ActorSample& s0 = a.at(k);
  const ActorSample& s1 = a.at(k + 1);
  const double h = sumo_conversion::heading_from_compass_deg(s0.angle_deg);
  return std::abs(-(s1.x - s0.x) * std::sin(h) + (s1.y - s0.y) * std::cos(h));
}

LaneChangeScan scan(double lateral_resolution_m) {
  const maps::LoadedMap loaded = test_support::load_test_map("grid3");
  const Demand demand = generate_demand(loaded.map, {}, 3, 60.0);
  TrafficRunInputs in;
  in.log_name = "grid3-s3";
  in.map_name = "grid3";
  in.net_file = test_support::test_network("grid3");
  in.routes_xml = demand.routes_xml;
  in.seed = 3;
  in.duration_s = 60.0;
  in.lateral_resolution_m = lateral_resolution_m;
  const RecordedLog log = run_traffic(in);

  constexpr int kWindowSteps = 50;
  LaneChangeScan result;
  for (const RecordedActor& a : log.actors) {
    if (a.kind != ActorKind::kVehicle || !a.incident_steps.empty()) continue;
    const int first = a.first_step;
    const int last = a.first_step + static_cast<int>(a.samples.size()) - 1;
    for (int k = first; k < last; ++k) {
      const std::string& lane0 = log.lane_names[static_cast<std::size_t>(a.at(k).lane)];
      const std::string& lane1 = log.lane_names[static_cast<std::size_t>(a.at(k + 1).lane)];
      if (lane0 == lane1 || lane0.starts_with(':') || roadblock_of(lane0) != roadblock_of(lane1)) {
        continue;
      }
      ++result.lane_changes;
      // Only steps on this roadblock: junctions' internal lanes have kinks of their own.
      const auto on_roadblock = [&](int j) {
        const std::string& lane = log.lane_names[static_cast<std::size_t>(a.at(j).lane)];
        return !lane.starts_with(':') && roadblock_of(lane) == roadblock_of(lane0);
      };
      int moving_steps = 0;
      for (int j = std::max(first, k - kWindowSteps); j < std::min(last, k + kWindowSteps); ++j) {
        if (!on_roadblock(j) || !on_roadblock(j + 1)) continue;
        const double step_m = lateral_step_m(a, j);
        result.max_lateral_step_m = std::max(result.max_lateral_step_m, step_m);
        if (step_m > 0.02) ++moving_steps;
      }
      result.min_moving_steps = std::min(result.min_moving_steps, moving_steps);
    }
  }
  return result;
}

TEST(Sublane, LaneChangesTakeSecondsAtBoundedLateralSpeed) {
  const LaneChangeScan s = scan(kLateralResolution_m);
  ASSERT_GE(s.lane_changes, 5);
  // maxSpeedLat 1 m/s moves 0.1 m per step across the lane. SUMO's body angle turns only about
  // half as far as the direction of motion (at most atan(0.25) = 14 degrees off the lane), so at
  // 20 m/s a 2 m step also moves ~0.25 m across the heading; nowhere near a lane width.
  EXPECT_LT(s.max_lateral_step_m, 0.4) << s.lane_changes << " lane changes";
  // Every lane change drifts over for more than a second.
  EXPECT_GE(s.min_moving_steps, 10) << s.max_lateral_step_m << " " << s.lane_changes;
}

// The same scan without the sublane model sees SUMO's one-step jump, so the test above would
// catch a configuration that drops --lateral-resolution.
TEST(Sublane, WithoutSublaneModelALaneChangeIsOneStep) {
  const LaneChangeScan s = scan(0.0);
  ASSERT_GE(s.lane_changes, 5);
  EXPECT_GT(s.max_lateral_step_m, 3.0) << s.lane_changes;
  EXPECT_LE(s.min_moving_steps, 1);
}

}  // namespace
}  // namespace s2sim::scenarios
