#include "s2sim/scenarios/traffic_run.h"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <unordered_map>

#include <libsumo/libsumo.h>

#include <s2sim/sim/input_error.h>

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

// Closes the libsumo simulation on every exit path so that the process can load another.
struct LoadedSimulation {
  ~LoadedSimulation() {
    try {
      if (libsumo::Simulation::isLoaded()) libsumo::Simulation::close();
    } catch (...) {
    }
  }
};

double as_double(const libsumo::TraCIResults& r, int var) {
  const auto it = r.find(var);
  if (it == r.end()) return 0.0;
  return static_cast<const libsumo::TraCIDouble*>(it->second.get())->value;
}

int as_int(const libsumo::TraCIResults& r, int var) {
  const auto it = r.find(var);
  if (it == r.end()) return 0;
  return static_cast<const libsumo::TraCIInt*>(it->second.get())->value;
}

const std::string& as_string(const libsumo::TraCIResults& r, int var) {
  static const std::string empty;
  const auto it = r.find(var);
  if (it == r.end()) return empty;
  return static_cast<const libsumo::TraCIString*>(it->second.get())->value;
}

libsumo::TraCIPosition as_position(const libsumo::TraCIResults& r) {
  const auto it = r.find(libsumo::VAR_POSITION);
  if (it == r.end()) return {};
  return *static_cast<const libsumo::TraCIPosition*>(it->second.get());
}

std::string format_time(double t) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.1f", t);
  return buffer;
}

std::string format_number(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.3f", v);
  return buffer;
}

}  // namespace

std::string sumo_version() {
  return libsumo::Simulation::getVersion().second;
}

