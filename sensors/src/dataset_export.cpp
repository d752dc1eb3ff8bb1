#include "s2sim/sensors/dataset_export.h"

#include <algorithm>
#include <stdexcept>

#include <nlohmann/json.hpp>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <s2sim/scenarios/scene_store.h>
#include <s2sim/sensors/sample_shard.h>
#include <s2sim/sim/atomic_file.h>
#include <s2sim/sim/input_error.h>
#include <s2sim/sim/json_input.h>
#include <s2sim/sim/version.h>

namespace s2sim::sensors {
namespace {

namespace fs = std::filesystem;
using nlohmann::ordered_json;

constexpr const char* kIndexFile = "index.json";
constexpr const char* kSpecFile = "export.json";

// What makes two exports the same: a folder holding one of another spec is refused, not mixed.
ordered_json spec_json(const DatasetExportSpec& spec, const DatasetSource& source,
                       std::size_t count) {
  ordered_json j;
  j["format"] = "s2sim-samples-export";
  j["features"] = std::string(feature_set_name(spec.features));
  j["split"] = source.split;
  j["split_hash"] = source.split_hash;
  j["rig"] = source.rig;
  j["every"] = spec.every;
  j["limit"] = spec.limit;
  j["num_samples"] = count;
  j["shard_size"] = spec.shard_size;
  j["camera_width_px"] = spec.resolution.camera_width_px;
  j["camera_height_px"] = spec.resolution.camera_height_px;
  j["tile_px"] = spec.resolution.tile_px;
  j["s2sim_version"] = s2sim::kVersion;
  return j;
}

// Makes `out` ready: new (created), or an earlier export of this spec. Throws otherwise.
void prepare_folder(const fs::path& out, const ordered_json& spec) {
  std::error_code ec;
  fs::create_directories(out, ec);
  if (ec || !fs::is_directory(out)) {
    throw InputError("--out " + out.string() + ": cannot create the folder" +
                     (ec ? ": " + ec.message() : ""));
  }
  const fs::path spec_file = out / kSpecFile;
  if (fs::exists(spec_file)) {
    const nlohmann::json earlier = json_input::parse_file(spec_file.string());
    for (const auto& [key, value] : spec.items()) {
      // The store's path is a record, not an identity: split_hash says which store it is.
      if (key == "split") continue;
      if (!earlier.contains(key) || earlier[key].dump() != value.dump()) {
        throw InputError("--out " + out.string() + ": holds an export with " + key + " " +
                         (earlier.contains(key) ? earlier[key].dump() : "unset") + ", not " +
                         value.dump() + "; export into another folder or delete this one");
      }
    }
    return;
  }
  if (!fs::is_empty(out)) {
    throw InputError("--out " + out.string() +
                     ": is neither empty nor an s2sim dataset export (no export.json)");
  }
  try {
    sim::write_file_atomically(spec_file.string(), spec.dump(2) + "\n");
  } catch (const std::exception& e) {
    throw InputError("--out " + out.string() + ": " + e.what());
  }
}

}  // namespace

std::vector<std::string> select_scenes(std::span<const std::string> tokens,
                                       const DatasetExportSpec& spec) {
  const std::size_t every = std::max<std::size_t>(spec.every, 1);
  std::vector<std::string> out;
  for (std::size_t i = 0; i < tokens.size(); i += every) {
    if (spec.limit && out.size() == spec.limit) break;
    out.push_back(tokens[i]);
  }
  return out;
}

DatasetExportReport export_dataset(const scenarios::SceneStore& store,
                                   std::span<const std::string> tokens, const MapOfScene& map_of,
                                   const SensorSettings& settings, const DatasetExportSpec& spec,
                                   const DatasetSource& source, const fs::path& out, int jobs,
                                   const std::function<void(std::size_t)>& progress) {
  if (spec.shard_size < 1) throw InputError("--shard-size: must be at least 1");
  const ordered_json spec_doc = spec_json(spec, source, tokens.size());
  prepare_folder(out, spec_doc);

  DatasetExportReport report;
  ordered_json shards = ordered_json::array();
  const std::size_t num_shards = (tokens.size() + spec.shard_size - 1) / spec.shard_size;
  tbb::task_arena arena(std::max(jobs, 1));
  for (std::size_t k = 0; k < num_shards; ++k) {
    const std::size_t begin = k * spec.shard_size;
    const std::size_t count = std::min(spec.shard_size, tokens.size() - begin);
    shards.push_back({{"file", shard_file_name(k)}, {"count", count}});
    report.samples += count;
    // A shard file exists only complete (written under a temporary name and renamed).
    if (fs::exists(out / shard_file_name(k))) {
      ++report.shards_kept;
      if (progress) progress(count);
      continue;
    }
    std::vector<TrainingSample> samples(count);
    arena.execute([&] {
      tbb::parallel_for(std::size_t{0}, count, [&](std::size_t i) {
        const scenarios::Scene scene = store.load(tokens[begin + i]);
        try {
          // Ego-MLP samples need no map: a split whose maps are elsewhere still exports.
          samples[i] = spec.features == FeatureSet::kEgoMlp
                           ? ego_sample(scene)
                           : training_sample(map_of(scene.map_name), scene, spec.features,
                                             spec.resolution, settings);
        } catch (const std::invalid_argument& e) {
          throw InputError(store.path() + ": " + e.what());
        }
        if (progress) progress(1);
      });
    });
    try {
      write_sample_shard(out, k, samples, spec.features, spec.resolution);
    } catch (const std::runtime_error& e) {
      if (dynamic_cast<const InputError*>(&e)) throw;
      throw InputError(std::string("--out: ") + e.what());
    }
    ++report.shards_written;
  }

  ordered_json index;
  index["format"] = "s2sim-samples";
  index["version"] = 1;
  index["features"] = std::string(feature_set_name(spec.features));
  index["num_poses"] = 8;
  index["interval_s"] = 0.5;
  index["num_samples"] = report.samples;
  index["shards"] = std::move(shards);
  ordered_json src = spec_doc;
  src.erase("format");
  src.erase("num_samples");
  index["source"] = std::move(src);
  try {
    sim::write_file_atomically((out / kIndexFile).string(), index.dump(2) + "\n");
  } catch (const std::exception& e) {
    throw InputError("--out " + out.string() + ": " + e.what());
  }
  return report;
}

}  // namespace s2sim::sensors
