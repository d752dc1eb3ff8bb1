#pragma once

#include <cstddef>
#include <filesystem>
#include <functional>
#include <span>
#include <string>
#include <vector>

#include <s2sim/sensors/sensor_suite.h>
#include <s2sim/sensors/training_sample.h>

namespace s2sim::maps {
class Map;
}
namespace s2sim::scenarios {
class SceneStore;
}

namespace s2sim::sensors {

// What `s2sim dataset export` writes: which scenes and in which form.
struct DatasetExportSpec {
  FeatureSet features = FeatureSet::kEgoMlp;
  SampleResolution resolution;
  std::size_t shard_size = 64;
  std::size_t every = 1;  // every K-th scene of the store, in store order
  std::size_t limit = 0;  // at most this many of those; 0 = all
};

// The tokens the spec selects from the store's tokens (store order): indices 0, K, 2K, ...,
// the first `limit` of them.
std::vector<std::string> select_scenes(std::span<const std::string> tokens_in_store_order,
                                       const DatasetExportSpec& spec);

// Where the samples come from, recorded in index.json's "source".
struct DatasetSource {
  std::string split;  // as the user named it
  std::string split_hash;
  std::string rig;
};

struct DatasetExportReport {
  std::size_t samples = 0;
  std::size_t shards_written = 0;
  std::size_t shards_kept = 0;  // finished by an earlier, interrupted export of the same spec
};

using MapOfScene = std::function<const maps::Map&(const std::string& map_name)>;

// Writes the selected scenes' samples into `out` in the sample format (docs/models.md): shard k
// holds selected scenes k * shard_size .. (k + 1) * shard_size - 1, so the bytes do not depend on
// `jobs`. Shards are written atomically in order; `export.json` (written first) records the spec,
// and an export of the same spec into the same folder keeps the shards already there and writes
// the rest. index.json comes last, so a folder with an index is complete. `progress` is called
// with the number of samples done (kept shards count at once). Throws s2sim::InputError when
// `out` cannot be written or holds another export or other files.
DatasetExportReport export_dataset(const scenarios::SceneStore& store,
                                   std::span<const std::string> tokens, const MapOfScene& map_of,
                                   const SensorSettings& settings, const DatasetExportSpec& spec,
                                   const DatasetSource& source, const std::filesystem::path& out,
                                   int jobs, const std::function<void(std::size_t)>& progress);

}  // namespace s2sim::sensors