RecordedLog run_traffic(const TrafficRunInputs& in) {
  if (libsumo::Simulation::isLoaded()) {
    throw std::logic_error("run_traffic: a SUMO simulation is already running in this process");
  }
  TempDirectory dir;
  const std::string routes = dir.path + "/routes.rou.xml";
  {
    std::ofstream out(routes);
    out << in.routes_xml;
    if (!out) throw std::runtime_error(routes + ": cannot write the route file");
  }
  const int num_steps = static_cast<int>(std::lround(in.duration_s / kStepLength_s));
  std::vector<std::string> args = {"-n",
                                   in.net_file,
                                   "-r",
                                   routes,
                                   "--step-length",
                                   "0.1",
                                   "--begin",
                                   "0",
                                   "--end",
                                   format_time(num_steps * kStepLength_s + 1.0),
                                   "--seed",
                                   std::to_string(in.seed % 2147483647u),
                                   "--no-step-log",
                                   "true",
                                   "--no-warnings",
                                   "true",
                                   "--duration-log.disable",
                                   "true",
                                   "--ignore-route-errors",
                                   "true",
                                   "--collision.action",
                                   "warn",
                                   "--collision.check-junctions",
                                   "true",
                                   "--time-to-teleport",
                                   "90",
                                   "--max-depart-delay",
                                   "20",
                                   "--xml-validation",
                                   "never",
                                   "--pedestrian.model",
                                   "striping",
                                   "--threads",
                                   "1",
                                   "--error-log",
                                   dir.path + "/sumo-errors.log"};
  if (in.lateral_resolution_m > 0.0) {
    args.insert(args.end(), {"--lateral-resolution", format_number(in.lateral_resolution_m)});
  }
  if (!in.additional_files.empty()) {
    std::string list;
    for (const std::string& f : in.additional_files) list += (list.empty() ? "" : ",") + f;
    args.insert(args.end(), {"-a", list});
  }

  LoadedSimulation guard;
  try {
    libsumo::Simulation::load(args);
  } catch (const std::exception& e) {
    std::string detail = e.what();
    std::ifstream errors(dir.path + "/sumo-errors.log");
    std::string line;
    while (std::getline(errors, line)) {
      if (line.rfind("Error:", 0) == 0) {
        detail = line;
        break;
      }
    }
    throw InputError(in.net_file + ": SUMO cannot load the log " + in.log_name + ": " + detail);
  }

  RecordedLog log;
  log.log_name = in.log_name;
  log.map_name = in.map_name;
  log.sumo_version = sumo_version();
  log.num_steps = num_steps;
  log.static_obstacles = in.static_obstacles;

  for (const std::string& lane : in.closed_lanes) {
    libsumo::Lane::setDisallowed(lane, {"all"});
  }
  for (const PedestrianWalk& walk : in.walks) {
    std::vector<libsumo::TraCIStage> stages;
    try {
      stages = libsumo::Simulation::findIntermodalRoute(
          walk.from_edge, walk.to_edge, "", walk.depart_s, 0, -1.0, -1.0, 0.0,
          libsumo::INVALID_DOUBLE_VALUE, 0.0, "pedestrian");
    } catch (const libsumo::TraCIException&) {
      continue;  // an edge pedestrians may not use
    }
    if (stages.size() != 1 || stages[0].edges.empty()) continue;
    libsumo::Person::add(walk.id, walk.from_edge, stages[0].departPos, walk.depart_s, "pedestrian");
    libsumo::Person::appendWalkingStage(walk.id, stages[0].edges, stages[0].arrivalPos);
  }
  const std::vector<std::string> junctions = libsumo::Junction::getIDList();
  if (junctions.empty()) throw InputError(in.net_file + ": network without junctions");
  // One context subscription with an unbounded radius reports every vehicle and person each
  // step without per-actor calls.
  const std::string& anchor = junctions.front();
  libsumo::Junction::subscribeContext(
      anchor, libsumo::CMD_GET_VEHICLE_VARIABLE, 1e9,
      {libsumo::VAR_POSITION, libsumo::VAR_ANGLE, libsumo::VAR_SPEED, libsumo::VAR_ACCELERATION,
       libsumo::VAR_LANE_ID, libsumo::VAR_LANEPOSITION, libsumo::VAR_ROUTE_INDEX,
       libsumo::VAR_STOPSTATE});
  libsumo::Junction::subscribeContext(
      anchor, libsumo::CMD_GET_PERSON_VARIABLE, 1e9,
      {libsumo::VAR_POSITION, libsumo::VAR_ANGLE, libsumo::VAR_SPEED, libsumo::VAR_ROAD_ID,
       libsumo::VAR_LANEPOSITION});
  for (const std::string& tl : libsumo::TrafficLight::getIDList()) {
    libsumo::TrafficLight::subscribe(tl, {libsumo::TL_RED_YELLOW_GREEN_STATE});
    log.traffic_lights.push_back({tl, {}});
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
        a.sumo_type = libsumo::Vehicle::getTypeID(id);
        a.route = libsumo::Vehicle::getRoute(id);
        for (const libsumo::TraCINextStopData& stop : libsumo::Vehicle::getStops(id)) {
          if ((stop.stopFlags & (libsumo::STOP_PARKING | libsumo::STOP_PARKING_AREA)) == 0)
            continue;
          a.parking_stop = RecordedParkingStop{
              stop.lane, stop.endPos,
              (stop.stopFlags & libsumo::STOP_PARKING_AREA) ? stop.stoppingPlaceID : ""};
          break;
        }
      } else {
        a.sumo_type = libsumo::Person::getTypeID(id);
        a.route = libsumo::Person::getEdges(id);
      }
      const VehicleTypeSpec* spec = find_vehicle_type(a.sumo_type);
      if (spec) {
        a.object_type = spec->object_type;
        a.length_m = spec->length_m;
        a.width_m = spec->width_m;
        a.height_m = spec->height_m;
      } else {
        a.object_type = kind == ActorKind::kPerson ? ObjectType::kPedestrian : ObjectType::kVehicle;
        a.length_m = libsumo::VehicleType::getLength(a.sumo_type);
        a.width_m = libsumo::VehicleType::getWidth(a.sumo_type);
        a.height_m = libsumo::VehicleType::getHeight(a.sumo_type);
        if (libsumo::VehicleType::getVehicleClass(a.sumo_type) == "bicycle") {
          a.object_type = ObjectType::kBicycle;
        }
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
    libsumo::Simulation::step(step * kStepLength_s);
    const auto vehicles = libsumo::Junction::getContextSubscriptionResults(anchor);
    // The context results hold vehicles and persons together; tell them apart by domain.
    const auto persons = libsumo::Person::getIDList();
    std::unordered_map<std::string, bool> is_person;
    for (const auto& p : persons) is_person[p] = true;
    for (const auto& [id, values] : vehicles) {
      const bool person = is_person.count(id) > 0;
      RecordedActor& a = actor_for(id, person ? ActorKind::kPerson : ActorKind::kVehicle, step);
      if (a.first_step + static_cast<int>(a.samples.size()) != step) {
        // Reappeared after an absence (a teleport or a person between stages): keep one
        // contiguous track by holding the last sample.
        while (a.first_step + static_cast<int>(a.samples.size()) < step) {
          a.samples.push_back(a.samples.back());
        }
      }
      const auto pos = as_position(values);
      ActorSample s;
      s.x = pos.x;
      s.y = pos.y;
      s.angle_deg = as_double(values, libsumo::VAR_ANGLE);
      s.speed_mps = as_double(values, libsumo::VAR_SPEED);
      if (!person) {
        s.acceleration_mps2 = as_double(values, libsumo::VAR_ACCELERATION);
        s.lane = intern_lane(as_string(values, libsumo::VAR_LANE_ID));
        s.lane_position_m = as_double(values, libsumo::VAR_LANEPOSITION);
        s.route_index = as_int(values, libsumo::VAR_ROUTE_INDEX);
        s.parked = (as_int(values, libsumo::VAR_STOPSTATE) & 3) == 3;  // stopped + parking
      } else {
        s.lane = intern_lane(as_string(values, libsumo::VAR_ROAD_ID));
        s.lane_position_m = as_double(values, libsumo::VAR_LANEPOSITION);
      }
      a.samples.push_back(s);
    }
    for (auto& tl : log.traffic_lights) {
      const auto results = libsumo::TrafficLight::getSubscriptionResults(tl.id);
      tl.states.push_back(as_string(results, libsumo::TL_RED_YELLOW_GREEN_STATE));
    }
    for (const auto& id : libsumo::Simulation::getStartingTeleportIDList()) note_incident(id, step);
    for (const auto& c : libsumo::Simulation::getCollisions()) {
      note_incident(c.collider, step);
      note_incident(c.victim, step);
    }
    const auto [first, last] = scripted.equal_range(step);
    for (auto it = first; it != last; ++it) {
      libsumo::Vehicle::slowDown(it->second->vehicle_id, it->second->speed_mps,
                                 it->second->duration_s);
    }
  }
  return log;
}

}  // namespace s2sim::scenarios
