// A stored scene becomes NAVSIM's metric cache: the GT observation from 2 Hz annotations, route
// correction, the centreline, red lights and PDM-Closed, on hand-built scenes over the signalised
// T-junction test network (W -> J -> E along y = -1.6, a right turn J -> S).
#include <cmath>
#include <numbers>
#include <set>

#include <gtest/gtest.h>

#include <s2sim/maps/sumo_import.h>
#include <s2sim/scoring/drivable_map.h>
#include <s2sim/scoring/pdm_centerline.h>
#include <s2sim/scoring/polygon_area.h>
#include <s2sim/scoring/route_correction.h>
#include <s2sim/scoring/scene_detections.h>
#include <s2sim/scoring/scene_preparation.h>
#include <s2sim/scoring/scene_scorer.h>
#include <s2sim/sim/input_error.h>

namespace s2sim::scoring {
namespace {

using scenarios::kCurrentSample;
using scenarios::kNumSamples;
using scenarios::ObjectSample;
using scenarios::ObjectTrack;
using scenarios::Scene;

constexpr auto kV1 = ScorerVersion::kNavsimV1;
constexpr auto kV2 = ScorerVersion::kNavsimV2;

// The ego drives along WJ_0 (y = -1.6) at `speed` m/s, its rear axle at x0 at t0.
Scene straight_scene(double x0 = -60.0, double speed = 10.0) {
  Scene s;
  s.token = "00112233445566ff";
  s.log_name = "signalised_t-s1";
  s.map_name = "signalised_t";
  s.ego_vehicle_id = "ego.1";
  s.t0_us = 30'000'000;
  for (int i = 0; i < kNumSamples; ++i) {
    auto& e = s.ego[static_cast<std::size_t>(i)];
    e.x = x0 + speed * (i - kCurrentSample) * 0.1;
    e.y = -1.6;
    e.vx = speed;
  }
  s.route_roadblock_ids = {"WJ", ":J_0", "JE"};
  return s;
}

ObjectTrack track(const std::string& token, scenarios::ObjectType type, int first, int last,
                  double x0, double y0, double vx, double vy, double heading) {
  ObjectTrack t{token, type, 4.0, 2.0, 1.5, {}};
  for (int i = first; i <= last; ++i) {
    const double dt = (i - kCurrentSample) * 0.1;
    t.samples[static_cast<std::size_t>(i)] = {true, x0 + vx * dt, y0 + vy * dt, heading, vx, vy};
  }
  return t;
}

const DetectedObject* find(const std::vector<DetectedObject>& frame, const std::string& token) {
  for (const DetectedObject& o : frame) {
    if (o.token == token) return &o;
  }
  return nullptr;
}

// --- GT observation --------------------------------------------------------------------------

TEST(GtDetections, LinearBetweenTwoHertzFramesHeadingUnwrapped) {
  Scene s = straight_scene();
  // Heading wraps from +pi to -pi between frames: the interpolation must go the short way.
  ObjectTrack t = track("car", scenarios::ObjectType::kVehicle, 0, 65, 0.0, 10.0, 5.0, 0.0, 0.0);
  for (int i = 0; i < kNumSamples; ++i) {
    t.samples[static_cast<std::size_t>(i)].heading =
        sim::normalize_angle(std::numbers::pi - 0.1 + 0.02 * (i - kCurrentSample));
  }
  // The 10 Hz samples between the 2 Hz frames are never read: make them absurd.
  t.samples[kCurrentSample + 2].x = 1e6;
  s.objects = {t};
  const auto frames = interpolate_gt_detections(s, kV1);
  ASSERT_EQ(frames.size(), 51u);
  for (int k = 0; k <= 50; ++k) {
    const DetectedObject* o = find(frames[static_cast<std::size_t>(k)], "car");
    ASSERT_NE(o, nullptr) << k;
    EXPECT_NEAR(o->center.x, 0.5 * k, 1e-12) << k;
    EXPECT_NEAR(sim::normalize_angle(o->center.heading - (std::numbers::pi - 0.1 + 0.02 * k)), 0.0,
                1e-12)
        << k;
    EXPECT_EQ(o->vx_mps, 5.0);
  }
  // Step 2 is interpolated between the frames at 0 and 0.5 s, not read from sample 17.
  EXPECT_NEAR(frames[2][0].center.x, 1.0, 1e-12);
  EXPECT_EQ(interpolate_gt_detections(s, kV2).size(), 41u);
}

TEST(GtDetections, TracksLiveWithinTheirFirstAndLastFrame) {
  Scene s = straight_scene();
  // Present at 2 Hz frames 0 .. 4 (samples 15 .. 36): steps 0 .. 20.
  s.objects.push_back(track("short", scenarios::ObjectType::kVehicle, 12, 36, 0, 10, 2, 0, 0));
  // Appears at 1.2 s (sample 27): first frame 1.5 s (step 15).
  s.objects.push_back(track("late", scenarios::ObjectType::kBicycle, 27, 65, 0, 20, 3, 0, 0));
  const auto frames = interpolate_gt_detections(s, kV1);
  for (int k = 0; k <= 50; ++k) {
    EXPECT_EQ(find(frames[static_cast<std::size_t>(k)], "short") != nullptr, k <= 20) << k;
    EXPECT_EQ(find(frames[static_cast<std::size_t>(k)], "late") != nullptr, k >= 15) << k;
  }
}

TEST(GtDetections, AnObjectSeenInOneFrameStandsThereThroughout) {
  Scene s = straight_scene();
  // Seen only at t0 (leaves before 0.5 s), and only at 5 s (appears after 4.5 s).
  s.objects.push_back(track("gone", scenarios::ObjectType::kVehicle, 0, 18, 1, 10, 8, 0, 0.3));
  s.objects.push_back(track("new", scenarios::ObjectType::kVehicle, 62, 65, 50, 10, 8, 0, 0));
  const auto v1 = interpolate_gt_detections(s, kV1);
  for (int k = 0; k <= 50; ++k) {
    const DetectedObject* gone = find(v1[static_cast<std::size_t>(k)], "gone");
    const DetectedObject* fresh = find(v1[static_cast<std::size_t>(k)], "new");
    ASSERT_TRUE(gone && fresh) << k;
    EXPECT_EQ(gone->center.x, 1.0);  // its t0 pose, velocity kept
    EXPECT_EQ(gone->center.heading, 0.3);
    EXPECT_EQ(gone->vx_mps, 8.0);
    EXPECT_EQ(fresh->center.x, 50.0 + 8.0 * 5.0);  // its pose at 5 s
  }
  // v2 reads the frames of 0 .. 4 s only: the late one is never seen.
  const auto v2 = interpolate_gt_detections(s, kV2);
  for (const auto& frame : v2) {
    EXPECT_NE(find(frame, "gone"), nullptr);
    EXPECT_EQ(find(frame, "new"), nullptr);
  }
}

TEST(GtDetections, StaticObjectsHaveNoVelocityAndOrderIsFirstAppearance) {
  Scene s = straight_scene();
  s.objects.push_back(track("b_late", scenarios::ObjectType::kVehicle, 40, 65, 0, 10, 1, 0, 0));
  ObjectTrack cone = track("a_cone", scenarios::ObjectType::kTrafficCone, 0, 65, 5, 5, 0, 0, 0);
  cone.samples[kCurrentSample].vx = 3.0;  // a bogus logged velocity
  s.objects.push_back(cone);
  const auto frames = interpolate_gt_detections(s, kV1);
  ASSERT_EQ(frames[0].size(), 1u);
  EXPECT_EQ(frames[0][0].token, "a_cone");
  EXPECT_EQ(frames[0][0].type, ObjectType::kTrafficCone);
  EXPECT_EQ(frames[0][0].vx_mps, 0.0);
  ASSERT_EQ(frames[30].size(), 2u);
  EXPECT_EQ(frames[30][1].token, "b_late");
  const auto now = current_detections(s);
  ASSERT_EQ(now.size(), 1u);
  EXPECT_EQ(now[0].vx_mps, 0.0);
}

// --- on the map ------------------------------------------------------------------------------

class SignalisedT : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    map_ = new maps::Map(maps::import_sumo_network(std::string(S2SIM_SOURCE_DIR) +
                                                   "/tests/data/maps/signalised_t.net.xml"));
  }
  static void TearDownTestSuite() { delete map_; }
  static const maps::Map& map() { return *map_; }
  static std::uint32_t rb(const char* id) { return *map_->find_roadblock(id); }
  static std::vector<std::string> ids(const std::vector<std::uint32_t>& roadblocks) {
    std::vector<std::string> out;
    for (const std::uint32_t r : roadblocks) out.push_back(map_->roadblocks()[r].id);
    return out;
  }
  static maps::Map* map_;
};
maps::Map* SignalisedT::map_ = nullptr;

