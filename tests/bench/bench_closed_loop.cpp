// Closed-loop episode speed: simulated 0.1 s steps per second on one core, constant-velocity
// policy replanning every 0.5 s, `log`, `idm` and `sumo` agents, on the bundled navmini scenes
// (their own 5 s logs). Observation building is part of the loop and counted; the policy's own time
// is negligible. Scoring the episode is measured separately.
//   build/tests/bench/bench_closed_loop [--benchmark_filter=Idm]
// The store is <root>/scenarios/data/navmini.sqlite (root: $S2SIM_ROOT or the source tree; a
// worktree without the generated store can point S2SIM_ROOT at a checkout that has it).
#include <cstdio>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include <s2sim/closed_loop/episode_runner.h>
#include <s2sim/closed_loop/episode_scores.h>
#include <s2sim/closed_loop/episode_view.h>
#include <s2sim/closed_loop/sumo_agents.h>
#include <s2sim/maps/map_store.h>
#include <s2sim/policy/builtin_policies.h>
#include <s2sim/scenarios/scene_store.h>
#include <s2sim/scenarios/split_definition.h>
#include <s2sim/scoring/scene_preparation.h>

namespace s2sim::closed_loop {
namespace {

constexpr std::size_t kScenes = 40;

struct Fixture {
  std::map<std::string, std::unique_ptr<maps::LoadedMap>> maps;
  std::vector<scenarios::Scene> scenes;
  std::vector<scenarios::EpisodeLog> logs;
};

const Fixture& fixture() {
  static const Fixture f = [] {
    Fixture f;
    const auto store =
        scenarios::SceneStore::open(scenarios::s2sim_root() + "/scenarios/data/navmini.sqlite");
    for (const auto& summary : store.list()) {
      if (f.scenes.size() == kScenes) break;
      scenarios::Scene scene = store.load(summary.token);
      auto& map = f.maps[scene.map_name];
      if (!map) {
        map = std::make_unique<maps::LoadedMap>(
            maps::load_map(scenarios::MapSearchPath::defaults().find(scene.map_name)));
      }
      f.logs.push_back(scenarios::episode_log_of_scene(scene));
      f.scenes.push_back(std::move(scene));
    }
    std::size_t objects = 0;
    for (const auto& s : f.scenes) objects += s.objects.size();
    std::fprintf(stderr, "%zu scenes, %.1f objects per scene\n", f.scenes.size(),
                 static_cast<double>(objects) / static_cast<double>(f.scenes.size()));
    return f;
  }();
  return f;
}

void BM_Episode(benchmark::State& state, AgentsMode mode) {
  const Fixture& f = fixture();
  policy::PolicyConfig config = policy::PolicyConfig::parse({}, "constant_velocity");
  auto policy = policy::make_builtin_policy("constant_velocity", config);
  std::size_t i = 0;
  std::int64_t steps = 0;
  for (auto _ : state) {
    const scenarios::Scene& scene = f.scenes[i % f.scenes.size()];
    const scenarios::EpisodeLog& log = f.logs[i % f.logs.size()];
    const maps::Map& map = f.maps.at(scene.map_name)->map;
    ++i;
    auto agents =
        mode == AgentsMode::kLog
            ? make_log_agents(log)
            : make_idm_agents(log, map, ego_state_of_sample(log.ego[scenarios::kCurrentSample]));
    const Episode e = run_episode({&scene, &log, &map}, *policy, *agents, {});
    steps += e.num_steps();
    benchmark::DoNotOptimize(e.ego.back());
  }
  state.SetItemsProcessed(steps);
}
BENCHMARK_CAPTURE(BM_Episode, Log, AgentsMode::kLog)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Episode, Idm, AgentsMode::kIdm)->Unit(benchmark::kMillisecond);

// The navmini logs' SUMO configurations (their demand regenerated once per log).
const std::map<std::string, SumoAgentsConfig>& sumo_configs() {
  static const std::map<std::string, SumoAgentsConfig> configs = [] {
    const Fixture& f = fixture();
    const scenarios::SplitDefinition split =
        scenarios::load_split_definition(scenarios::split_definition_file("navmini"));
    std::map<std::string, SumoAgentsConfig> out;
    for (const scenarios::Scene& scene : f.scenes) {
      if (out.count(scene.log_name)) continue;
      for (const scenarios::LogSpec& log : split.logs) {
        if (log.name == scene.log_name) {
          out.emplace(log.name, sumo_agents_config(log, f.maps.at(scene.map_name)->map));
        }
      }
    }
    return out;
  }();
  return configs;
}

// `sumo` agents: SUMO restored at t0 and stepped with the ego injected. With `setup` the SUMO
// start (network load, restoring the scene) is timed too; without, only the episode's steps.
void BM_SumoEpisode(benchmark::State& state, bool setup) {
  const Fixture& f = fixture();
  const auto& configs = sumo_configs();
  policy::PolicyConfig config = policy::PolicyConfig::parse({}, "constant_velocity");
  auto policy = policy::make_builtin_policy("constant_velocity", config);
  std::size_t i = 0;
  std::int64_t steps = 0;
  for (auto _ : state) {
    const scenarios::Scene& scene = f.scenes[i % f.scenes.size()];
    const scenarios::EpisodeLog& log = f.logs[i % f.logs.size()];
    const maps::Map& map = f.maps.at(scene.map_name)->map;
    ++i;
    if (!setup) state.PauseTiming();
    auto agents = make_sumo_agents(scene, log, map, configs.at(scene.log_name));
    if (!setup) state.ResumeTiming();
    const Episode e = run_episode({&scene, &log, &map}, *policy, *agents, {});
    steps += e.num_steps();
    benchmark::DoNotOptimize(e.ego.back());
    if (!setup) state.PauseTiming();
    agents.reset();
    if (!setup) state.ResumeTiming();
  }
  state.SetItemsProcessed(steps);
}
BENCHMARK_CAPTURE(BM_SumoEpisode, WithSetup, true)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_SumoEpisode, StepsOnly, false)->Unit(benchmark::kMillisecond);

void BM_ScoreEpisode(benchmark::State& state) {
  const Fixture& f = fixture();
  policy::PolicyConfig config = policy::PolicyConfig::parse({}, "constant_velocity");
  auto policy = policy::make_builtin_policy("constant_velocity", config);
  std::vector<Episode> episodes;
  std::vector<scoring::PreparedScene> prepared;
  for (std::size_t s = 0; s < f.scenes.size(); ++s) {
    const maps::Map& map = f.maps.at(f.scenes[s].map_name)->map;
    auto agents = make_log_agents(f.logs[s]);
    episodes.push_back(run_episode({&f.scenes[s], &f.logs[s], &map}, *policy, *agents, {}));
    prepared.push_back(scoring::prepare_scene(f.scenes[s], map, scoring::ScorerVersion::kNavsimV1));
  }
  std::size_t i = 0;
  std::int64_t steps = 0;
  for (auto _ : state) {
    const std::size_t s = i++ % episodes.size();
    const maps::Map& map = f.maps.at(f.scenes[s].map_name)->map;
    benchmark::DoNotOptimize(score_episode(episodes[s], {&map, &f.logs[s], &prepared[s]}));
    steps += episodes[s].num_steps();
  }
  state.SetItemsProcessed(steps);
}
BENCHMARK(BM_ScoreEpisode)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace s2sim::closed_loop

BENCHMARK_MAIN();
