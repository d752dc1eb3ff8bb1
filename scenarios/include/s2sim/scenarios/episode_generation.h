#pragma once

#include <cstdint>
#include <string>

#include <s2sim/scenarios/split_definition.h>

namespace s2sim::scenarios {

struct EpisodeGenerationOptions {
  double horizon_s = 15.0;  // seconds after t0, bounded per scene by its ego's track
  int jobs = 1;             // worker processes, one SUMO each
  std::string output_file;  // the episode store; written through <file>.tmp
  bool replace_existing = false;
  bool progress = false;  // a live progress line on stderr
};

struct EpisodeGenerationReport {
  std::size_t logs = 0;
  std::size_t episodes = 0;
  std::size_t shorter_than_horizon = 0;  // episodes the ego's track ends before the horizon
  double mean_horizon_s = 0.0;
  std::uintmax_t file_bytes = 0;
  double seconds = 0.0;
};

// Re-runs every log of the scene store's split that holds a stored scene (each in its own worker
// process; the traffic runs are deterministic from the definition and the log seeds) and stores,
// per scene, its episode log (scene_mining.h, cut_episode_log). `split` must be the definition
// the store was generated from (same definition hash). Samples 0..65 of every episode are
// checked against the stored scene; a mismatch is an InputError naming the scene. The store's
// bytes do not depend on `jobs`.
EpisodeGenerationReport generate_episode_logs(const std::string& scene_store_file,
                                              const SplitDefinition& split,
                                              const EpisodeGenerationOptions& options);

}  // namespace s2sim::scenarios