using Strings = std::vector<std::string>;

TEST_F(SignalisedT, TheContextOfAStraightDrive) {
  const Scene s = straight_scene();
  const PreparedScene p = prepare_scene(s, map(), kV1);
  const ScoringContext& c = p.context;
  EXPECT_EQ(c.token, s.token);
  EXPECT_EQ(c.timestamp_us, s.t0_us);
  EXPECT_EQ(c.ego.x, -60.0);
  EXPECT_EQ(c.ego.vx, 10.0);
  ASSERT_EQ(c.ego_history.size(), 4u);
  EXPECT_EQ(c.ego_history[0].timestamp_us, s.t0_us - 1'500'000);
  EXPECT_DOUBLE_EQ(c.ego_history[0].state.x, -75.0);
  EXPECT_EQ(c.route_lane_ids, (Strings{"WJ_0", ":J_0_0", "JE_0"}));
  EXPECT_EQ(p.corrected_route, (Strings{"WJ", ":J_0", "JE"}));
  EXPECT_EQ(p.starting_lane, "WJ_0");
  // The centreline: the three baselines at <= 0.5 m spacing, joint points twice.
  ASSERT_EQ(c.centerline.size(), p.centerline_speed_limits_mps.size());
  EXPECT_EQ(c.centerline.front().x, -100.0);
  EXPECT_EQ(c.centerline.back().x, 100.0);
  EXPECT_EQ(c.centerline.size(), (190 + 1) + (20 + 1) + (190 + 1));
  EXPECT_DOUBLE_EQ(p.centerline_speed_limits_mps.front(), 13.89);
  // The 200 m square around the ego centre (-58.5, -1.6) reaches x = 41.5: every roadblock, the
  // lanes and connectors of the junction, and the junction itself.
  std::set<std::string> layers_ids;
  for (const auto& poly : c.map_polygons) {
    layers_ids.insert(std::string(maps::layer_name(poly.layer)) + ":" + poly.id);
  }
  for (const char* want : {"roadblock:WJ", "roadblock:JE", "roadblock:JS", "roadblock:SJ",
                           "lane:WJ_0", "lane_connector::J_1_0", "intersection:J"}) {
    EXPECT_TRUE(layers_ids.contains(want)) << want;
  }
  EXPECT_FALSE(layers_ids.contains("roadblock_connector::J_0"));  // not a drivable layer
  // Human trajectory: 8 poses 5 m apart.
  ASSERT_EQ(c.human_trajectory.poses.size(), 8u);
  EXPECT_NEAR(c.human_trajectory.poses[7].x, 40.0, 1e-9);
  // PDM-Closed: 51 poses from t0 along the lane, speeding towards 13.89 m/s.
  ASSERT_EQ(c.pdm_closed_trajectory.size(), 51u);
  EXPECT_NEAR(c.pdm_closed_trajectory[0].y, -1.6, 1e-9);
  EXPECT_GT(c.pdm_closed_trajectory[50].x, -60.0 + 45.0);
  EXPECT_TRUE(c.red_lights.size() == 41 && c.red_lights[0].empty());
  // The human scores 1 apart from progress (PDM-Closed drives faster).
  const SceneScorer scorer(c, kV1, p.drivable_map, c.pdm_closed_trajectory);
  const SubScores h = scorer.score(c.human_trajectory).final;
  EXPECT_EQ(h.no_at_fault_collisions, 1.0);
  EXPECT_EQ(h.drivable_area_compliance, 1.0);
  EXPECT_EQ(h.time_to_collision_within_bound, 1.0);
  EXPECT_EQ(h.comfort, 1.0);
  EXPECT_GT(h.ego_progress, 0.75);
  EXPECT_LT(h.ego_progress, 1.0);
}

