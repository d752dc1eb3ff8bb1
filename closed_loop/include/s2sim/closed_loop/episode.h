#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <s2sim/scenarios/scene.h>
#include <s2sim/sim/ego_state.h>
#include <s2sim/sim/pose2.h>

namespace s2sim::closed_loop {

// How an episode runs. The horizon is cut to what the episode log holds past t0; the step is
// the log's and the tracker's 0.1 s (the only value supported); the replanning period is a
// whole number of steps, at most the 4 s one plan is tracked for.
struct EpisodeSettings {
  double horizon_s = 15.0;
  double replan_period_s = 0.5;
  double step_s = 0.1;
};

// A background object of the episode, constant over it: the episode log's track of that index.
struct AgentTrack {
  std::string token;
  scenarios::ObjectType type = scenarios::ObjectType::kVehicle;
  double length_m = 0.0;
  double width_m = 0.0;
};

// A background object at one step: box centre and heading in the global frame, global velocity.
struct AgentState {
  std::uint32_t track = 0;  // index into Episode::agent_tracks (= the episode log's objects)
  sim::Pose2 center_global;
  double vx_mps = 0.0;
  double vy_mps = 0.0;
};

// One answer of the policy: asked at `step` (time_s after t0), poses in the global frame at
// time_s + interval_s * (1..n).
struct PlanRecord {
  int step = 0;
  double time_s = 0.0;
  double interval_s = 0.5;
  std::vector<sim::Pose2> poses_global;
};

enum class InfractionKind : std::uint8_t {
  kAtFaultCollision = 0,  // nuPlan/NAVSIM at-fault rules (docs/metrics.md, "Closed loop")
  kCollision,             // a collision the ego is not at fault for
  kOffDrivableArea,       // a corner of the ego box leaves the drivable area
  kAgainstTraffic,        // the ego centre enters a lane that is not on its route
  kSpeeding,              // the ego starts exceeding its lane's speed limit
};
// "at_fault_collision", "collision", "off_drivable_area", "against_traffic", "speeding".
const char* infraction_kind_name(InfractionKind kind);

// Where an infraction starts: each kind is recorded when it begins (a collision lasting several
// steps once, per object), at the ego's rear axle.
struct Infraction {
  double time_s = 0.0;
  InfractionKind kind = InfractionKind::kCollision;
  std::string object_token;  // the other object of a collision, "" otherwise
  double x_m = 0.0;
  double y_m = 0.0;
};

// An object of the scene the agents could not put into their world, and why (sumo agents: SUMO
// refused its restore data). The episode goes on without it.
struct UnrestoredObject {
  std::string token;
  std::string reason;
};

// A simulated episode: what happened at every 0.1 s step k = 0 .. num_steps() (t0 + k * step_s).
struct Episode {
  std::string scene_token;
  std::int64_t t0_us = 0;
  EpisodeSettings settings;              // as run: horizon_s already cut to the log
  std::vector<sim::EgoState> ego;        // simulated ego, rear axle, global; ego[0] = logged t0
  std::vector<AgentTrack> agent_tracks;  // every object of the log (agents refer to them by index)
  std::vector<std::vector<AgentState>> agents;  // per step: the background objects present
  std::vector<PlanRecord> plans;
  std::vector<Infraction> infractions;  // filled by score_episode's caller (episode_scores.h)
  std::vector<UnrestoredObject> unrestored_objects;  // BackgroundAgents::unrestored()

  int num_steps() const { return static_cast<int>(ego.size()) - 1; }
};

}  // namespace s2sim::closed_loop
