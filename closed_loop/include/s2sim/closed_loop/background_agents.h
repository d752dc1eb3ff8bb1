#pragma once

#include <memory>
#include <span>
#include <string_view>
#include <vector>

#include <s2sim/closed_loop/episode.h>
#include <s2sim/scenarios/episode_log.h>
#include <s2sim/sim/ego_state.h>

namespace s2sim::maps {
class Map;
}

namespace s2sim::closed_loop {

// The world around the ego during an episode: which objects are where at the current step, and
// how they move on to the next one. Agents refer to the episode log's tracks by index.
class BackgroundAgents {
 public:
  virtual ~BackgroundAgents() = default;
  // The objects at the current step (step 0 is t0).
  virtual std::span<const AgentState> current() const = 0;
  // Moves every object one step (0.1 s) on; `ego_now` is the ego at the current step (what
  // reactive agents react to).
  virtual void step(const sim::EgoState& ego_now) = 0;
  // Objects of the scene these agents could not start with (the episode records them).
  virtual std::vector<UnrestoredObject> unrestored() const { return {}; }
};

// nuPlan CLS-NR: the log's objects replayed as logged, whatever the ego does. The log must
// outlive the agents.
std::unique_ptr<BackgroundAgents> make_log_agents(const scenarios::EpisodeLog& log);

// nuPlan CLS-R's IDM agents on map rails (idm_agents.h has the constants and rules).
struct IdmAgentParameters {
  double target_velocity_mps = 10.0;  // where the lane has no speed limit
  double min_gap_to_lead_agent_m = 1.0;
  double headway_time_s = 1.5;
  double accel_max_mps2 = 1.0;
  double decel_max_mps2 = 2.0;
  double minimum_path_length_m = 20.0;
  double radius_m = 100.0;  // agents farther from the ego are removed for good
};
std::unique_ptr<BackgroundAgents> make_idm_agents(const scenarios::EpisodeLog& log,
                                                  const maps::Map& map, const sim::EgoState& ego_t0,
                                                  const IdmAgentParameters& params = {});

// "log", "idm" or "sumo" (the names of --agents). Sumo agents need the scene and the log's SUMO
// configuration, and a process of their own: sumo_agents.h, sumo_agent_pool.h.
enum class AgentsMode { kLog = 0, kIdm, kSumo };
std::string_view agents_mode_name(AgentsMode mode);
// Throws s2sim::InputError naming the value and the choices.
AgentsMode parse_agents_mode(std::string_view name);

// The log or idm agents for an episode on `log` whose ego starts at the log's t0 state (throws
// std::invalid_argument for kSumo).
std::unique_ptr<BackgroundAgents> make_background_agents(AgentsMode mode,
                                                         const scenarios::EpisodeLog& log,
                                                         const maps::Map& map);

}  // namespace s2sim::closed_loop
