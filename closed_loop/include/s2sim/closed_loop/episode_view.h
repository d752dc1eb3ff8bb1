#pragma once

#include <span>
#include <vector>

#include <s2sim/closed_loop/episode.h>
#include <s2sim/scenarios/episode_log.h>
#include <s2sim/scenarios/scene.h>

namespace s2sim::closed_loop {

// What the policy may know at step `step` of an episode, as a Scene re-centred at
// t0 + step * 0.1 s, so the open-loop observation builder serves it unchanged:
// - ego samples up to the current one are the simulated ego (before t0: the log's), later ones
//   the logged ego (read only by the built-in `human` policy, through BuiltinWorld);
// - objects: the background agents up to the current sample (before t0: the log's), absent
//   afterwards, so nothing of their future leaks; only tracks present in some past sample;
// - traffic lights: the log's, at the view's own times (held at the log's last sample);
// - route, driving command and map: the scene's.
// `simulated_ego` and `agents` hold steps 0 .. step.
scenarios::Scene scene_at_step(const scenarios::Scene& scene, const scenarios::EpisodeLog& log,
                               std::span<const sim::EgoState> simulated_ego,
                               std::span<const std::vector<AgentState>> agents, int step);

// The logged ego sample as the scorer's initial state: pose, velocity and acceleration, steering
// and yaw terms zero (NAVSIM's EgoState.build_from_rear_axle defaults).
sim::EgoState ego_state_of_sample(const scenarios::EgoSample& sample);

}  // namespace s2sim::closed_loop