// A SUMO lane is a sparse polyline (WJ_0: two vertices 95 m apart), and NAVSIM's
// PDMPath.substring keeps only the path vertices inside the interval when there are at least two.
// With a sparse centreline the IDM corridor (69 m from the ego at x = -60) would start at the
// lane's end vertices (x = -5.5) and miss a car stopped just ahead; the dense discrete path keeps
// the corridor starting at the ego.
TEST_F(SignalisedT, PdmClosedStopsBehindACarStoppedAheadOnALongStraightLane) {
  Scene s = straight_scene(-60.0, 8.0);
  s.objects.push_back(track("stopped", scenarios::ObjectType::kVehicle, 0, kNumSamples - 1, -40.0,
                            -1.6, 0.0, 0.0, 0.0));
  const PreparedScene p = prepare_scene(s, map(), kV1);
  // The plan brakes to IDM's 1 m minimum gap behind the car's rear (x = -42): the front bumper,
  // 4.049 m ahead of the rear axle, ends just short of it. Blind to the car, even the slowest
  // proposal (2.8 m/s) would pass x = -42 within 4 s. (Tracking that stop, NAVSIM's LQR runs
  // about 1.3 m past the plan, so PDM-Closed still touches the car; that is NAVSIM's behaviour.)
  const double front = p.context.pdm_closed_trajectory.back().x + 4.049;
  EXPECT_LT(front, -42.0 - 0.9);
  EXPECT_GT(front, -42.0 - 3.0);
}

