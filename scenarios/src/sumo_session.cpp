#include "s2sim/scenarios/sumo_session.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <unordered_set>

#include <libsumo/libsumo.h>

#include <s2sim/scenarios/sumo_conversion.h>
#include <s2sim/sim/input_error.h>

namespace s2sim::scenarios {
namespace {

// libsumo keeps its simulation in globals: one session per process.
std::atomic<bool> g_session_live{false};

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

std::string format_number(double v, const char* format) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, format, v);
  return buffer;
}

std::string join(const std::vector<std::string>& list) {
  std::string out;
  for (const std::string& f : list) out += (out.empty() ? "" : ",") + f;
  return out;
}

// What vehicles and persons both have, through the getters of their libsumo domain.
template <class Domain>
SumoActorState moving_state(const std::string& id) {
  SumoActorState s;
  s.id = id;
  const libsumo::TraCIPosition pos = Domain::getPosition(id);
  s.x = pos.x;
  s.y = pos.y;
  s.angle_deg = Domain::getAngle(id);
  s.speed_mps = Domain::getSpeed(id);
  return s;
}

}  // namespace

struct SumoSession::Impl {
  std::string directory;  // SUMO's error log
  std::string anchor;     // the junction whose unbounded context subscription reports everyone
  bool subscribed = false;
  std::optional<std::unordered_set<std::string>> reported;  // unset: every actor
  double time_s = 0.0;
  std::vector<SumoActorState> actors;
  std::vector<SumoTrafficLightState> traffic_lights;

  ~Impl() {
    try {
      if (libsumo::Simulation::isLoaded()) libsumo::Simulation::close();
    } catch (...) {
    }
    if (!directory.empty()) {
      std::error_code ec;
      std::filesystem::remove_all(directory, ec);
    }
    g_session_live = false;
  }

  bool is_reported(const std::string& id) const { return !reported || reported->count(id) > 0; }

  // The actors through the getters, in id order as a step's context subscription reports them.
  // `on_lanes_only` drops vehicles off the lanes (parked in a parking area, teleporting), which
  // the context subscription does not see either.
  void read_with_getters(bool on_lanes_only) {
    actors.clear();
    for (const std::string& id : libsumo::Vehicle::getIDList()) {
      if (!is_reported(id)) continue;
      std::string lane_id = libsumo::Vehicle::getLaneID(id);
      if (on_lanes_only && lane_id.empty()) continue;
      SumoActorState s = moving_state<libsumo::Vehicle>(id);
      s.lane_id = std::move(lane_id);
      s.acceleration_mps2 = libsumo::Vehicle::getAcceleration(id);
      s.lane_position_m = libsumo::Vehicle::getLanePosition(id);
      s.route_index = libsumo::Vehicle::getRouteIndex(id);
      s.stop_state = libsumo::Vehicle::getStopState(id);
      actors.push_back(std::move(s));
    }
    for (const std::string& id : libsumo::Person::getIDList()) {
      if (!is_reported(id)) continue;
      SumoActorState s = moving_state<libsumo::Person>(id);
      s.is_person = true;
      s.lane_id = libsumo::Person::getRoadID(id);
      s.lane_position_m = libsumo::Person::getLanePosition(id);
      actors.push_back(std::move(s));
    }
    std::sort(actors.begin(), actors.end(),
              [](const SumoActorState& a, const SumoActorState& b) { return a.id < b.id; });
  }

  // The actors of the step's unbounded context subscription (vehicles and persons together).
  void read_context_results() {
    const auto results = libsumo::Junction::getContextSubscriptionResults(anchor);
    // The context results hold vehicles and persons together; tell them apart by domain.
    const std::vector<std::string> persons = libsumo::Person::getIDList();
    const std::unordered_set<std::string> is_person(persons.begin(), persons.end());
    actors.clear();
    actors.reserve(results.size());
    for (const auto& [id, values] : results) {
      SumoActorState s;
      s.id = id;
      s.is_person = is_person.count(id) > 0;
      const auto pos = as_position(values);
      s.x = pos.x;
      s.y = pos.y;
      s.angle_deg = as_double(values, libsumo::VAR_ANGLE);
      s.speed_mps = as_double(values, libsumo::VAR_SPEED);
      if (!s.is_person) {
        s.acceleration_mps2 = as_double(values, libsumo::VAR_ACCELERATION);
        s.lane_id = as_string(values, libsumo::VAR_LANE_ID);
        s.lane_position_m = as_double(values, libsumo::VAR_LANEPOSITION);
        s.route_index = as_int(values, libsumo::VAR_ROUTE_INDEX);
        s.stop_state = as_int(values, libsumo::VAR_STOPSTATE);
      } else {
        s.lane_id = as_string(values, libsumo::VAR_ROAD_ID);
        s.lane_position_m = as_double(values, libsumo::VAR_LANEPOSITION);
      }
      actors.push_back(std::move(s));
    }
  }

