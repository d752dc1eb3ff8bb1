// `s2sim dataset export`: a split's scenes as training samples in the sample format
// (docs/models.md), for one model's feature set and input resolution.

#include <cstdio>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include <CLI/CLI.hpp>

#include <s2sim/eval/progress_meter.h>
#include <s2sim/scenarios/scene_store.h>
#include <s2sim/scenarios/split_store.h>
#include <s2sim/scoring/scene_maps.h>
#include <s2sim/sensors/dataset_export.h>
#include <s2sim/sensors/model_inputs.h>
#include <s2sim/sim/input_error.h>

#include "commands.h"
#include "option_checks.h"

namespace s2sim::app {
namespace {

struct DatasetArgs {
  std::string split;
  std::string data_dir;
  std::string features;
  std::string config;
  std::string resolution;
  std::string rig = "nuplan";
  std::string out;
  int jobs = 0;
  std::size_t limit = 0;
  std::size_t every = 1;
  std::size_t shard_size = 64;
  bool quiet = false;
};

sensors::DatasetExportSpec spec_of(const DatasetArgs& a) {
  sensors::DatasetExportSpec spec;
  if (!a.config.empty()) {
    const sensors::ModelInputs in = sensors::model_inputs_of_config(a.config);
    spec.features = in.features;
    spec.resolution = in.resolution;
  }
  if (!a.features.empty()) {
    const auto f = sensors::parse_feature_set(a.features);
    if (!f) {
      throw InputError("--features '" + a.features + "': unknown (ego_mlp, transfuser, s2vla)");
    }
    if (!a.config.empty() && *f != spec.features) {
      throw InputError("--features " + a.features + ": --config " + a.config + " needs " +
                       std::string(sensors::feature_set_name(spec.features)));
    }
    spec.features = *f;
  } else if (a.config.empty()) {
    throw InputError("--features or --config: one is needed");
  }
  if (!a.resolution.empty()) {
    spec.resolution = sensors::parse_resolution(a.resolution, spec.features, spec.resolution);
  }
  spec.every = a.every;
  spec.limit = a.limit;
  spec.shard_size = a.shard_size;
  return spec;
}

void run_export(const DatasetArgs& a) {
  const sensors::DatasetExportSpec spec = spec_of(a);
  const std::string store_path = scenarios::split_store_path(a.split, a.data_dir);
  if (const std::string w = scenarios::outdated_store_warning(a.split, store_path); !w.empty()) {
    std::fprintf(stderr, "s2sim: %s\n", w.c_str());
  }
  const scenarios::SceneStore store = scenarios::SceneStore::open(store_path);
  sensors::SensorSettings settings;
  if (spec.features != sensors::FeatureSet::kEgoMlp) {
    try {
      settings.rig = sensors::resolve_camera_rig(a.rig);
    } catch (const std::exception& e) {
      throw InputError(std::string("--rig: ") + e.what());
    }
  }
  std::vector<std::string> tokens;
  for (const scenarios::SceneSummary& s : store.list()) tokens.push_back(s.token);
  tokens = sensors::select_scenes(tokens, spec);
  if (tokens.empty()) throw InputError(store_path + ": no scenes to export");

  scoring::SceneMaps maps;
  const sensors::MapOfScene map_of = [&maps](const std::string& name) -> const maps::Map& {
    return maps.get(name);
  };
  const sensors::DatasetSource source{a.split, store.metadata().split_hash, settings.rig.name};
  const int jobs =
      a.jobs > 0 ? a.jobs : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  // Made at the first sample, so that a refused --out prints only its error.
  std::unique_ptr<eval::ProgressMeter> meter;
  std::once_flag meter_made;
  const auto progress = [&](std::size_t n) {
    std::call_once(meter_made, [&] {
      meter = std::make_unique<eval::ProgressMeter>(
          "export " + std::string(sensors::feature_set_name(spec.features)), tokens.size(),
          a.quiet ? eval::ProgressMeter::Style::kNone : eval::ProgressMeter::automatic());
    });
    meter->advance(n);
  };
  const sensors::DatasetExportReport r =
      sensors::export_dataset(store, tokens, map_of, settings, spec, source, a.out, jobs, progress);
  if (meter) meter->finish();
  if (!a.quiet) {
    std::printf("%zu samples in %s: %zu shards written, %zu kept from an earlier export\n",
                r.samples, a.out.c_str(), r.shards_written, r.shards_kept);
  }
}

}  // namespace

void add_dataset_command(CLI::App& app) {
  auto a = std::make_shared<DatasetArgs>();
  CLI::App* dataset = app.add_subcommand("dataset", "Training data from scene stores");
  dataset->require_subcommand(1);
  CLI::App* cmd = dataset->add_subcommand(
      "export", "Write a split's scenes as training samples (docs/models.md, Sample format)");
  cmd->add_option("--split", a->split, "Split name, .yaml definition or .sqlite store")->required();
  cmd->add_option("--data", a->data_dir, "Directory of the scene stores (default: scenarios/data)");
  cmd->add_option("--features", a->features, "ego_mlp, transfuser or s2vla");
  cmd->add_option("--config", a->config,
                  "A training config (python/s2sim/train/configs/*.json): its model's feature set "
                  "and input resolution");
  cmd->add_option("--resolution", a->resolution,
                  "TransFuser camera WIDTHxHEIGHT (default 1024x256) or S2-VLA tile side (448; "
                  "112 for s2vla-tiny)");
  cmd->add_option("--rig", a->rig, "Camera rig: nuplan (default), wide_front or a rig YAML file");
  cmd->add_option("--out,-o", a->out, "Sample folder (resumed when it holds this export)")
      ->required();
  cmd->add_option("--jobs,-j", a->jobs, "Threads (default 0: one per core)")
      ->check(whole_in(0, 4096));
  cmd->add_option("--limit", a->limit, "At most N scenes (after --every)")
      ->check(whole_in(1, INT64_MAX));
  cmd->add_option("--every", a->every, "Every K-th scene of the store (default 1)")
      ->check(whole_in(1, INT64_MAX));
  cmd->add_option("--shard-size", a->shard_size, "Samples per shard (default 64)")
      ->check(whole_in(1, 1 << 20));
  cmd->add_flag("--quiet,-q", a->quiet, "No progress and no summary line");
  cmd->callback([a] { run_export(*a); });
}

}  // namespace s2sim::app