TEST_F(SignalisedT, RouteCorrectionSplicesInWhereTheEgoIs) {
  // The logged route starts past the ego: the backward search from JE finds WJ.
  Scene s = straight_scene();
  s.route_roadblock_ids = {"JE"};
  const PreparedScene p = prepare_scene(s, map(), kV1);
  EXPECT_EQ(p.corrected_route, (Strings{"WJ", ":J_0", "JE"}));
  EXPECT_EQ(p.starting_lane, "WJ_0");
  // A gap between two route roadblocks is filled.
  s.route_roadblock_ids = {"WJ", "JE"};
  EXPECT_EQ(prepare_scene(s, map(), kV1).corrected_route, (Strings{"WJ", ":J_0", "JE"}));
  // Roadblock candidates: on WJ, heading east.
  const RoadblockCandidates c =
      current_roadblock_candidates(map(), {-60.0, -1.6, 0.0}, std::vector<std::uint32_t>{});
  EXPECT_EQ(map().roadblocks()[c.best].id, "WJ");
  // Heading west on WJ (wrong way): no lane within 45 degrees, the nearest roadblock anyway.
  const RoadblockCandidates wrong =
      current_roadblock_candidates(map(), {-60.0, -1.6, 3.1}, std::vector<std::uint32_t>{});
  EXPECT_EQ(map().roadblocks()[wrong.best].id, "WJ");
}