  void subscribe() {
    subscribed = true;
    if (!reported) {
      // One context subscription with an unbounded radius reports every vehicle and person
      // each step without per-actor calls.
      libsumo::Junction::subscribeContext(
          anchor, libsumo::CMD_GET_VEHICLE_VARIABLE, 1e9,
          {libsumo::VAR_POSITION, libsumo::VAR_ANGLE, libsumo::VAR_SPEED, libsumo::VAR_ACCELERATION,
           libsumo::VAR_LANE_ID, libsumo::VAR_LANEPOSITION, libsumo::VAR_ROUTE_INDEX,
           libsumo::VAR_STOPSTATE});
      libsumo::Junction::subscribeContext(
          anchor, libsumo::CMD_GET_PERSON_VARIABLE, 1e9,
          {libsumo::VAR_POSITION, libsumo::VAR_ANGLE, libsumo::VAR_SPEED, libsumo::VAR_ROAD_ID,
           libsumo::VAR_LANEPOSITION});
    }
    traffic_lights.clear();
    for (const std::string& tl : libsumo::TrafficLight::getIDList()) {
      libsumo::TrafficLight::subscribe(tl, {libsumo::TL_RED_YELLOW_GREEN_STATE});
      traffic_lights.push_back({tl, {}});
    }
  }
};

SumoSession::SumoSession(const SumoSessionOptions& in) {
  const bool taken = g_session_live.exchange(true);
  if (taken || libsumo::Simulation::isLoaded()) {
    if (!taken) g_session_live = false;
    throw std::logic_error(
        "SumoSession: a SUMO simulation is already running in this process (libsumo allows one "
        "per process: run parallel simulations in worker processes)");
  }
  impl_ = std::make_unique<Impl>();
  std::string tmpl = (std::filesystem::temp_directory_path() / "s2sim-sumo-XXXXXX").string();
  if (!::mkdtemp(tmpl.data())) throw std::runtime_error("cannot create a temporary directory");
  impl_->directory = tmpl;
  std::vector<std::string> args = {"-n",
                                   in.net_file,
                                   "--step-length",
                                   format_number(in.step_length_s, "%.3f"),
                                   "--begin",
                                   format_number(in.begin_s, "%.1f"),
                                   "--end",
                                   format_number(in.end_s, "%.1f"),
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
                                   impl_->directory + "/sumo-errors.log"};
  if (!in.route_files.empty()) args.insert(args.end(), {"-r", join(in.route_files)});
  if (in.lateral_resolution_m > 0.0) {
    args.insert(args.end(),
                {"--lateral-resolution", format_number(in.lateral_resolution_m, "%.3f")});
  }
  if (!in.additional_files.empty()) args.insert(args.end(), {"-a", join(in.additional_files)});
  try {
    libsumo::Simulation::load(args);
  } catch (const std::exception& e) {
    std::string detail = e.what();
    std::ifstream errors(impl_->directory + "/sumo-errors.log");
    std::string line;
    while (std::getline(errors, line)) {
      if (line.rfind("Error:", 0) == 0) {
        detail = line;
        break;
      }
    }
    throw InputError(in.net_file + ": SUMO cannot load " + in.description + ": " + detail);
  }
  const std::vector<std::string> junctions = libsumo::Junction::getIDList();
  if (junctions.empty()) throw InputError(in.net_file + ": network without junctions");
  impl_->anchor = junctions.front();
  if (in.reported_actor_ids) {
    impl_->reported.emplace(in.reported_actor_ids->begin(), in.reported_actor_ids->end());
  }
  impl_->time_s = in.begin_s;
}

SumoSession::~SumoSession() = default;

void SumoSession::step_to(double time_s) {
  // Subscribing at the first step, after the caller's set-up commands, keeps SUMO's call order
  // (and so every stored split) as it was before the session existed.
  if (!impl_->subscribed) impl_->subscribe();
  libsumo::Simulation::step(time_s);
  impl_->time_s = time_s;
  if (impl_->reported) {
    impl_->read_with_getters(/*on_lanes_only=*/true);
  } else {
    impl_->read_context_results();
  }
  for (SumoTrafficLightState& tl : impl_->traffic_lights) {
    const auto r = libsumo::TrafficLight::getSubscriptionResults(tl.id);
    tl.state = as_string(r, libsumo::TL_RED_YELLOW_GREEN_STATE);
  }
}

