#pragma once

#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include <s2sim/maps/map.h>
#include <s2sim/scenarios/episode_log.h>
#include <s2sim/scenarios/scene.h>
#include <s2sim/scenarios/traffic_run.h>

namespace s2sim::scenarios {

// How scenes are cut from a recorded log (docs/scenes.md, "Mining" and "Filters").
struct MiningSettings {
  double scene_spacing_s = 2.0;  // between the starts of consecutive bursts of one ego (x 0.5 s)
  // Scenes per burst: t0 = start, start + 0.5 s, ... (NAVSIM's consecutive frames, which give
  // the two-frame extended comfort a predecessor scene). 1: one scene per spacing.
  int burst_scenes = 1;
  double warmup_s = 0.0;             // no t0 before this time: traffic builds up first
  double min_ego_travel_m = 1.0;     // the ego must move at least this far in the window
  double square_half_size_m = 50.0;  // objects within the 100 m x 100 m ego-frame square
};

// Why candidate scenes were dropped.
struct MiningCounts {
  std::size_t candidates = 0;
  std::size_t kept = 0;
  std::size_t not_moving = 0;
  std::size_t incident = 0;      // SUMO teleport or collision involving the ego in the window
  std::size_t off_drivable = 0;  // a footprint corner of the human 0..4 s leaves the drivable area
  std::size_t hits_static = 0;   // the human footprint overlaps a static obstacle
  MiningCounts& operator+=(const MiningCounts& o);
};

// Every scene of the log that passes the filters, in (ego id, t0) order, quantised for
// storage. Candidate egos are Pacifica-type vehicles present for the whole -1.5..+5 s window;
// bursts start at multiples of the scene spacing. `map` is the map the log ran on (drivable
// area, lane graph, signalised lane connectors).
std::vector<Scene> mine_scenes(const RecordedLog& log, const maps::Map& map,
                               const MiningSettings& settings, MiningCounts* counts = nullptr);

// The episode log of the scene of `ego_id` at `t0_us`, cut from the log the scene was mined from:
// samples from t0 - 1.5 s to t0 + horizon_s, fewer where the ego's track ends first (its
// horizon_s() is the real one). Objects: every actor and static obstacle the scene holds (in the
// square around the t0 ego at some sample from t0 to +5 s) and every one inside the square
// around the logged ego at any sample of the episode, in the scene's order; traffic lights of
// every signalised lane connector with a centreline point in one of those squares. Values are
// on the scene store's grid, so samples 0..65 equal the stored scene's. Throws InputError if the
// ego is not in the log for the whole -1.5..+5 s window.
EpisodeLog cut_episode_log(const RecordedLog& log, const maps::Map& map,
                           const MiningSettings& settings, const std::string& ego_id,
                           std::int64_t t0_us, double horizon_s);

// Throws InputError naming `context` and the scene where samples 0..65 of `episode` differ from
// the scene's (the ego, each of the scene's objects and traffic lights): the re-simulation is
// then not the scene's log.
void check_episode_matches_scene(const EpisodeLog& episode, const Scene& scene,
                                 const std::string& context);

// The first t0 (in steps of 0.1 s) of the burst a scene at `t0_us` belongs to.
std::int64_t burst_start_us(std::int64_t t0_us, const MiningSettings& settings);

// Whether all four corners of the Pacifica footprint at every rear-axle pose are strictly inside
// the map's drivable area (NAVSIM's DAC test: roadblocks, intersections, car parks).
bool footprints_in_drivable_area(const maps::Map& map, std::span<const sim::Pose2> rear_axle_poses);

// 16 hex characters of SHA-256(log name | ego id | t0).
std::string scene_token(const std::string& log_name, const std::string& ego_id, std::int64_t t0_us);

// Whether two oriented boxes overlap (separating-axis test; touching counts as overlap).
bool boxes_overlap(const sim::OrientedBox& a, const sim::OrientedBox& b);

}  // namespace s2sim::scenarios