TEST_F(SignalisedT, BreadthFirstSearchBothWays) {
  const std::uint32_t js[] = {rb("JS")};
  const RoadblockSearch ahead = search_roadblocks(map(), rb("WJ"), js, 30, true);
  ASSERT_TRUE(ahead.found);
  EXPECT_EQ(ids(ahead.path), (Strings{"WJ", ":J_1", "JS"}));
  const std::uint32_t wj[] = {rb("WJ")};
  const RoadblockSearch back = search_roadblocks(map(), rb("JS"), wj, 30, false);
  ASSERT_TRUE(back.found);
  EXPECT_EQ(ids(back.path), (Strings{"WJ", ":J_1", "JS"}));
  // Too shallow, and unreachable.
  EXPECT_FALSE(search_roadblocks(map(), rb("WJ"), js, 2, true).found);
  const std::uint32_t sj[] = {rb("SJ")};
  EXPECT_FALSE(search_roadblocks(map(), rb("WJ"), sj, 30, true).found);
}

TEST_F(SignalisedT, LoopsAreCutAtARepeatedConnector) {
  const std::vector<std::uint32_t> loop = {rb("WJ"), rb(":J_0"), rb("JE"), rb(":J_0"), rb("JS")};
  EXPECT_EQ(ids(remove_route_loops(map(), loop)), (Strings{"WJ", ":J_0", "JE"}));
  const std::vector<std::uint32_t> plain = {rb("WJ"), rb(":J_0"), rb("JE")};
  EXPECT_EQ(ids(remove_route_loops(map(), plain)), (Strings{"WJ", ":J_0", "JE"}));
}

TEST_F(SignalisedT, DijkstraFollowsTheRouteLanes) {
  const std::uint32_t wj = *map().find_lane("WJ_0");
  const std::uint32_t route[] = {wj, *map().find_lane(":J_1_0"), *map().find_lane("JS_0")};
  const LanePath p = navsim_dijkstra(map(), wj, rb("JS"), route);
  ASSERT_TRUE(p.reached_goal);
  ASSERT_EQ(p.lanes.size(), 3u);
  EXPECT_EQ(map().lanes()[p.lanes[1]].id, ":J_1_0");
  // Without JS_0 allowed the goal is out of reach: the deepest expanded lane ends the path.
  const std::uint32_t partial[] = {wj, *map().find_lane(":J_1_0")};
  const LanePath q = navsim_dijkstra(map(), wj, rb("JS"), partial);
  EXPECT_FALSE(q.reached_goal);
  ASSERT_EQ(q.lanes.size(), 2u);
  EXPECT_EQ(map().lanes()[q.lanes.back()].id, ":J_1_0");
}

// The light of :J_0_0 is red at the 2 Hz frames 0, 0.5 and 1.0 s (samples 15 .. 27).
Scene red_light_scene(double x0) {
  Scene s = straight_scene(x0, 8.0);
  scenarios::TrafficLightTrack straight{":J_0_0", {}};
  scenarios::TrafficLightTrack other{":J_2_0", {}};
  for (int i = 0; i < kNumSamples; ++i) {
    straight.red[static_cast<std::size_t>(i)] = i >= kCurrentSample && i <= kCurrentSample + 12;
    other.red[static_cast<std::size_t>(i)] = true;  // not on the route
  }
  straight.red[kCurrentSample + 3] = false;  // a 10 Hz flicker NAVSIM never sees
  s.traffic_lights = {straight, other};
  return s;
}

