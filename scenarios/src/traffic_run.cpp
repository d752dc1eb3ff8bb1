#include "s2sim/scenarios/traffic_run.h"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <stdexcept>
#include <unordered_map>

namespace s2sim::scenarios {
namespace {

// Removes the temporary directory holding the route file, whatever happens.
struct TempDirectory {
  std::string path;
  TempDirectory() {
    std::string tmpl = (std::filesystem::temp_directory_path() / "s2sim-run-XXXXXX").string();
    if (!::mkdtemp(tmpl.data())) throw std::runtime_error("cannot create a temporary directory");
    path = tmpl;
  }
  ~TempDirectory() {
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
  }
};

}  // namespace

RecordedLog run_traffic(const TrafficRunInputs& in) {
  TempDirectory dir;
  const std::string routes = dir.path + "/routes.rou.xml";
  {
    std::ofstream out(routes);
    out << in.routes_xml;
    if (!out) throw std::runtime_error(routes + ": cannot write the route file");
  }
  const int num_steps = static_cast<int>(std::lround(in.duration_s / kStepLength_s));
  SumoSessionOptions options;
  options.net_file = in.net_file;
  options.route_files = {routes};
  options.additional_files = in.additional_files;
  options.seed = in.seed;
  options.end_s = num_steps * kStepLength_s + 1.0;
  options.lateral_resolution_m = in.lateral_resolution_m;
  options.description = "the log " + in.log_name;
  SumoSession sumo(options);

  RecordedLog log;
  log.log_name = in.log_name;
  log.map_name = in.map_name;
  log.sumo_version = sumo_version();
  log.num_steps = num_steps;
  log.static_obstacles = in.static_obstacles;

  for (const std::string& lane : in.closed_lanes) sumo.close_lane(lane);
  for (const PedestrianWalk& walk : in.walks) {
    sumo.add_walk(walk.id, walk.from_edge, walk.to_edge, walk.depart_s);
  }

  std::unordered_map<std::string, std::size_t> actor_index;
  std::unordered_map<std::string, std::int32_t> lane_index;
  const auto intern_lane = [&](const std::string& lane) {
    const auto [it, inserted] =
        lane_index.emplace(lane, static_cast<std::int32_t>(log.lane_names.size()));
    if (inserted) log.lane_names.push_back(lane);
    return it->second;
  };
  const auto actor_for = [&](const std::string& id, ActorKind kind, int step) -> RecordedActor& {
    const auto [it, inserted] = actor_index.emplace(id, log.actors.size());
    if (inserted) {
      RecordedActor a;
      a.id = id;
      a.kind = kind;
      a.first_step = step;
      if (kind == ActorKind::kVehicle) {
        a.sumo_type = sumo.vehicle_type(id);
        a.route = sumo.vehicle_route(id);
        a.parking_stop = sumo.first_parking_stop(id);
      } else {
        a.sumo_type = sumo.person_type(id);
        a.route = sumo.person_edges(id);
      }
      const VehicleTypeSpec* spec = find_vehicle_type(a.sumo_type);
      if (spec) {
        a.object_type = spec->object_type;
        a.length_m = spec->length_m;
        a.width_m = spec->width_m;
        a.height_m = spec->height_m;
      } else {
        const SumoSession::TypeSize size = sumo.type_size(a.sumo_type);
        a.object_type = kind == ActorKind::kPerson ? ObjectType::kPedestrian : ObjectType::kVehicle;
        a.length_m = size.length_m;
        a.width_m = size.width_m;
        a.height_m = size.height_m;
        if (size.vehicle_class == "bicycle") a.object_type = ObjectType::kBicycle;
      }
      log.actors.push_back(std::move(a));
    }
    return log.actors[it->second];
  };
  const auto note_incident = [&](const std::string& id, int step) {
    const auto it = actor_index.find(id);
    if (it != actor_index.end()) log.actors[it->second].incident_steps.push_back(step);
  };

  std::multimap<int, const ScriptedSlowDown*> scripted;
  for (const auto& s : in.slow_downs) {
    scripted.emplace(static_cast<int>(std::lround(s.time_s / kStepLength_s)), &s);
  }

  for (int step = 1; step <= num_steps; ++step) {
    sumo.step_to(step * kStepLength_s);
    if (step == 1) {
      for (const SumoTrafficLightState& tl : sumo.traffic_lights()) {
        log.traffic_lights.push_back({tl.id, {}});
      }
    }
    for (const SumoActorState& state : sumo.actors()) {
      RecordedActor& a =
          actor_for(state.id, state.is_person ? ActorKind::kPerson : ActorKind::kVehicle, step);
      if (a.first_step + static_cast<int>(a.samples.size()) != step) {
        // Reappeared after an absence (a teleport or a person between stages): keep one
        // contiguous track by holding the last sample.
        while (a.first_step + static_cast<int>(a.samples.size()) < step) {
          a.samples.push_back(a.samples.back());
        }
      }
      ActorSample s;
      s.x = state.x;
      s.y = state.y;
      s.angle_deg = state.angle_deg;
      s.speed_mps = state.speed_mps;
      s.acceleration_mps2 = state.acceleration_mps2;
      s.lane = intern_lane(state.lane_id);
      s.lane_position_m = state.lane_position_m;
      s.route_index = state.route_index;
      s.parked = (state.stop_state & 3) == 3;  // stopped + parking
      a.samples.push_back(s);
    }
    const auto& lights = sumo.traffic_lights();
    for (std::size_t i = 0; i < lights.size(); ++i) {
      log.traffic_lights[i].states.push_back(lights[i].state);
    }
    for (const std::string& id : sumo.starting_teleports()) note_incident(id, step);
    for (const SumoCollision& c : sumo.collisions()) {
      note_incident(c.collider, step);
      note_incident(c.victim, step);
    }
    const auto [first, last] = scripted.equal_range(step);
    for (auto it = first; it != last; ++it) {
      sumo.slow_down(it->second->vehicle_id, it->second->speed_mps, it->second->duration_s);
    }
  }
  return log;
}

}  // namespace s2sim::scenarios
