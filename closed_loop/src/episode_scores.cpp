#include "s2sim/closed_loop/episode_scores.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>
#include <unordered_set>

#include <s2sim/maps/centreline.h>
#include <s2sim/maps/map.h>
#include <s2sim/policy/builtin_policies.h>
#include <s2sim/scoring/centerline.h>
#include <s2sim/scoring/collisions.h>
#include <s2sim/scoring/comfort.h>
#include <s2sim/scoring/drivable_map.h>
#include <s2sim/scoring/driving_direction.h>
#include <s2sim/scoring/ego_area.h>
#include <s2sim/scoring/occupancy.h>
#include <s2sim/scoring/progress.h>
#include <s2sim/scoring/time_to_collision.h>

namespace s2sim::closed_loop {
namespace {

using maps::MapLayer;
using scoring::CollisionType;
using scoring::ObjectType;

constexpr double kStepS = 0.1;
constexpr int kTtcLookaheadSteps = 9;  // TTC's largest projection, 0.9 s
// NAVSIM's drivable map is a 200 m square around the ego at t0; an episode needs one around
// every state it visits.
constexpr double kMapMarginM = 100.0;
constexpr double kProgressWeight = 5.0, kTtcWeight = 5.0, kSpeedWeight = 4.0, kComfortWeight = 2.0;

std::shared_ptr<const scoring::DrivableMap> episode_map(const maps::Map& map,
                                                        std::span<const sim::EgoState> ego,
                                                        std::span<const std::string> route_lanes) {
  double min_x = ego[0].x, min_y = ego[0].y, max_x = ego[0].x, max_y = ego[0].y;
  for (const sim::EgoState& s : ego) {
    min_x = std::min(min_x, s.x);
    min_y = std::min(min_y, s.y);
    max_x = std::max(max_x, s.x);
    max_y = std::max(max_y, s.y);
  }
  const maps::LayerMask layers =
      maps::layer_bit(MapLayer::kRoadblock) | maps::layer_bit(MapLayer::kLane) |
      maps::layer_bit(MapLayer::kLaneConnector) | maps::layer_bit(MapLayer::kIntersection) |
      maps::layer_bit(MapLayer::kCarparkArea);
  std::vector<std::uint32_t> hits;
  map.polygon_index().polygons_intersecting_box({min_x - kMapMarginM, min_y - kMapMarginM},
                                                {max_x + kMapMarginM, max_y + kMapMarginM}, layers,
                                                hits);
  std::sort(hits.begin(), hits.end());
  hits.erase(std::unique(hits.begin(), hits.end()), hits.end());
  return std::make_shared<scoring::DrivableMap>(map, std::move(hits), route_lanes);
}

// The agents of every step as NAVSIM's occupancy maps; track attributes from each object's first
// appearance in the episode (NAVSIM's unique_objects).
scoring::Observation episode_observation(const Episode& episode) {
  std::vector<scoring::TrackAttributes> tracks;
  std::vector<std::int32_t> id_of(episode.agent_tracks.size(), -1);
  std::vector<std::vector<scoring::ObjectPolygon>> frames(episode.agents.size());
  for (std::size_t k = 0; k < episode.agents.size(); ++k) {
    for (const AgentState& a : episode.agents[k]) {
      const AgentTrack& t = episode.agent_tracks[a.track];
      if (id_of[a.track] < 0) {
        id_of[a.track] = static_cast<std::int32_t>(tracks.size());
        tracks.push_back(
            scoring::make_track(t.token, t.type, a.center_global.heading, a.vx_mps, a.vy_mps));
      }
      frames[k].push_back(scoring::make_object_polygon(static_cast<std::uint32_t>(id_of[a.track]),
                                                       a.center_global, t.length_m, t.width_m));
    }
  }
  scoring::Observation obs;
  obs.occupancy = std::make_shared<scoring::OccupancyMaps>(
      std::move(tracks), std::move(frames), scoring::Point2{episode.ego[0].x, episode.ego[0].y});
  obs.frame_of_step.resize(episode.agents.size());
  for (std::size_t k = 0; k < episode.agents.size(); ++k)
    obs.frame_of_step[k] = static_cast<int>(k);
  return obs;
}

double distance_to_ring(std::span<const sim::Point2> ring, const sim::Point2& p) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < ring.size(); ++i) {
    best = std::min(best, maps::point_to_segment_distance(p, ring[i], ring[(i + 1) % ring.size()]));
  }
  return best;
}

