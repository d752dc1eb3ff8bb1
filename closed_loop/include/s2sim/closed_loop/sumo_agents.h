#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <unordered_map>
#include <vector>

#include <s2sim/closed_loop/background_agents.h>
#include <s2sim/scenarios/demand.h>
#include <s2sim/scenarios/episode_log.h>
#include <s2sim/scenarios/scene.h>
#include <s2sim/scenarios/split_definition.h>
#include <s2sim/scenarios/sumo_session.h>

namespace s2sim::maps {
class Map;
}

namespace s2sim::closed_loop {

// The SUMO configuration of a scene's log: what run_log_traffic gave SUMO when the log was
// mined (docs/closed_loop.md, "sumo agents").
struct SumoAgentsConfig {
  std::string net_file;
  std::string routes_xml;  // the log's demand: vTypes, and the vehicles departing after t0
  std::vector<std::string> additional_files;  // parking areas
  std::vector<std::string> closed_lanes;
  std::vector<scenarios::PedestrianWalk> walks;  // those departing after t0 are added
  std::uint64_t seed = 0;
  double lateral_resolution_m = scenarios::kLateralResolution_m;
};

// The log's demand regenerated from its spec (deterministic, as for the split).
SumoAgentsConfig sumo_agents_config(const scenarios::LogSpec& log, const maps::Map& map);

// SUMO's id of the injected ego.
inline constexpr const char* kSumoEgoId = "s2sim-ego";

// Background traffic driven by SUMO, the ego injected: a SumoSession starting at the scene's
// absolute t0 (fixed-time lights in their logged phase) with every vehicle and pedestrian of
// the scene's re-simulation data restored, and the ego added as a Pacifica on its route
// extended along the map. Each step the ego's front bumper is placed where the bicycle model
// put it (moveToXY, keepRoute=2) at its speed, SUMO's checks off for it, so SUMO drivers brake
// behind it and yield to it; then SUMO steps. Agents are the SUMO actors that are tracks of the
// episode log (box centres as mining converts SUMO's front bumpers), and the log's static
// objects. The agents own the process's one SumoSession while they live (libsumo allows one
// simulation per process: parallel episodes need worker processes). Objects that cannot be
// restored are listed by unrestored(); the episode goes on without them. Throws InputError
// when SUMO rejects the map or the ego.
class SumoAgents final : public BackgroundAgents {
 public:
  // The scene and log must outlive the agents.
  SumoAgents(const scenarios::Scene& scene, const scenarios::EpisodeLog& log, const maps::Map& map,
             const SumoAgentsConfig& config);
  ~SumoAgents() override;

  std::span<const AgentState> current() const override { return current_; }
  void step(const sim::EgoState& ego_now) override;
  std::vector<UnrestoredObject> unrestored() const override { return unrestored_; }

  // The simulation, e.g. for its signals (connector_signals) at t0.
  const scenarios::SumoSession& session() const { return *session_; }

 private:
  void restore(const scenarios::Scene& scene);
  void place_ego(const sim::EgoState& ego);
  void load();

  const scenarios::EpisodeLog& log_;
  std::string directory_;  // the routes file SUMO loads
  std::unique_ptr<scenarios::SumoSession> session_;
  std::int64_t t0_step_ = 0;  // absolute SUMO step of t0
  int step_ = 0;
  std::unordered_map<std::string, std::uint32_t> track_of_token_;
  std::vector<std::uint32_t> static_tracks_;
  std::vector<std::uint32_t> held_;        // parked: at their t0 pose throughout
  std::vector<std::uint32_t> until_seen_;  // restored, not yet in SUMO (persons)
  std::vector<UnrestoredObject> unrestored_;
  std::vector<AgentState> current_;
};

std::unique_ptr<BackgroundAgents> make_sumo_agents(const scenarios::Scene& scene,
                                                   const scenarios::EpisodeLog& log,
                                                   const maps::Map& map,
                                                   const SumoAgentsConfig& config);

// The edges of `route` followed, past its last normal edge, by successors in the map (no
// U-turns, the first in map order) until `min_length_m` more road or a dead end: the ego's SUMO
// route, so that it never reaches a route end while the policy drives on (sumo#3993, #6140).
std::vector<std::string> extended_route(const maps::Map& map, const std::vector<std::string>& route,
                                        double min_length_m);

}  // namespace s2sim::closed_loop
