#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <s2sim/scenarios/demand.h>
#include <s2sim/scenarios/scene.h>
#include <s2sim/scenarios/sumo_session.h>

namespace s2sim::scenarios {

// A traffic run ("log"): one map, one demand, one duration, driven by SUMO in this process at
// 0.1 s steps (kStepLength_s) through a SumoSession. libsumo allows one simulation per process:
// never call run_traffic from two threads, and run parallel logs in separate processes
// (split_generation.h does).

// A speed command applied to one vehicle when the simulation reaches `time_s`: SUMO's
// Vehicle.slowDown, a linear speed change to `speed_mps` over `duration_s`.
struct ScriptedSlowDown {
  std::string vehicle_id;
  double time_s = 0.0;
  double speed_mps = 0.0;
  double duration_s = 0.0;
};

struct TrafficRunInputs {
  std::string log_name;
  std::string map_name;
  std::string net_file;
  std::string routes_xml;  // written to a temporary route file
  std::vector<StaticObstacle> static_obstacles;
  std::vector<std::string> closed_lanes;
  std::vector<std::string> additional_files;  // SUMO additional files (parking areas)
  std::vector<PedestrianWalk> walks;          // added after loading, if SUMO can route them
  std::uint64_t seed = 0;  // SUMO's random seed (driver imperfection, speed factors)
  double duration_s = 0.0;
  std::vector<ScriptedSlowDown> slow_downs;
  // SUMO's --lateral-resolution; 0 = the sublane model off (a lane change in one step).
  double lateral_resolution_m = kLateralResolution_m;
};

// What SUMO reported for one actor at one step, in SUMO's conventions (front-bumper centre,
// compass degrees).
struct ActorSample {
  double x = 0.0;
  double y = 0.0;
  double angle_deg = 0.0;
  double speed_mps = 0.0;
  double acceleration_mps2 = 0.0;
  // Index into RecordedLog::lane_names: a vehicle's lane; a person's edge.
  std::int32_t lane = -1;
  double lane_position_m = 0.0;  // on that lane (edge)
  std::int32_t route_index = 0;
  bool parked = false;  // vehicles: stopped and parking (SUMO stop state)
};

// A vehicle's first parking stop as SUMO planned it at insertion.
using RecordedParkingStop = SumoParkingStop;

enum class ActorKind : std::uint8_t { kVehicle, kPerson };

struct RecordedActor {
  std::string id;
  ActorKind kind = ActorKind::kVehicle;
  std::string sumo_type;
  ObjectType object_type = ObjectType::kVehicle;
  double length_m = 0.0;
  double width_m = 0.0;
  double height_m = 0.0;
  std::vector<std::string> route;  // vehicles: SUMO route edges at departure; persons: the walk
  std::optional<RecordedParkingStop> parking_stop;
  int first_step = 0;  // step of samples[0]; samples are consecutive steps
  std::vector<ActorSample> samples;
  std::vector<int> incident_steps;  // steps with a teleport or collision involving the actor

  bool present_at(int step) const {
    return step >= first_step && step < first_step + static_cast<int>(samples.size());
  }
  const ActorSample& at(int step) const {
    return samples[static_cast<std::size_t>(step - first_step)];
  }
};

// Signal state of one traffic light: SUMO's state string (one character per link index) per
// step.
struct RecordedTrafficLight {
  std::string id;
  std::vector<std::string> states;  // states[step - 1]
};

struct RecordedLog {
  std::string log_name;
  std::string map_name;
  std::string sumo_version;
  int num_steps = 0;  // steps 1..num_steps; step k is at k * 0.1 s
  std::vector<RecordedActor> actors;
  std::vector<std::string> lane_names;
  std::vector<RecordedTrafficLight> traffic_lights;
  std::vector<StaticObstacle> static_obstacles;
};

// Runs SUMO through libsumo. Throws InputError if SUMO rejects the network or the routes.
RecordedLog run_traffic(const TrafficRunInputs& inputs);

}  // namespace s2sim::scenarios