// nuPlan's drivable-area compliance at one state: every corner off the drivable area must lie
// within 0.3 m of it.
bool corners_within_tolerance(const scoring::DrivableMap& map, const sim::EgoFootprint& footprint,
                              std::uint8_t off_road_corners, std::vector<std::uint32_t>& scratch) {
  const maps::LayerMask drivable = maps::layer_bit(MapLayer::kRoadblock) |
                                   maps::layer_bit(MapLayer::kIntersection) |
                                   maps::layer_bit(MapLayer::kCarparkArea);
  const double tol = kNuplanDrivableAreaToleranceM;
  for (int c = 0; c < 4; ++c) {
    if (!(off_road_corners & (1u << c))) continue;
    const sim::Point2& p = footprint.corners[static_cast<std::size_t>(c)];
    scratch.clear();
    map.polygons_intersecting_box({p.x - tol, p.y - tol}, {p.x + tol, p.y + tol}, drivable,
                                  scratch);
    const bool near = std::any_of(scratch.begin(), scratch.end(), [&](std::uint32_t i) {
      return distance_to_ring(map.polygon(i).ring, p) <= tol;
    });
    if (!near) return false;
  }
  return true;
}

// Highest speed limit of the lanes holding the point (0: none known).
double speed_limit_at(const maps::Map& map, const sim::Point2& p) {
  double limit = 0.0;
  for (const std::uint32_t l : map.lanes_containing(p)) {
    limit = std::max(limit, map.lanes()[l].speed_limit_mps);
  }
  return limit;
}

bool is_vru(ObjectType type) {
  return type == ObjectType::kPedestrian || type == ObjectType::kBicycle;
}

// The expert's driven path over the episode (rear axle, repeated points dropped).
std::vector<sim::Point2> expert_path(const scenarios::EpisodeLog& log, int num_steps) {
  std::vector<sim::Point2> path;
  for (int k = 0; k <= num_steps; ++k) {
    const scenarios::EgoSample& e =
        log.ego[static_cast<std::size_t>(scenarios::kCurrentSample + k)];
    if (path.empty() || path.back().x != e.x || path.back().y != e.y) path.push_back({e.x, e.y});
  }
  return path;
}

}  // namespace

double nuplan_score(const NuplanScore& s) {
  const double product = s.no_ego_at_fault_collisions * s.drivable_area_compliance *
                         s.driving_direction_compliance * s.ego_is_making_progress;
  const double weighted =
      (kProgressWeight * s.ego_progress_along_expert_route +
       kTtcWeight * s.time_to_collision_within_bound + kSpeedWeight * s.speed_limit_compliance +
       kComfortWeight * s.ego_is_comfortable) /
      (kProgressWeight + kTtcWeight + kSpeedWeight + kComfortWeight);
  return product * weighted;
}

scoring::SubScores closed_loop_pdms(const scoring::ProposalMetrics& agent,
                                    const scoring::ProposalMetrics* reference) {
  const auto v1 = scoring::ScorerVersion::kNavsimV1;
  if (!reference) {
    const std::array<scoring::ProposalMetrics, 1> alone = {agent};
    return scoring::sub_scores(v1, agent, scoring::normalised_progress(v1, alone)[0]);
  }
  const std::array<scoring::ProposalMetrics, 2> pair = {*reference, agent};
  return scoring::sub_scores(v1, agent, scoring::normalised_progress(v1, pair)[1]);
}

