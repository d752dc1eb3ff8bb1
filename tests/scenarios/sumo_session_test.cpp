// SumoSession on the `straight` test network (two 500 m roadblocks A-B-C, car lanes AB_1 and
// BC_1 at y = -1.6): what closed-loop SUMO agents use to inject an ego.

#include <cmath>
#include <fstream>
#include <optional>
#include <string>

#include <gtest/gtest.h>

#include <s2sim/scenarios/sumo_session.h>
#include <s2sim/sim/input_error.h>

#include "../support/mined_log.h"
#include "test_scenes.h"

namespace s2sim::scenarios {
namespace {

SumoSessionOptions straight_road(const testing::TempDir& dir) {
  const std::string routes = dir.file("types.rou.xml");
  std::ofstream(routes) << R"(<routes>
  <vType id="car" length="5.00" width="2.00" minGap="2.50" accel="2.6" decel="4.5" sigma="0"/>
</routes>
)";
  SumoSessionOptions options;
  options.net_file = test_support::test_network("straight");
  options.route_files = {routes};
  options.seed = 1;
  options.end_s = 100.0;
  return options;
}

const SumoActorState* find(const SumoSession& sumo, const std::string& id) {
  for (const SumoActorState& a : sumo.actors()) {
    if (a.id == id) return &a;
  }
  return nullptr;
}

TEST(SumoSession, InsertsAVehicleAtItsLanePositionAndSpeed) {
  testing::TempDir dir;
  SumoSession sumo(straight_road(dir));
  sumo.add_vehicle({"ego", "car", {"AB", "BC"}, 1, 50.0, 10.0});
  sumo.step_to(0.1);
  const SumoActorState* ego = find(sumo, "ego");
  ASSERT_NE(ego, nullptr);
  EXPECT_EQ(ego->lane_id, "AB_1");
  EXPECT_NEAR(ego->lane_position_m, 50.0, 1.01);  // inserted, then at most one 0.1 s step on
  EXPECT_NEAR(ego->y, -1.6, 1e-9);
  EXPECT_NEAR(ego->angle_deg, 90.0, 1e-9);  // east
  EXPECT_EQ(sumo.vehicle_type("ego"), "car");
  EXPECT_EQ(sumo.vehicle_route("ego"), (std::vector<std::string>{"AB", "BC"}));
  EXPECT_DOUBLE_EQ(sumo.type_size("car").length_m, 5.0);
  EXPECT_DOUBLE_EQ(sumo.time_s(), 0.1);
}

TEST(SumoSession, MoveToXYPlacesTheFrontBumperExactlyAndSetSpeedHolds) {
  testing::TempDir dir;
  SumoSession sumo(straight_road(dir));
  sumo.add_vehicle({"ego", "car", {"AB", "BC"}, 1, 50.0, 10.0});
  sumo.step_to(0.1);
  sumo.set_speed_mode("ego", kSpeedModeNoChecks);
  sumo.set_lane_change_mode("ego", kLaneChangeModeNone);
  // Between the two lanes of AB (y = -4.2 and -1.6): keepRoute=2 keeps the exact lateral place.
  sumo.move_to_xy("ego", 200.0, -2.5, 0.1);
  sumo.set_speed("ego", 4.0);
  sumo.step_to(0.2);
  const SumoActorState* ego = find(sumo, "ego");
  ASSERT_NE(ego, nullptr);
  EXPECT_NEAR(ego->x, 200.0, 1e-6);
  EXPECT_NEAR(ego->y, -2.5, 1e-6);
  EXPECT_NEAR(ego->angle_deg, 90.0 - 0.1 * 180.0 / M_PI, 1e-6);
  // Beyond the junction, on BC.
  sumo.move_to_xy("ego", 700.0, -1.6, 0.0);
  sumo.step_to(0.3);
  ego = find(sumo, "ego");
  ASSERT_NE(ego, nullptr);
  EXPECT_EQ(ego->lane_id, "BC_1");
  EXPECT_NEAR(ego->x, 700.0, 1e-6);
  // With every check off and no further moveToXY, SUMO drives it at the set speed.
  sumo.step_to(0.4);
  ego = find(sumo, "ego");
  EXPECT_NEAR(ego->speed_mps, 4.0, 1e-9);
  EXPECT_NEAR(ego->x, 700.4, 1e-6);
}

TEST(SumoSession, VehiclesWithinARadiusOfAPoint) {
  testing::TempDir dir;
  SumoSession sumo(straight_road(dir));
  sumo.add_vehicle({"near", "car", {"AB", "BC"}, 1, 100.0, 0.0});
  sumo.add_vehicle({"far", "car", {"AB", "BC"}, 1, 300.0, 0.0});
  sumo.step_to(0.1);
  const auto ids = [](const std::vector<SumoActorState>& states) {
    std::vector<std::string> out;
    for (const SumoActorState& s : states) out.push_back(s.id);
    return out;
  };
  EXPECT_EQ(ids(sumo.vehicles_within(100.0, -1.6, 50.0)), (std::vector<std::string>{"near"}));
  EXPECT_EQ(ids(sumo.vehicles_within(200.0, -1.6, 150.0)),
            (std::vector<std::string>{"far", "near"}));
  EXPECT_TRUE(sumo.vehicles_within(800.0, -1.6, 50.0).empty());
}

TEST(SumoSession, ReportsOnlyTheListedActorsAndTheirStatesUnchanged) {
  // Three cars, "late" added after two steps; listing "lead" and "late" reports exactly their
  // states of the unlisted session, step by step, and never "other".
  const auto run = [](std::optional<std::vector<std::string>> listed) {
    testing::TempDir dir;
    SumoSessionOptions options = straight_road(dir);
    options.reported_actor_ids = std::move(listed);
    SumoSession sumo(options);
    sumo.add_vehicle({"lead", "car", {"AB", "BC"}, 1, 120.0, 8.0});
    sumo.add_vehicle({"other", "car", {"AB", "BC"}, 1, 60.0, 12.0});
    std::vector<std::vector<SumoActorState>> steps;
    for (int k = 1; k <= 30; ++k) {
      if (k == 3) sumo.add_vehicle({"late", "car", {"AB", "BC"}, 1, 20.0, 14.0});
      sumo.step_to(0.1 * k);
      steps.push_back(sumo.actors());
    }
    return steps;
  };
  const auto all = run(std::nullopt);
  const auto listed = run(std::vector<std::string>{"lead", "late", "never_there"});
  ASSERT_EQ(all.size(), listed.size());
  int late_seen = 0;
  for (std::size_t k = 0; k < all.size(); ++k) {
    std::vector<const SumoActorState*> expected;
    for (const SumoActorState& a : all[k]) {
      if (a.id != "other") expected.push_back(&a);
    }
    ASSERT_EQ(listed[k].size(), expected.size()) << "step " << k;
    for (std::size_t i = 0; i < expected.size(); ++i) {
      const SumoActorState& a = *expected[i];
      const SumoActorState& b = listed[k][i];
      EXPECT_EQ(a.id, b.id);
      EXPECT_EQ(a.x, b.x);
      EXPECT_EQ(a.y, b.y);
      EXPECT_EQ(a.angle_deg, b.angle_deg);
      EXPECT_EQ(a.speed_mps, b.speed_mps);
      EXPECT_EQ(a.acceleration_mps2, b.acceleration_mps2);
      EXPECT_EQ(a.lane_id, b.lane_id);
      EXPECT_EQ(a.lane_position_m, b.lane_position_m);
      EXPECT_EQ(a.route_index, b.route_index);
      late_seen += a.id == "late";
    }
  }
  EXPECT_GE(late_seen, 25);
  EXPECT_EQ(all.back().size(), 3u);
}

TEST(SumoSession, OneLiveSessionPerProcess) {
  testing::TempDir dir;
  {
    SumoSession first(straight_road(dir));
    try {
      SumoSession second(straight_road(dir));
      FAIL() << "a second session started";
    } catch (const std::logic_error& e) {
      EXPECT_NE(std::string(e.what()).find("a SUMO simulation is already running in this process"),
                std::string::npos);
    }
    first.step_to(0.1);  // the first is untouched
  }
  SumoSession after(straight_road(dir));  // closed: the next one may start
  after.step_to(0.1);
}

TEST(SumoSession, ABrokenNetworkIsAnInputErrorNamingIt) {
  testing::TempDir dir;
  SumoSessionOptions options = straight_road(dir);
  options.net_file = dir.file("broken.net.xml");
  std::ofstream(options.net_file) << "<net><edge id=\"a\"";
  options.description = "the log broken-s1";
  try {
    SumoSession sumo(options);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(
        std::string(e.what()).rfind(options.net_file + ": SUMO cannot load the log broken-s1: ", 0),
        0u)
        << e.what();
  }
}

TEST(SumoSession, AVehicleWithoutARouteIsAnInputError) {
  testing::TempDir dir;
  SumoSession sumo(straight_road(dir));
  EXPECT_THROW(sumo.add_vehicle({"ego", "car", {}, 1, 0.0, 0.0}), InputError);
  EXPECT_THROW(sumo.add_vehicle({"ego", "no-such-type", {"AB"}, 1, 0.0, 0.0}), InputError);
}

}  // namespace
}  // namespace s2sim::scenarios
