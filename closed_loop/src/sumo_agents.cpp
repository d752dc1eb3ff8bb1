#include "s2sim/closed_loop/sumo_agents.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include <s2sim/maps/map.h>
#include <s2sim/scenarios/sumo_conversion.h>
#include <s2sim/sim/input_error.h>

#include "s2sim/closed_loop/episode_view.h"

namespace s2sim::closed_loop {
namespace {

namespace conv = scenarios::sumo_conversion;

// "E3_1" -> ("E3", 1); ":J3_0_0" -> (":J3_0", 0).
std::pair<std::string, int> split_lane_id(const std::string& lane_id) {
  const std::size_t cut = lane_id.rfind('_');
  if (cut == std::string::npos) return {lane_id, 0};
  return {lane_id.substr(0, cut), std::atoi(lane_id.c_str() + cut + 1)};
}

// Where SUMO inserts a vehicle before it is moved to its exact place: on the lane at t0 if that
// is on the route's first edge, else at the start of the route on the lane SUMO picks (a lane
// index of the first edge may be a sidewalk).
scenarios::SumoVehicleInsertion insertion_of(const scenarios::VehicleAtT0& v, const std::string& id,
                                             std::vector<std::string> route) {
  const auto [edge, index] = split_lane_id(v.lane_id);
  const bool on_first = !route.empty() && edge == route.front();
  return {id,
          v.sumo_type,
          std::move(route),
          on_first ? index : -1,
          on_first ? v.lane_position_m : 0.0,
          std::max(0.0, v.speed_mps)};
}

}  // namespace

SumoAgentsConfig sumo_agents_config(const scenarios::LogSpec& log, const maps::Map& map) {
  const scenarios::Demand demand =
      scenarios::generate_demand(map, log.demand, log.seed, log.duration_s);
  SumoAgentsConfig c;
  c.net_file = log.net_file;
  c.routes_xml = demand.routes_xml;
  c.additional_files = demand.additional_files;
  c.closed_lanes = demand.closed_lanes;
  c.walks = demand.walks;
  c.seed = log.seed;
  return c;
}

std::vector<std::string> extended_route(const maps::Map& map, const std::vector<std::string>& route,
                                        double min_length_m) {
  std::vector<std::string> out = route;
  if (out.empty()) return out;
  auto current = map.find_roadblock(out.back());
  double added_m = 0.0;
  // A bound on the edges added, for maps whose roads loop.
  for (int n = 0; current && added_m < min_length_m && n < 64; ++n) {
    const maps::Roadblock& from = map.roadblocks()[*current];
    std::optional<std::uint32_t> next;
    // Through connectors (chains of them at internal junctions) to the next normal roadblocks.
    std::vector<std::uint32_t> frontier(from.successors.begin(), from.successors.end());
    for (std::size_t i = 0; i < frontier.size() && !next && i < 256; ++i) {
      const maps::Roadblock& r = map.roadblocks()[frontier[i]];
      if (r.is_connector) {
        frontier.insert(frontier.end(), r.successors.begin(), r.successors.end());
      } else if (r.to_junction != from.from_junction) {  // no U-turn
        next = frontier[i];
      }
    }
    if (!next) break;
    const maps::Roadblock& to = map.roadblocks()[*next];
    out.push_back(to.id);
    if (!to.lanes.empty()) added_m += map.lanes()[to.lanes.front()].length_m;
    current = next;
  }
  return out;
}

SumoAgents::SumoAgents(const scenarios::Scene& scene, const scenarios::EpisodeLog& log,
                       const maps::Map& map, const SumoAgentsConfig& config)
    : log_(log), t0_step_(scene.t0_us / scenarios::kSampleInterval_us) {
  std::string tmpl = (std::filesystem::temp_directory_path() / "s2sim-agents-XXXXXX").string();
  if (!::mkdtemp(tmpl.data())) throw std::runtime_error("cannot create a temporary directory");
  directory_ = tmpl;
  // SUMO reads the route file as the simulation goes (200 s ahead): it lives as long as the
  // session, and goes with it when the start fails.
  try {
    const std::string routes = directory_ + "/routes.rou.xml";
    {
      std::ofstream out(routes);
      out << config.routes_xml;
      if (!out) throw std::runtime_error(routes + ": cannot write the route file");
    }
    const double t0_s = static_cast<double>(t0_step_) * scenarios::kStepLength_s;
    scenarios::SumoSessionOptions options;
    options.net_file = config.net_file;
    options.route_files = {routes};
    options.additional_files = config.additional_files;
    options.seed = config.seed;
    options.begin_s = t0_s;
    options.end_s = t0_s + log.horizon_s() + 10.0;
    options.lateral_resolution_m = config.lateral_resolution_m;
    options.description = "the log " + scene.log_name + " of scene " + scene.token;
    // Only the log's tracks are recorded (load() drops the rest): reading just those spares
    // SUMO a visit of every lane of the network each step.
    options.reported_actor_ids.emplace();
    for (const scenarios::EpisodeObjectTrack& t : log.objects) {
      if (scenarios::is_agent(t.type)) options.reported_actor_ids->push_back(t.token);
    }
    session_ = std::make_unique<scenarios::SumoSession>(options);
    for (const std::string& lane : config.closed_lanes) session_->close_lane(lane);
    for (const scenarios::PedestrianWalk& walk : config.walks) {
      if (walk.depart_s > t0_s) {
        session_->add_walk(walk.id, walk.from_edge, walk.to_edge, walk.depart_s);
      }
    }

    for (std::size_t i = 0; i < log.objects.size(); ++i) {
      track_of_token_.emplace(log.objects[i].token, static_cast<std::uint32_t>(i));
      if (!scenarios::is_agent(log.objects[i].type)) {
        static_tracks_.push_back(static_cast<std::uint32_t>(i));
      }
    }
    restore(scene);

    const scenarios::VehicleAtT0& ego = scene.ego_at_t0;
    // 1 km past the log's route: further than any policy drives in an episode.
    constexpr double kRouteExtension_m = 1000.0;
    try {
      session_->add_vehicle(insertion_of(
          ego, kSumoEgoId, extended_route(map, ego.remaining_route, kRouteExtension_m)));
    } catch (const InputError& e) {
      throw InputError("scene " + scene.token +
                       ": the ego cannot be injected into SUMO: " + e.what());
    }
    session_->set_speed_mode(kSumoEgoId, scenarios::kSpeedModeNoChecks);
    session_->set_lane_change_mode(kSumoEgoId, scenarios::kLaneChangeModeNone);
    place_ego(ego_state_of_sample(log.ego.at(scenarios::kCurrentSample)));
    session_->read_state_now();
    load();
  } catch (...) {
    session_.reset();
    std::error_code ec;
    std::filesystem::remove_all(directory_, ec);
    throw;
  }
}

SumoAgents::~SumoAgents() {
  session_.reset();
  std::error_code ec;
  std::filesystem::remove_all(directory_, ec);
}

void SumoAgents::restore(const scenarios::Scene& scene) {
  for (const scenarios::VehicleAtT0& v : scene.vehicles_at_t0) {
    if (v.remaining_route.empty()) {
      unrestored_.push_back({v.track_token, "no route left at t0"});
      continue;
    }
    const auto track = track_of_token_.find(v.track_token);
    if (v.lane_id.empty() && !v.parking) {
      // Off the lanes (in a car park) with no stop to park it again: SUMO recorded the stop
      // only once it was already parked.
      if (track != track_of_token_.end()) held_.push_back(track->second);
      unrestored_.push_back(
          {v.track_token, "off the lanes at t0 without a parking stop: held at its t0 pose"});
      continue;
    }
    // Parked (or off the lanes on the way into a car park's lot): inserted at rest at its stop,
    // SUMO parks it again at the first step and holds its place in the car park.
    const bool parked = v.parking && (v.parking->parked_at_t0 || v.lane_id.empty());
    scenarios::SumoVehicleInsertion insertion = insertion_of(v, v.track_token, v.remaining_route);
    if (parked) {
      const auto [edge, index] = split_lane_id(v.parking->lane_id);
      insertion.lane_index = edge == v.remaining_route.front() ? index : -1;
      insertion.lane_position_m = v.parking->end_position_m;
      insertion.speed_mps = 0.0;
    }
    try {
      session_->add_vehicle(insertion);
    } catch (const InputError& e) {
      unrestored_.push_back({v.track_token, e.what()});
      continue;
    }
    try {
      if (v.parking) {
        session_->add_parking_stop(v.track_token, {v.parking->lane_id, v.parking->end_position_m,
                                                   v.parking->parking_area_id});
      }
      if (parked) {
        // SUMO reports it on the lane until it has parked again, and then maybe not at all
        // (off the lanes): the episode keeps it where the log parked it, for good.
        if (track != track_of_token_.end()) held_.push_back(track->second);
        continue;
      }
      session_->move_to_lane(v.track_token, v.lane_id, v.lane_position_m);
      session_->set_previous_speed(v.track_token, std::max(0.0, v.speed_mps));
    } catch (const InputError& e) {
      unrestored_.push_back({v.track_token, e.what()});
      session_->remove_vehicle(v.track_token);
    }
  }
  for (const scenarios::PedestrianAtT0& p : scene.pedestrians_at_t0) {
    if (p.remaining_walk.empty()) {
      unrestored_.push_back({p.track_token, "no walk left at t0"});
      continue;
    }
    // SUMO adds persons on normal edges only: one on a crossing or walking area at t0 starts at
    // the beginning of its next edge.
    const bool on_edge = p.edge_id == p.remaining_walk.front();
    try {
      session_->add_person(p.track_token, p.sumo_type, p.remaining_walk,
                           on_edge ? p.edge_position_m : 0.0, p.speed_mps);
    } catch (const InputError& e) {
      unrestored_.push_back({p.track_token, e.what()});
      continue;
    }
    const auto track = track_of_token_.find(p.track_token);
    if (track != track_of_token_.end()) until_seen_.push_back(track->second);
    if (!on_edge) {
      unrestored_.push_back({p.track_token, "on " + p.edge_id +
                                                " at t0, where SUMO cannot add a person: starts "
                                                "at the beginning of " +
                                                p.remaining_walk.front()});
    }
  }
}

void SumoAgents::place_ego(const sim::EgoState& ego) {
  const sim::Point2 front = conv::front_bumper_from_rear_axle({ego.x, ego.y, ego.heading});
  session_->move_to_xy(kSumoEgoId, front.x, front.y, ego.heading);
  const double speed_mps = std::max(0.0, ego.vx);
  session_->set_speed(kSumoEgoId, speed_mps);
  // Drivers behind react in this step to the speed the ego really had, not the one SUMO would
  // infer from the jump of the last placement.
  session_->set_previous_speed(kSumoEgoId, speed_mps);
}

void SumoAgents::step(const sim::EgoState& ego_now) {
  place_ego(ego_now);
  ++step_;
  session_->step_to(static_cast<double>(t0_step_ + step_) * scenarios::kStepLength_s);
  load();
}

void SumoAgents::load() {
  current_.clear();
  for (const scenarios::SumoActorState& a : session_->actors()) {
    const auto it = track_of_token_.find(a.id);
    // The ego, and SUMO actors the log never saw near the ego (no track to record them in).
    if (it == track_of_token_.end()) continue;
    if (std::find(held_.begin(), held_.end(), it->second) != held_.end()) continue;
    const double heading = conv::heading_from_compass_deg(a.angle_deg);
    const sim::Pose2 centre =
        conv::box_centre_from_front_bumper({a.x, a.y}, heading, log_.objects[it->second].length);
    const sim::Point2 v = conv::global_velocity(a.speed_mps, heading);
    current_.push_back({it->second, centre, v.x, v.y});
  }
  const int sample = std::min(scenarios::kCurrentSample + step_, log_.num_samples() - 1);
  // Persons enter SUMO at the first step: until then they are where the log has them at t0.
  std::erase_if(until_seen_, [&](std::uint32_t t) {
    return std::any_of(current_.begin(), current_.end(),
                       [&](const AgentState& a) { return a.track == t; });
  });
  for (const std::uint32_t t : held_) {
    const scenarios::ObjectSample& s = log_.objects[t].samples[scenarios::kCurrentSample];
    if (s.present) current_.push_back({t, {s.x, s.y, s.heading}, 0.0, 0.0});
  }
  for (const std::uint32_t t : until_seen_) {
    const scenarios::ObjectSample& s = log_.objects[t].samples[scenarios::kCurrentSample];
    if (s.present) current_.push_back({t, {s.x, s.y, s.heading}, 0.0, 0.0});
  }
  for (const std::uint32_t t : static_tracks_) {
    const scenarios::ObjectSample& s = log_.objects[t].samples[static_cast<std::size_t>(sample)];
    if (s.present) current_.push_back({t, {s.x, s.y, s.heading}, 0.0, 0.0});
  }
  std::sort(current_.begin(), current_.end(),
            [](const AgentState& a, const AgentState& b) { return a.track < b.track; });
}

std::unique_ptr<BackgroundAgents> make_sumo_agents(const scenarios::Scene& scene,
                                                   const scenarios::EpisodeLog& log,
                                                   const maps::Map& map,
                                                   const SumoAgentsConfig& config) {
  return std::make_unique<SumoAgents>(scene, log, map, config);
}

}  // namespace s2sim::closed_loop