double SumoSession::time_s() const {
  return impl_->time_s;
}

const std::vector<SumoActorState>& SumoSession::actors() const {
  return impl_->actors;
}

std::vector<SumoActorState> SumoSession::vehicles_within(double x, double y,
                                                         double radius_m) const {
  std::vector<SumoActorState> out;
  for (const SumoActorState& a : impl_->actors) {
    if (!a.is_person && std::hypot(a.x - x, a.y - y) <= radius_m) out.push_back(a);
  }
  return out;
}

const std::vector<SumoTrafficLightState>& SumoSession::traffic_lights() const {
  return impl_->traffic_lights;
}

std::vector<std::string> SumoSession::starting_teleports() const {
  return libsumo::Simulation::getStartingTeleportIDList();
}

std::vector<SumoCollision> SumoSession::collisions() const {
  std::vector<SumoCollision> out;
  for (const auto& c : libsumo::Simulation::getCollisions()) out.push_back({c.collider, c.victim});
  return out;
}

std::string SumoSession::vehicle_type(const std::string& id) const {
  return libsumo::Vehicle::getTypeID(id);
}

std::vector<std::string> SumoSession::vehicle_route(const std::string& id) const {
  return libsumo::Vehicle::getRoute(id);
}

std::optional<SumoParkingStop> SumoSession::first_parking_stop(const std::string& id) const {
  for (const libsumo::TraCINextStopData& stop : libsumo::Vehicle::getStops(id)) {
    if ((stop.stopFlags & (libsumo::STOP_PARKING | libsumo::STOP_PARKING_AREA)) == 0) continue;
    return SumoParkingStop{
        stop.lane, stop.endPos,
        (stop.stopFlags & libsumo::STOP_PARKING_AREA) ? stop.stoppingPlaceID : ""};
  }
  return std::nullopt;
}

std::string SumoSession::person_type(const std::string& id) const {
  return libsumo::Person::getTypeID(id);
}

std::vector<std::string> SumoSession::person_edges(const std::string& id) const {
  return libsumo::Person::getEdges(id);
}

SumoSession::TypeSize SumoSession::type_size(const std::string& type_id) const {
  return {libsumo::VehicleType::getLength(type_id), libsumo::VehicleType::getWidth(type_id),
          libsumo::VehicleType::getHeight(type_id), libsumo::VehicleType::getVehicleClass(type_id)};
}

void SumoSession::close_lane(const std::string& lane_id) {
  libsumo::Lane::setDisallowed(lane_id, {"all"});
}

void SumoSession::slow_down(const std::string& id, double speed_mps, double duration_s) {
  libsumo::Vehicle::slowDown(id, speed_mps, duration_s);
}

bool SumoSession::add_walk(const std::string& person_id, const std::string& from_edge,
                           const std::string& to_edge, double depart_s) {
  std::vector<libsumo::TraCIStage> stages;
  try {
    stages = libsumo::Simulation::findIntermodalRoute(from_edge, to_edge, "", depart_s, 0, -1.0,
                                                      -1.0, 0.0, libsumo::INVALID_DOUBLE_VALUE, 0.0,
                                                      "pedestrian");
  } catch (const libsumo::TraCIException&) {
    return false;  // an edge pedestrians may not use
  }
  if (stages.size() != 1 || stages[0].edges.empty()) return false;
  libsumo::Person::add(person_id, from_edge, stages[0].departPos, depart_s, "pedestrian");
  libsumo::Person::appendWalkingStage(person_id, stages[0].edges, stages[0].arrivalPos);
  return true;
}

void SumoSession::add_vehicle(const SumoVehicleInsertion& v) {
  if (v.route_edges.empty()) {
    throw InputError("vehicle " + v.id + ": an inserted vehicle needs a route");
  }
  const std::string route_id = "s2sim-route-" + v.id;
  try {
    libsumo::Route::add(route_id, v.route_edges);
    libsumo::Vehicle::add(
        v.id, route_id, v.type_id, "now", v.lane_index < 0 ? "best" : std::to_string(v.lane_index),
        format_number(v.lane_position_m, "%.4f"), format_number(v.speed_mps, "%.4f"));
  } catch (const libsumo::TraCIException& e) {
    throw InputError("vehicle " + v.id + ": SUMO cannot insert it: " + e.what());
  }
}