TEST_F(SignalisedT, RedLightsHoldTheTwoHertzStatusOnTheLoggedRoute) {
  const PreparedScene v2 = prepare_scene(red_light_scene(-40.0), map(), kV2);
  ASSERT_EQ(v2.context.red_lights.size(), 41u);
  for (int k = 0; k <= 40; ++k) {
    EXPECT_EQ(v2.context.red_lights[static_cast<std::size_t>(k)],
              k < 15 ? Strings{":J_0_0"} : Strings{})
        << k;
  }
  EXPECT_EQ(v2.pdm_closed_inputs.red_light_connector_ids, (Strings{":J_0_0"}));
  ASSERT_EQ(v2.red_light_stops.size(), 1u);
  EXPECT_EQ(v2.red_light_stops[0].x, -5.0);
  // v1 has no red lights in its observation, but PDM-Closed still stops for the one at t0.
  const PreparedScene v1 = prepare_scene(red_light_scene(-40.0), map(), kV1);
  for (const auto& step : v1.context.red_lights) EXPECT_TRUE(step.empty());
  const double front = v1.context.pdm_closed_trajectory.back().x + 4.049;
  EXPECT_LT(front, -5.0);
  EXPECT_GT(v1.context.pdm_closed_trajectory.back().x, -40.0 + 10.0);
}

TEST_F(SignalisedT, EnteringTheConnectorWhileItIsRedFailsTrafficLightCompliance) {
  // The human's front bumper (at -15.95 m at t0, 8 m/s) reaches the connector at x = -5 in step
  // 14, the last red step; starting 5 m further back it arrives when the light is green.
  for (const auto& [x0, tlc] : {std::pair{-20.0, 0.0}, std::pair{-25.0, 1.0}}) {
    const PreparedScene p = prepare_scene(red_light_scene(x0), map(), kV2);
    const SceneScorer scorer(p.context, kV2, p.drivable_map, p.context.pdm_closed_trajectory);
    EXPECT_EQ(scorer.score(p.context.human_trajectory).scorer.traffic_light_compliance, tlc) << x0;
  }
}

