// Cost of turning a stored scene into NAVSIM's metric cache (prepare_scene: route correction,
// centreline, drivable map, GT interpolation, red lights, PDM-Closed), on scenes mined from one
// SUMO log per map, cycling through them.
//   build/tests/bench/bench_scene_preparation [--benchmark_filter=urban_grid]
#include <cstdio>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include <s2sim/maps/map_store.h>
#include <s2sim/scenarios/split_definition.h>
#include <s2sim/scenarios/split_generation.h>
#include <s2sim/scoring/scene_preparation.h>
#include <s2sim/scoring/scene_scorer.h>
#include <s2sim/sim/input_error.h>

namespace s2sim::scoring {
namespace {

struct MapScenes {
  std::unique_ptr<maps::LoadedMap> map;
  std::vector<scenarios::Scene> scenes;
};

// One 90 s log per map, mined as a split would be (the first call runs SUMO).
const MapScenes& scenes_on(const std::string& map_name) {
  static std::map<std::string, MapScenes> cache;
  auto it = cache.find(map_name);
  if (it != cache.end()) return it->second;
  const std::string net = scenarios::MapSearchPath::defaults().find(map_name);
  if (net.empty()) throw std::runtime_error("no map " + map_name);
  scenarios::LogSpec log;
  log.name = map_name + "-s5";
  log.map_name = map_name;
  log.net_file = net;
  log.seed = 5;
  log.duration_s = 90.0;
  scenarios::MiningSettings mining;
  mining.warmup_s = 40.0;
  MapScenes m;
  m.map = std::make_unique<maps::LoadedMap>(maps::load_map(net));
  // Only the scenes a split could keep: the difficulty filter drops unpreparable ones.
  std::size_t unpreparable = 0;
  for (scenarios::Scene& scene : scenarios::generate_log_scenes(log, mining)) {
    try {
      prepare_scene(scene, m.map->map, ScorerVersion::kNavsimV1);
      m.scenes.push_back(std::move(scene));
    } catch (const InputError&) {
      ++unpreparable;
    }
  }
  std::fprintf(stderr, "%s: %zu scenes (%zu unpreparable left out)\n", map_name.c_str(),
               m.scenes.size(), unpreparable);
  return cache.emplace(map_name, std::move(m)).first->second;
}

void BM_PrepareScene(benchmark::State& state, const std::string& map_name) {
  const MapScenes& m = scenes_on(map_name);
  if (m.scenes.empty()) {
    state.SkipWithError("no scenes mined on this map");
    return;
  }
  const auto version = static_cast<ScorerVersion>(state.range(0));
  std::size_t i = 0;
  for (auto _ : state) {
    const PreparedScene p = prepare_scene(m.scenes[i++ % m.scenes.size()], m.map->map, version);
    benchmark::DoNotOptimize(p.context.pdm_closed_trajectory.data());
  }
  state.counters["scenes"] = static_cast<double>(m.scenes.size());
}

// prepare_scene with PDM-Closed's trajectory already known (a warm `rescore --reference-cache`):
// everything but the planning.
void BM_PrepareSceneKnownReference(benchmark::State& state, const std::string& map_name) {
  const MapScenes& m = scenes_on(map_name);
  if (m.scenes.empty()) {
    state.SkipWithError("no scenes mined on this map");
    return;
  }
  const auto version = static_cast<ScorerVersion>(state.range(0));
  std::vector<std::vector<sim::Pose2>> references;
  for (const scenarios::Scene& scene : m.scenes) {
    references.push_back(prepare_scene(scene, m.map->map, version).context.pdm_closed_trajectory);
  }
  std::size_t i = 0;
  for (auto _ : state) {
    const std::size_t k = i++ % m.scenes.size();
    const PreparedScene p = prepare_scene(m.scenes[k], m.map->map, version, references[k]);
    benchmark::DoNotOptimize(p.context.pdm_closed_trajectory.data());
  }
}

// What an evaluation pays per scene and submission: preparation, the scorer's own setup
// (PDM-Closed's reference rolled out and scored, the human pass in v2) and one submission.
void BM_PrepareAndScoreOne(benchmark::State& state, const std::string& map_name) {
  const MapScenes& m = scenes_on(map_name);
  if (m.scenes.empty()) {
    state.SkipWithError("no scenes mined on this map");
    return;
  }
  const auto version = static_cast<ScorerVersion>(state.range(0));
  std::size_t i = 0;
  for (auto _ : state) {
    const PreparedScene p = prepare_scene(m.scenes[i++ % m.scenes.size()], m.map->map, version);
    const SceneScorer scorer(p.context, version, p.drivable_map, p.context.pdm_closed_trajectory);
    benchmark::DoNotOptimize(scorer.score(p.context.human_trajectory).final.score);
  }
}

void register_all() {
  for (const char* name : {"grid3", "random60", "lust_city_centre", "urban_grid", "arterial",
                           "roundabouts", "highway"}) {
    if (scenarios::MapSearchPath::defaults().find(name).empty()) continue;
    benchmark::RegisterBenchmark((std::string("BM_PrepareScene/") + name).c_str(), BM_PrepareScene,
                                 std::string(name))
        ->Arg(0)
        ->Arg(1)
        ->Unit(benchmark::kMicrosecond);
    benchmark::RegisterBenchmark((std::string("BM_PrepareSceneKnownReference/") + name).c_str(),
                                 BM_PrepareSceneKnownReference, std::string(name))
        ->Arg(0)
        ->Arg(1)
        ->Unit(benchmark::kMicrosecond);
    benchmark::RegisterBenchmark((std::string("BM_PrepareAndScoreOne/") + name).c_str(),
                                 BM_PrepareAndScoreOne, std::string(name))
        ->Arg(0)
        ->Arg(1)
        ->Unit(benchmark::kMicrosecond);
  }
}

}  // namespace
}  // namespace s2sim::scoring

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  s2sim::scoring::register_all();
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
