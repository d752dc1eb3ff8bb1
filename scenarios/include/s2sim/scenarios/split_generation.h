#pragma once

#include <functional>
#include <map>
#include <string>
#include <vector>

#include <s2sim/scenarios/scene.h>
#include <s2sim/scenarios/scene_mining.h>
#include <s2sim/scenarios/split_definition.h>
#include <s2sim/scenarios/traffic_run.h>

namespace s2sim::scenarios {

// Runs one log's traffic in this process: its demand, then SUMO through libsumo. Deterministic
// from the log spec (and the SUMO version), so a stored split's logs can be run again.
RecordedLog run_log_traffic(const LogSpec& log, const maps::Map& map);

// Runs one log in this process (SUMO through libsumo) and returns its scenes in (ego, t0) order.
// The first form loads the log's map (maps::load_map, through the compiled-map cache).
std::vector<Scene> generate_log_scenes(const LogSpec& log, const MiningSettings& mining,
                                       MiningCounts* counts = nullptr,
                                       std::string* sumo_version_out = nullptr);
std::vector<Scene> generate_log_scenes(const LogSpec& log, const maps::Map& map,
                                       const MiningSettings& mining, MiningCounts* counts = nullptr,
                                       std::string* sumo_version_out = nullptr);

// A stage run over every mined scene before the split is assembled, in the worker process of
// its log (so it runs in parallel with the other logs' SUMO runs): returns "" to keep the scene
// or the name of the rule that drops it. `map` is the log's map. The scorer's NAVSIM difficulty
// filtering plugs in here (scoring::difficulty_filter_stage).
using SceneFilterStage = std::function<std::string(const Scene& scene, const maps::Map& map)>;

struct GenerationOptions {
  int jobs = 1;             // worker processes, one SUMO each
  std::string output_file;  // the .sqlite store; written through <file>.tmp
  // An existing output_file is refused (it may hold imported scenes) unless this is set.
  bool replace_existing = false;
  bool progress = false;    // a live progress line on stderr
  SceneFilterStage filter;  // optional
  // With a filter: each log stops assessing once this many of its scenes passed (0: assess
  // all). The filter is the costly part of generation (a scoring context per scene), and a log
  // mines far more scenes than a split takes; bursts are assessed in progressive_order, so the
  // passing scenes still spread over the whole log. generate_split sets 0 to twice the even
  // per-log share of the target.
  std::size_t filter_until_passed = 0;
};

struct GenerationReport {
  std::size_t logs = 0;
  std::size_t scenes = 0;  // in the store
  std::size_t mined = 0;   // passing the filters, before selection to the target count
  MiningCounts counts;
  std::size_t dropped_by_filter_stage = 0;
  std::map<std::string, std::size_t> dropped_by_rule;  // the filter stage's rule -> count
  std::size_t not_assessed = 0;  // mined scenes the filter never saw (filter_until_passed)
  std::string split_hash;
  std::string sumo_version;
  double seconds = 0.0;
};

// Generates a split: every log in its own worker process (fork; at most `jobs` at a time; the
// maps are loaded once, before the workers start), the results merged in log order, then
// `target_scenes` selected evenly over the logs and over time within each log (whole bursts,
// see select_bursts), and written to the store. The split hash does not depend on `jobs`. If any
// log fails, nothing is written and the first error is rethrown (InputError for bad input).
GenerationReport generate_split(const SplitDefinition& split, const GenerationOptions& options);

// 0..count-1 in van der Corput order (0, count/2, count/4, 3 count/4, ...): every prefix is
// spread evenly over the range. Exposed for tests.
std::vector<std::size_t> progressive_order(std::size_t count);

// How many scenes each log contributes: as equal as possible, never more than a log has,
// summing to min(target, total). Exposed for tests.
std::vector<std::size_t> scene_quotas(const std::vector<std::size_t>& available,
                                      std::size_t target);
// Which `quota` of `count` candidates (in t0 order) a log keeps: evenly spaced indices.
std::vector<std::size_t> evenly_spaced(std::size_t count, std::size_t quota);
// Which scenes a log keeps when its scenes come in bursts: `burst_sizes` are the sizes of its
// bursts in time order. Takes evenly spaced whole bursts until `quota` scenes are reached, then
// drops the last scene of the last chosen bursts to meet the quota exactly (so the others keep
// their 0.5 s predecessors). Returns, per burst, how many of its first scenes are kept.
std::vector<std::size_t> select_bursts(const std::vector<std::size_t>& burst_sizes,
                                       std::size_t quota);

}  // namespace s2sim::scenarios
