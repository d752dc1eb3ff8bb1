#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace s2sim::scenarios {

// s2sim steps SUMO at 0.1 s, the scenes' sample interval.
inline constexpr double kStepLength_s = 0.1;

// SUMO's sublane model (`--lateral-resolution`): without it SUMO moves a vehicle into the next
// lane within one 0.1 s step, a lateral jump of a lane width that no human drives and that broke
// the logged human's comfort. With it a lane change is a lateral motion at a bounded lateral
// speed (the vTypes' maxSpeedLat, demand.cpp) over a few seconds. 0.8 m: a quarter of a 3.2 m
// lane, fine enough for cars, bicycles and trucks to share and pass within lanes.
inline constexpr double kLateralResolution_m = 0.8;

// SUMO speed mode 32: every check off (safe speed, maximum acceleration and deceleration, right
// of way, red lights), so setSpeed is obeyed exactly; for a vehicle another model drives.
inline constexpr int kSpeedModeNoChecks = 32;
// SUMO lane-change mode 0: no lane change of SUMO's own and none to obey a TraCI request.
inline constexpr int kLaneChangeModeNone = 0;

struct SumoSessionOptions {
  std::string net_file;
  std::vector<std::string> route_files;
  std::vector<std::string> additional_files;  // parking areas
  std::uint64_t seed = 0;                     // SUMO's --seed (taken modulo 2^31 - 1)
  double end_s = 0.0;                         // SUMO's --end
  // SUMO's --begin: fixed-time traffic lights start in the phase they have at that time, and
  // route-file vehicles departing earlier are not loaded (a closed-loop episode starting at a
  // scene's t0 restores those from the scene instead).
  double begin_s = 0.0;
  double step_length_s = kStepLength_s;
  // --lateral-resolution; 0 = the sublane model off (a lane change in one step).
  double lateral_resolution_m = kLateralResolution_m;
  // Names the simulation in errors: "<net_file>: SUMO cannot load <description>: ...".
  std::string description = "the network";
  // The actors actors() reports. Unset: every vehicle and person, through one context
  // subscription whose unbounded range makes SUMO visit every lane of the network each step
  // (mining needs them all). Set: only the listed ids that are present, read one by one, which
  // costs what the list costs; a closed-loop episode lists the log's tracks near the ego.
  std::optional<std::vector<std::string>> reported_actor_ids;
};

// A vehicle or person after the last step, in SUMO's conventions: the front-bumper centre
// (persons: their front in walking direction) in the network's frame, compass degrees
// (0 = north, clockwise).
struct SumoActorState {
  std::string id;
  bool is_person = false;
  double x = 0.0;
  double y = 0.0;
  double angle_deg = 0.0;
  double speed_mps = 0.0;
  double acceleration_mps2 = 0.0;  // vehicles
  std::string lane_id;             // vehicles: the lane; persons: the edge
  double lane_position_m = 0.0;    // on that lane (edge), front bumper
  int route_index = 0;             // vehicles
  int stop_state = 0;              // vehicles: SUMO's stop state bits (1 stopped, 2 parking)
};

struct SumoTrafficLightState {
  std::string id;
  std::string state;  // SUMO's red-yellow-green string, one character per link index
};

// A vehicle's first parking stop as SUMO planned it.
struct SumoParkingStop {
  std::string lane;
  double end_position_m = 0.0;
  std::string parking_area;  // empty: a roadside stop
};

struct SumoCollision {
  std::string collider;
  std::string victim;
};

// A vehicle to insert: `type_id` must be a vType of the loaded files, `route_edges` a connected
// edge sequence starting with the edge of `lane_index`.
struct SumoVehicleInsertion {
  std::string id;
  std::string type_id;
  std::vector<std::string> route_edges;
  int lane_index = 0;            // -1: the lane SUMO finds best for the route
  double lane_position_m = 0.0;  // front bumper, metres from the lane start
  double speed_mps = 0.0;
};

// One SUMO simulation in this process through libsumo. libsumo allows one simulation per
// process: a second live session throws std::logic_error (parallel work uses worker processes,
// sim/worker_pool.h). Closing is RAII; the next session may start after the destructor.
// The state getters read SUMO's subscriptions of the last step: commands issued since then
// (add, move) show after the next step.
class SumoSession {
 public:
  // Throws InputError naming the network when SUMO rejects the network, routes or additional
  // files, or the network has no junction.
  explicit SumoSession(const SumoSessionOptions& options);
  ~SumoSession();
  SumoSession(const SumoSession&) = delete;
  SumoSession& operator=(const SumoSession&) = delete;

