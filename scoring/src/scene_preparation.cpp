#include "s2sim/scoring/scene_preparation.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <span>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <unordered_set>

#include <s2sim/maps/lane_graph.h>

#include "s2sim/scoring/pdm_centerline.h"
#include "s2sim/scoring/route_correction.h"
#include "s2sim/scoring/scene_detections.h"
#include "s2sim/sim/input_error.h"

namespace s2sim::scoring {
namespace {

using scenarios::kCurrentSample;
using scenarios::kFrameStride;

constexpr double kMapRadius_m = 100.0;  // NAVSIM's map_radius: a 200 m square
constexpr int kNumCaseFrames = 51;
constexpr int kNumRedLightSteps = 41;
constexpr int kRedLightFrames = 9;  // v2: 2 Hz statuses at 0 .. 4 s, held for 0.5 s each

[[noreturn]] void fail(const scenarios::Scene& scene, const std::string& what) {
  throw InputError("scene " + scene.token + ": " + what);
}

sim::EgoState ego_state(const scenarios::EgoSample& e) {
  sim::EgoState s;
  s.x = e.x;
  s.y = e.y;
  s.heading = e.heading;
  s.vx = e.vx;
  s.vy = e.vy;
  s.ax = e.ax;
  s.ay = e.ay;
  return s;
}

// PDMDrivableMap.from_simulation: the roadblocks, roadblock connectors, intersections and car
// parks whose area meets the 200 m square around the ego centre; the polygons are the
// roadblocks', the lanes of those roadblocks, the lane connectors of those roadblock connectors,
// the intersections' and the car parks' (roadblock connectors themselves are not drivable).
// Returns indices into map.polygons().
std::vector<std::uint32_t> drivable_polygons(const maps::Map& map, const sim::Point2& center) {
  using maps::MapLayer;
  std::vector<std::uint32_t> hits;
  const maps::LayerMask layers =
      maps::layer_bit(MapLayer::kRoadblock) | maps::layer_bit(MapLayer::kRoadblockConnector) |
      maps::layer_bit(MapLayer::kIntersection) | maps::layer_bit(MapLayer::kCarparkArea);
  map.polygon_index().polygons_intersecting_box({center.x - kMapRadius_m, center.y - kMapRadius_m},
                                                {center.x + kMapRadius_m, center.y + kMapRadius_m},
                                                layers, hits);
  std::vector<std::uint32_t> roadblocks, connectors, intersections, carparks;
  std::vector<std::uint8_t> seen_roadblock(map.roadblocks().size(), 0);
  std::vector<std::uint8_t> seen_intersection(map.intersections().size(), 0);
  std::vector<std::uint8_t> seen_carpark(map.carparks().size(), 0);
  for (const std::uint32_t h : hits) {
    const maps::MapObjectRef ref = map.owner(h);
    switch (ref.layer) {
      case MapLayer::kRoadblock:
      case MapLayer::kRoadblockConnector:
        if (!seen_roadblock[ref.index]++) {
          (ref.layer == MapLayer::kRoadblock ? roadblocks : connectors).push_back(ref.index);
        }
        break;
      case MapLayer::kIntersection:
        if (!seen_intersection[ref.index]++) intersections.push_back(ref.index);
        break;
      case MapLayer::kCarparkArea:
        if (!seen_carpark[ref.index]++) carparks.push_back(ref.index);
        break;
      default:
        break;
    }
  }
  std::vector<std::uint32_t> out;
  const auto add = [&](const std::vector<std::uint32_t>& polygons) {
    out.insert(out.end(), polygons.begin(), polygons.end());
  };
  for (const std::uint32_t r : roadblocks) add(map.roadblocks()[r].polygons);
  for (const auto* group : {&roadblocks, &connectors}) {
    for (const std::uint32_t r : *group) {
      for (const std::uint32_t lane : map.roadblocks()[r].lanes) add(map.lanes()[lane].polygons);
    }
  }
  for (const std::uint32_t i : intersections) add(map.intersections()[i].polygons);
  for (const std::uint32_t c : carparks) add(map.carparks()[c].polygons);
  return out;
}

// Whether the scene's light for `connector` is red at `sample` (no light: not red).
using RedAt = std::unordered_map<std::string, const scenarios::TrafficLightTrack*>;

bool red_at(const RedAt& lights, const std::string& connector, int sample) {
  const auto it = lights.find(connector);
  return it != lights.end() && it->second->red[static_cast<std::size_t>(sample)];
}

// prepare_scene, planning PDM-Closed unless `known_pdm_closed` holds its trajectory; a starting
// lane farther than `max_starting_lane_distance_m` from the ego fails the scene.
PreparedScene prepare(const scenarios::Scene& scene, const maps::Map& map, ScorerVersion version,
                      std::span<const sim::Pose2> known_pdm_closed,
                      double max_starting_lane_distance_m) {
  if (scene.map_name != map.name()) {
    fail(scene, "is on map '" + scene.map_name + "', but map '" + map.name() + "' was given");
  }
  PreparedScene out;
  ScoringContext& c = out.context;
  c.token = scene.token;
  c.timestamp_us = scene.t0_us;
  c.ego = ego_state(scene.ego[kCurrentSample]);
  for (int f = 0; f < scenarios::kNumHistoryFrames; ++f) {
    const int sample = kCurrentSample - (scenarios::kNumHistoryFrames - 1 - f) * kFrameStride;
    c.ego_history.push_back({scenarios::sample_timestamp_us(scene, sample),
                             ego_state(scene.ego[static_cast<std::size_t>(sample)])});
  }
  const sim::Pose2 rear_axle{c.ego.x, c.ego.y, c.ego.heading};
  const sim::EgoFootprint footprint = sim::ego_footprint(rear_axle, sim::pacifica_parameters());

  // The route as the scene logs it (NAVSIM's route dict: repeats dropped), then corrected.
  if (scene.route_roadblock_ids.empty()) fail(scene, "has no route");
  std::vector<std::uint32_t> route;
  for (const std::string& id : scene.route_roadblock_ids) {
    const auto r = map.find_roadblock(id);
    // The import drops SUMO internal edges without length (docs/maps.md); scenes mined before
    // list them between two roadblocks that now meet directly.
    if (!r && id.starts_with(':')) continue;
    if (!r) fail(scene, "route roadblock '" + id + "' is not on map '" + map.name() + "'");
    route.push_back(*r);
  }
  route = unique_in_order(route);
  const std::vector<std::uint32_t> corrected =
      unique_in_order(correct_route(map, rear_axle, route));
  for (const std::uint32_t r : corrected) out.corrected_route.push_back(map.roadblocks()[r].id);
  const std::vector<std::uint32_t> route_lanes = maps::lanes_of_roadblocks(map, corrected);
  for (const std::uint32_t lane : route_lanes) c.route_lane_ids.push_back(map.lanes()[lane].id);

  RedAt lights;
  for (const scenarios::TrafficLightTrack& t : scene.traffic_lights) {
    lights.emplace(t.lane_connector_id, &t);
  }
  // Red-light obstacles, v2 scoring: connectors of the logged (uncorrected) route, red at the
  // 2 Hz frame of each step. PDM-Closed: connectors of the corrected route, red at t0.
  const std::vector<std::uint32_t> logged_route_lanes = maps::lanes_of_roadblocks(map, route);
  if (version == ScorerVersion::kNavsimV2) {
    c.red_lights.assign(kNumRedLightSteps, {});
    for (int f = 0; f < kRedLightFrames; ++f) {
      std::vector<std::string> red;
      for (const scenarios::TrafficLightTrack& t : scene.traffic_lights) {
        const auto lane = map.find_lane(t.lane_connector_id);
        if (!lane || !map.lanes()[*lane].is_connector) continue;
        if (std::find(logged_route_lanes.begin(), logged_route_lanes.end(), *lane) ==
            logged_route_lanes.end())
          continue;
        if (t.red[static_cast<std::size_t>(kCurrentSample + f * kFrameStride)]) {
          red.push_back(t.lane_connector_id);
        }
      }
      for (int k = f * kFrameStride; k < std::min((f + 1) * kFrameStride, kNumRedLightSteps); ++k) {
        c.red_lights[static_cast<std::size_t>(k)] = red;
      }
    }
  }
  std::vector<std::string> planner_red_lights;
  for (const scenarios::TrafficLightTrack& t : scene.traffic_lights) {
    const auto lane = map.find_lane(t.lane_connector_id);
    if (!lane || !map.lanes()[*lane].is_connector || !t.red[kCurrentSample]) continue;
    if (std::find(route_lanes.begin(), route_lanes.end(), *lane) == route_lanes.end()) continue;
    planner_red_lights.push_back(t.lane_connector_id);
  }

  // The drivable map around the ego centre; red connectors beyond it are added (NAVSIM takes
  // their polygons from the route, not from the map).
  std::vector<std::uint32_t> polygons = drivable_polygons(map, footprint.center);
  {
    std::unordered_set<std::string> present;
    for (const std::uint32_t p : polygons) {
      if (map.polygons()[p].layer == maps::MapLayer::kLaneConnector)
        present.insert(map.polygons()[p].id);
    }
    std::vector<std::string> red_ids = planner_red_lights;
    for (const auto& step : c.red_lights) red_ids.insert(red_ids.end(), step.begin(), step.end());
    for (const std::string& id : red_ids) {
      if (!present.insert(id).second) continue;
      const auto& parts = map.lanes()[*map.find_lane(id)].polygons;
      polygons.insert(polygons.end(), parts.begin(), parts.end());
    }
  }
  c.map_polygons.reserve(polygons.size());
  for (const std::uint32_t p : polygons) c.map_polygons.push_back(map.polygons()[p]);
  auto drivable = std::make_shared<DrivableMap>(map, std::move(polygons), c.route_lane_ids);

  // PDM-Closed's starting lane and centreline.
  const std::optional<StartingLane> start = starting_lane(map, *drivable, c.ego, route_lanes);
  if (!start) fail(scene, "its route has no lanes on map '" + map.name() + "'");
  if (start->footprint_distance_m > max_starting_lane_distance_m) {
    fail(scene, "the ego is " + std::to_string(start->footprint_distance_m) +
                    " m from the nearest lane of its route (more than " +
                    std::to_string(max_starting_lane_distance_m) + " m)");
  }
  const maps::Lane& start_lane = map.lanes()[start->lane];
  out.starting_lane = start_lane.id;
  const DiscreteCenterline centerline =
      discrete_centerline(map, start->lane, corrected, route_lanes);
  if (centerline.poses.size() < 2) fail(scene, "its centreline has fewer than 2 points");
  for (std::size_t i = 0; i < centerline.poses.size(); ++i) {
    const sim::Pose2& p = centerline.poses[i];
    c.centerline.push_back({p.x, p.y});
    out.centerline_speed_limits_mps.push_back(
        map.lanes()[centerline.lane_of_pose[i]].speed_limit_mps);
  }
  for (std::size_t i = 0; i < centerline.poses.size(); ++i) {
    const maps::Lane& lane = map.lanes()[centerline.lane_of_pose[i]];
    const bool entering = i == 0 || centerline.lane_of_pose[i - 1] != centerline.lane_of_pose[i];
    if (entering && lane.is_connector && red_at(lights, lane.id, kCurrentSample)) {
      out.red_light_stops.push_back({centerline.poses[i].x, centerline.poses[i].y});
    }
  }

  // The GT observation and the human's future.
  c.objects = interpolate_gt_detections(scene, version);
  c.objects.resize(kNumCaseFrames);  // v2 reads 41 frames; the case format holds 51
  if (c.red_lights.empty()) c.red_lights.assign(kNumRedLightSteps, {});
  const auto human = scenarios::human_future(scene);
  c.human_trajectory.interval_s = 0.5;
  c.human_trajectory.poses.assign(human.begin(), human.end());

  // PDM-Closed.
  PdmClosedInputs& in = out.pdm_closed_inputs;
  in.ego = c.ego;
  in.centerline = centerline.poses;
  if (start_lane.speed_limit_mps > 0.0) in.speed_limit_mps = start_lane.speed_limit_mps;
  in.objects = current_detections(scene);
  in.red_light_connector_ids = planner_red_lights;
  in.map = drivable;
  in.version = version;
  if (known_pdm_closed.empty()) {
    out.pdm_closed = plan_pdm_closed(in);
  } else {
    out.pdm_closed.trajectory.assign(known_pdm_closed.begin(), known_pdm_closed.end());
  }
  c.pdm_closed_trajectory = out.pdm_closed.trajectory;
  out.drivable_map = std::move(drivable);
  return out;
}

}  // namespace

PreparedScene prepare_scene(const scenarios::Scene& scene, const maps::Map& map,
                            ScorerVersion version) {
  return prepare(scene, map, version, {}, kMaxStartingLaneDistance_m);
}

PreparedScene prepare_recentred_scene(const scenarios::Scene& scene, const maps::Map& map,
                                      ScorerVersion version) {
  return prepare(scene, map, version, {}, std::numeric_limits<double>::infinity());
}

PreparedScene prepare_scene(const scenarios::Scene& scene, const maps::Map& map,
                            ScorerVersion version,
                            std::span<const sim::Pose2> known_pdm_closed_trajectory) {
  if (known_pdm_closed_trajectory.empty()) {
    throw std::invalid_argument("prepare_scene: the known PDM-Closed trajectory is empty");
  }
  return prepare(scene, map, version, known_pdm_closed_trajectory, kMaxStartingLaneDistance_m);
}

}  // namespace s2sim::scoring