TEST_F(SignalisedT, ScenesThatCannotBePreparedNameTheScene) {
  const auto error_of = [&](const Scene& s) -> std::string {
    try {
      prepare_scene(s, map(), kV1);
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  };
  Scene far = straight_scene();
  for (auto& e : far.ego) e.y = 60.0;  // 60 m beside the road
  EXPECT_NE(error_of(far).find("scene 00112233445566ff: the ego is"), std::string::npos)
      << error_of(far);
  EXPECT_NE(error_of(far).find("m from the nearest lane of its route"), std::string::npos);
  Scene unknown = straight_scene();
  unknown.route_roadblock_ids = {"WJ", "nowhere"};
  EXPECT_EQ(error_of(unknown),
            "scene 00112233445566ff: route roadblock 'nowhere' is not on map 'signalised_t'");
  // A connector the map no longer has (dropped at import for having no length) is skipped.
  Scene dropped = straight_scene();
  dropped.route_roadblock_ids = {"WJ", ":J_9", ":J_0", "JE"};
  EXPECT_EQ(prepare_scene(dropped, map(), kV1).corrected_route,
            prepare_scene(straight_scene(), map(), kV1).corrected_route);
  Scene other_map = straight_scene();
  other_map.map_name = "urban_grid";
  EXPECT_EQ(error_of(other_map),
            "scene 00112233445566ff: is on map 'urban_grid', but map 'signalised_t' was given");
  Scene no_route = straight_scene();
  no_route.route_roadblock_ids.clear();
  EXPECT_EQ(error_of(no_route), "scene 00112233445566ff: has no route");
}

TEST_F(SignalisedT, ARecentredSceneFarFromItsRouteStillPlansBackToIt) {
  // 8 m beside the eastbound lane (y = -1.6), parallel to it: a stored scene is refused, a
  // closed-loop view of where a policy drove the ego is prepared from the nearest route lane.
  Scene strayed = straight_scene(-60.0, 8.0);
  for (auto& e : strayed.ego) e.y = -9.6;
  EXPECT_THROW(prepare_scene(strayed, map(), kV1), InputError);
  const PreparedScene p = prepare_recentred_scene(strayed, map(), kV1);
  EXPECT_EQ(p.starting_lane, prepare_scene(straight_scene(-60.0, 8.0), map(), kV1).starting_lane);
  ASSERT_EQ(p.context.pdm_closed_trajectory.size(), 51u);
  // PDM-Closed's proposals are poses along the centreline (or 1 m beside it), so its plan leads
  // back onto the lane; the tracker then closes the 8 m.
  for (const sim::Pose2& pose : p.context.pdm_closed_trajectory) EXPECT_NEAR(pose.y, -1.6, 1.0);
  // Near the route, both preparations are the same.
  const PreparedScene near = prepare_recentred_scene(straight_scene(), map(), kV1);
  const PreparedScene stored = prepare_scene(straight_scene(), map(), kV1);
  ASSERT_EQ(near.context.pdm_closed_trajectory.size(), stored.context.pdm_closed_trajectory.size());
  for (std::size_t i = 0; i < near.context.pdm_closed_trajectory.size(); ++i) {
    EXPECT_EQ(near.context.pdm_closed_trajectory[i].x, stored.context.pdm_closed_trajectory[i].x);
    EXPECT_EQ(near.context.pdm_closed_trajectory[i].y, stored.context.pdm_closed_trajectory[i].y);
  }
  EXPECT_EQ(near.context.centerline.size(), stored.context.centerline.size());
}

TEST_F(SignalisedT, AViewOfTheMapAnswersLikeAnIndexOfItsOwn) {
  Scene s = straight_scene(-20.0, 9.0);
  s.objects.push_back(track("car", scenarios::ObjectType::kVehicle, 0, 65, -5, -1.6, 6, 0, 0));
  for (const auto version : {kV1, kV2}) {
    const PreparedScene p = prepare_scene(s, map(), version);
    const SceneScorer view(p.context, version, p.drivable_map, p.context.pdm_closed_trajectory);
    const SceneScorer own(p.context, version);
    for (const double scale : {0.0, 0.5, 1.0, 1.4}) {
      RelativeTrajectory t = p.context.human_trajectory;
      for (auto& q : t.poses) q.x *= scale;
      const SubScores a = view.score(t).final, b = own.score(t).final;
      EXPECT_EQ(a.score, b.score) << scale;
      EXPECT_EQ(a.ego_progress, b.ego_progress) << scale;
      EXPECT_EQ(a.no_at_fault_collisions, b.no_at_fault_collisions) << scale;
      EXPECT_EQ(a.time_to_collision_within_bound, b.time_to_collision_within_bound) << scale;
    }
  }
}

TEST(PolygonArea, IntersectionAreasOfConvexNonConvexAndHoledPolygons) {
  const auto square = [](double x0, double y0, double x1, double y1) {
    return maps::MapPolygon{
        "s", maps::MapLayer::kLaneConnector, {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}};
  };
  EXPECT_DOUBLE_EQ(intersection_area(square(0, 0, 2, 2), square(1, 1, 3, 3)), 1.0);
  EXPECT_DOUBLE_EQ(intersection_area(square(0, 0, 2, 2), square(2, 0, 3, 3)), 0.0);  // touching
  // An L (3 x 3 minus its upper-right 2 x 2, clockwise) against a square over the notch.
  const maps::MapPolygon l{
      "l", maps::MapLayer::kLaneConnector, {{0, 0}, {0, 3}, {1, 3}, {1, 1}, {3, 1}, {3, 0}}};
  EXPECT_NEAR(intersection_area(l, square(0.5, 0.5, 2.5, 2.5)), 2.0 * 2.0 - 1.5 * 1.5, 1e-12);
  EXPECT_EQ(triangulate_ring(l.ring).size(), 4u);
  maps::MapPolygon holed = square(0, 0, 4, 4);
  holed.holes.push_back({{1, 1}, {1, 3}, {3, 3}, {3, 1}});
  EXPECT_NEAR(intersection_area(holed, square(0, 0, 2, 2)), 3.0, 1e-12);
  EXPECT_NEAR(intersection_area(holed, holed), 12.0, 1e-12);
}

}  // namespace
}  // namespace s2sim::scoring