scoring::ProposalMetrics pdm_closed_reference(const EpisodeWorld& world, BackgroundAgents& agents,
                                              const EpisodeSettings& settings,
                                              const EpisodeScoringInputs& inputs) {
  policy::PolicyConfig config = policy::PolicyConfig::parse({}, "pdm_closed");
  const auto pdm_closed = policy::make_builtin_policy("pdm_closed", config);
  const Episode episode = run_episode(world, *pdm_closed, agents, settings);
  return score_episode(episode, inputs).pdms_metrics;
}

EpisodeScores score_episode(const Episode& episode, const EpisodeScoringInputs& inputs) {
  if (!inputs.map || !inputs.log || !inputs.prepared) {
    throw std::invalid_argument("score_episode: map, log and prepared scene are required");
  }
  if (episode.ego.size() < 4 || episode.agents.size() != episode.ego.size()) {
    throw std::invalid_argument("score_episode: an episode needs >= 3 steps and agents per step");
  }
  const maps::Map& map = *inputs.map;
  const std::span<const sim::EgoState> states = episode.ego;
  const int n = episode.num_steps();
  const auto drivable = episode_map(map, states, inputs.prepared->context.route_lane_ids);
  const scoring::Centerline centerline(inputs.prepared->context.centerline);
  const scoring::Observation observation = episode_observation(episode);

  std::vector<sim::EgoFootprint> footprints(states.size());
  std::vector<scoring::EgoArea> areas(states.size());
  const sim::VehicleParameters vehicle = sim::pacifica_parameters();
  for (std::size_t k = 0; k < states.size(); ++k) {
    footprints[k] = sim::ego_footprint({states[k].x, states[k].y, states[k].heading}, vehicle);
  }
  scoring::ego_areas(*drivable, footprints, areas);
  const scoring::ProposalGeometry geometry{states, footprints, areas};

  EpisodeScores out;
  scoring::ProposalMetrics& m = out.pdms_metrics;
  m.no_at_fault_collisions = scoring::no_at_fault_collisions(observation, geometry).score;
  for (const scoring::EgoArea& a : areas) {
    if (a.non_drivable) m.drivable_area_compliance = 0.0;
  }
  m.progress_raw_m = scoring::raw_progress(centerline, footprints);
  const scoring::DrivingDirectionResult ddc =
      scoring::driving_direction_compliance(*drivable, geometry, false);
  m.driving_direction_compliance = ddc.score;
  const scoring::TtcResult ttc =
      scoring::time_to_collision(observation, *drivable, geometry, n - kTtcLookaheadSteps);
  m.time_to_collision_within_bound = ttc.score;
  const bool comfortable = scoring::all_comfortable(scoring::comfort_navsim_v2(states, kStepS));
  m.comfort = comfortable ? 1.0 : 0.0;

  // nuPlan's metrics, with the infraction timeline.
  NuplanScore& nu = out.nuplan;
  const scoring::OccupancyMaps& occupancy = *observation.occupancy;
  std::vector<std::uint8_t> touching(occupancy.num_tracks(), 0), touching_now;
  int at_fault_vru = 0, at_fault_vehicle = 0, at_fault_object = 0;
  std::vector<std::uint32_t> hits, scratch;
  bool dac_violated = false, was_off_road = false, was_oncoming = false, was_speeding = false;
  double overspeed_integral = 0.0;
  const auto record = [&](int k, InfractionKind kind, std::string token) {
    out.infractions.push_back({k * kStepS, kind, std::move(token), states[k].x, states[k].y});
  };
  for (int k = 0; k <= n; ++k) {
    const auto ku = static_cast<std::size_t>(k);
    touching_now.assign(occupancy.num_tracks(), 0);
    hits.clear();
    occupancy.intersecting(k, footprints[ku].corners, hits);
    for (const std::uint32_t i : hits) {
      const scoring::ObjectPolygon& object = occupancy.objects(k)[i];
      touching_now[object.track] = 1;
      if (touching[object.track]) continue;  // a collision lasting several steps counts once
      const AgentState& agent = episode.agents[ku][i];
      const AgentTrack& track = episode.agent_tracks[agent.track];
      const scoring::TrackAttributes now = scoring::make_track(
          track.token, track.type, agent.center_global.heading, agent.vx_mps, agent.vy_mps);
      const CollisionType type =
          scoring::classify_collision(states[ku], footprints[ku], now, object);
      const bool at_fault = type == CollisionType::kActiveFront ||
                            type == CollisionType::kStoppedTrack ||
                            (type == CollisionType::kActiveLateral &&
                             (areas[ku].multiple_lanes || areas[ku].non_drivable));
      if (at_fault) {
        if (is_vru(track.type)) {
          ++at_fault_vru;
        } else if (scoring::is_agent(track.type)) {
          ++at_fault_vehicle;
        } else {
          ++at_fault_object;
        }
      }
      record(k, at_fault ? InfractionKind::kAtFaultCollision : InfractionKind::kCollision,
             track.token);
    }
    touching.swap(touching_now);
    if (areas[ku].non_drivable && !was_off_road) record(k, InfractionKind::kOffDrivableArea, "");
    was_off_road = areas[ku].non_drivable;
    if (areas[ku].non_drivable &&
        !corners_within_tolerance(*drivable, footprints[ku], areas[ku].off_road_corners, scratch)) {
      dac_violated = true;
    }
    if (areas[ku].oncoming && !was_oncoming) record(k, InfractionKind::kAgainstTraffic, "");
    was_oncoming = areas[ku].oncoming;
    const double limit = speed_limit_at(map, footprints[ku].center);
    const double over = limit > 0.0 ? std::hypot(states[ku].vx, states[ku].vy) - limit : 0.0;
    if (over > 0.0) {
      if (!was_speeding) record(k, InfractionKind::kSpeeding, "");
      if (k < n) overspeed_integral += over * kStepS;
    }
    was_speeding = over > 0.0;
  }
  nu.no_ego_at_fault_collisions = (at_fault_vru > 0 || at_fault_vehicle > 0 || at_fault_object > 1)
                                      ? 0.0
                                      : (at_fault_object == 1 ? 0.5 : 1.0);
  nu.drivable_area_compliance = dac_violated ? 0.0 : 1.0;
  nu.driving_direction_compliance = ddc.score;
  nu.time_to_collision_within_bound = ttc.score;
  nu.ego_is_comfortable = m.comfort;
  const double duration = n * kStepS;
  nu.speed_limit_compliance =
      std::max(0.0, 1.0 - overspeed_integral / (kNuplanOverspeedNormMps * duration));

  // Progress along the expert's driven path, the ratio floored at 2 m on both sides.
  const std::vector<sim::Point2> expert = expert_path(*inputs.log, n);
  if (expert.size() >= 2) {
    const scoring::Centerline route(expert);
    const sim::EgoState& last = states.back();
    nu.expert_progress_m = route.length();
    nu.ego_progress_m =
        route.project({last.x, last.y}) - route.project({states.front().x, states.front().y});
  }
  const double floor = kNuplanProgressFloorM;
  nu.ego_progress_along_expert_route =
      nu.ego_progress_m < -floor ? 0.0
                                 : std::min(1.0, std::max(nu.ego_progress_m, floor) /
                                                     std::max(nu.expert_progress_m, floor));
  nu.ego_is_making_progress =
      nu.ego_progress_along_expert_route >= kNuplanMakingProgressRatio ? 1.0 : 0.0;
  nu.score = nuplan_score(nu);
  return out;
}

}  // namespace s2sim::closed_loop