  // Advances SUMO to `time_s` (a multiple of the step length) and reads the new state.
  void step_to(double time_s);
  double time_s() const;

  // Every vehicle and person (only the listed ones with `reported_actor_ids`), by id.
  const std::vector<SumoActorState>& actors() const;
  // The vehicles of actors() (no persons) whose front bumper is within `radius_m` of (x, y).
  std::vector<SumoActorState> vehicles_within(double x, double y, double radius_m) const;
  // Every traffic light, by id, with its state after the last step.
  const std::vector<SumoTrafficLightState>& traffic_lights() const;
  // Of the last step.
  std::vector<std::string> starting_teleports() const;
  std::vector<SumoCollision> collisions() const;

  // What a vehicle or person was loaded with.
  std::string vehicle_type(const std::string& vehicle_id) const;
  std::vector<std::string> vehicle_route(const std::string& vehicle_id) const;
  std::optional<SumoParkingStop> first_parking_stop(const std::string& vehicle_id) const;
  std::string person_type(const std::string& person_id) const;
  std::vector<std::string> person_edges(const std::string& person_id) const;
  struct TypeSize {
    double length_m = 0.0;
    double width_m = 0.0;
    double height_m = 0.0;
    std::string vehicle_class;
  };
  TypeSize type_size(const std::string& type_id) const;

  // Scripted commands.
  void close_lane(const std::string& lane_id);  // disallows every vehicle class
  // SUMO's slowDown: a linear speed change to `speed_mps` over `duration_s`.
  void slow_down(const std::string& vehicle_id, double speed_mps, double duration_s);
  // A person walking `from_edge` -> `to_edge` departing at `depart_s`, if SUMO finds a walk
  // (false: an edge pedestrians may not use, or no single walking stage).
  bool add_walk(const std::string& person_id, const std::string& from_edge,
                const std::string& to_edge, double depart_s);

  // Closed-loop control of a vehicle another model drives (the injected ego).
  // Inserts at the next step, on its route's first edge.
  void add_vehicle(const SumoVehicleInsertion& vehicle);
  // Places the front-bumper centre at (x, y) with `heading_rad` (counter-clockwise from +x)
  // exactly (moveToXY with keepRoute=2: off its route and between lanes too), after SUMO's own
  // movement of the step.
  void move_to_xy(const std::string& vehicle_id, double front_bumper_x, double front_bumper_y,
                  double heading_rad);
  void set_speed(const std::string& vehicle_id, double speed_mps);
  void set_speed_mode(const std::string& vehicle_id, int speed_mode);
  void set_lane_change_mode(const std::string& vehicle_id, int lane_change_mode);
  // SUMO's setPreviousSpeed: the speed other drivers see the vehicle had in the last step.
  void set_previous_speed(const std::string& vehicle_id, double speed_mps);

  // Restoring a saved state (a closed-loop episode at a scene's t0).
  // Places an added vehicle's front bumper at `lane_position_m` on `lane_id` now, without
  // SUMO's insertion checks (moveTo); the lane must be on its route or connect route edges.
  void move_to_lane(const std::string& vehicle_id, const std::string& lane_id,
                    double lane_position_m);
  void remove_vehicle(const std::string& vehicle_id);
  // A parking stop for the rest of the simulation (as the demand's parked vehicles have).
  void add_parking_stop(const std::string& vehicle_id, const SumoParkingStop& stop);
  // A person of `type_id` at `position_m` on `edges[0]` now, walking `edges` to the end of the
  // last one at `speed_mps` at most (its type's speed if 0).
  void add_person(const std::string& person_id, const std::string& type_id,
                  const std::vector<std::string>& edges, double position_m, double speed_mps);
  // Reads the state now, between steps (after restoring, before the first step): what the
  // getters report then. Slower than a step's subscriptions (one call per actor and variable).
  void read_state_now();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// "SUMO 1.15.0" (from libsumo; no simulation needed).
std::string sumo_version();

}  // namespace s2sim::scenarios