void SumoSession::move_to_xy(const std::string& id, double x, double y, double heading_rad) {
  libsumo::Vehicle::moveToXY(id, "", -1, x, y,
                             sumo_conversion::compass_deg_from_heading(heading_rad), 2);
}

void SumoSession::set_speed(const std::string& id, double speed_mps) {
  libsumo::Vehicle::setSpeed(id, speed_mps);
}

void SumoSession::set_speed_mode(const std::string& id, int speed_mode) {
  libsumo::Vehicle::setSpeedMode(id, speed_mode);
}

void SumoSession::set_lane_change_mode(const std::string& id, int lane_change_mode) {
  libsumo::Vehicle::setLaneChangeMode(id, lane_change_mode);
}

void SumoSession::set_previous_speed(const std::string& id, double speed_mps) {
  libsumo::Vehicle::setPreviousSpeed(id, speed_mps);
}

void SumoSession::move_to_lane(const std::string& id, const std::string& lane_id,
                               double lane_position_m) {
  const std::string where = "vehicle " + id + ": SUMO cannot place it at " +
                            format_number(lane_position_m, "%.2f") + " m on lane " + lane_id;
  try {
    // SUMO asserts (and aborts) rather than refusing a position off the lane.
    const double length_m = libsumo::Lane::getLength(lane_id);
    if (!(lane_position_m >= 0.0 && lane_position_m <= length_m)) {
      throw InputError(where + ": the lane is " + format_number(length_m, "%.2f") + " m long");
    }
    libsumo::Vehicle::moveTo(id, lane_id, lane_position_m);
  } catch (const libsumo::TraCIException& e) {
    throw InputError(where + ": " + e.what());
  }
}

void SumoSession::remove_vehicle(const std::string& id) {
  libsumo::Vehicle::remove(id);
}

void SumoSession::add_parking_stop(const std::string& id, const SumoParkingStop& stop) {
  // Parked for good: the demand's parked vehicles stop for 1e6 s.
  constexpr double kDuration_s = 1e6;
  try {
    if (!stop.parking_area.empty()) {
      // With the parking-area flag SUMO reads the edge argument as the area's id.
      libsumo::Vehicle::setStop(id, stop.parking_area, 1.0, 0, kDuration_s,
                                libsumo::STOP_PARKING | libsumo::STOP_PARKING_AREA);
    } else {
      const std::size_t cut = stop.lane.rfind('_');
      const std::string edge = stop.lane.substr(0, cut);
      const int index = cut == std::string::npos ? 0 : std::stoi(stop.lane.substr(cut + 1));
      libsumo::Vehicle::setStop(id, edge, stop.end_position_m, index, kDuration_s,
                                libsumo::STOP_PARKING);
    }
  } catch (const std::exception& e) {
    throw InputError("vehicle " + id + ": SUMO cannot restore its parking stop on " + stop.lane +
                     ": " + e.what());
  }
}

void SumoSession::add_person(const std::string& id, const std::string& type_id,
                             const std::vector<std::string>& edges, double position_m,
                             double speed_mps) {
  if (edges.empty()) throw InputError("person " + id + ": no walk to restore");
  try {
    libsumo::Person::add(id, edges.front(), position_m, libsumo::DEPARTFLAG_NOW, type_id);
    const double arrival_m = libsumo::Lane::getLength(edges.back() + "_0");
    libsumo::Person::appendWalkingStage(id, edges, arrival_m, -1.0,
                                        speed_mps > 0.0 ? speed_mps : -1.0);
  } catch (const libsumo::TraCIException& e) {
    throw InputError("person " + id + ": SUMO cannot restore its walk from " + edges.front() +
                     ": " + e.what());
  }
}

void SumoSession::read_state_now() {
  impl_->read_with_getters(/*on_lanes_only=*/false);
  if (impl_->traffic_lights.empty()) {
    for (const std::string& tl : libsumo::TrafficLight::getIDList()) {
      impl_->traffic_lights.push_back({tl, {}});
    }
  }
  for (SumoTrafficLightState& tl : impl_->traffic_lights) {
    tl.state = libsumo::TrafficLight::getRedYellowGreenState(tl.id);
  }
}

std::string sumo_version() {
  return libsumo::Simulation::getVersion().second;
}

}  // namespace s2sim::scenarios
