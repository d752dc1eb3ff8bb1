// `s2sim scenes ...`: generate splits from SUMO traffic, inspect scene stores, export and import
// scenes as JSON. Formats: docs/formats.md ("Scene store", "Scene JSON"); docs/scenes.md.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <thread>

#include <unistd.h>

#include <s2sim/scenarios/episode_generation.h>
#include <s2sim/scenarios/episode_store.h>
#include <s2sim/scenarios/scene.h>
#include <s2sim/scenarios/scene_json.h>
#include <s2sim/scenarios/scene_sequence.h>
#include <s2sim/scenarios/scene_store.h>
#include <s2sim/scenarios/split_definition.h>
#include <s2sim/scenarios/split_generation.h>
#include <s2sim/scenarios/split_store.h>
#include <s2sim/scoring/scene_difficulty.h>
#include <s2sim/sim/atomic_file.h>
#include <s2sim/sim/input_error.h>

#include "commands.h"
#include "option_checks.h"
#include "standard_output.h"

namespace s2sim::app {
namespace {

namespace sc = scenarios;
namespace fs = std::filesystem;

struct StoreArgs {
  std::string split;
  std::string data_dir;
};

std::string store_path(const StoreArgs& a) {
  return scenarios::split_store_path(a.split, a.data_dir);
}

void add_store_options(CLI::App* cmd, StoreArgs& a) {
  cmd->add_option("split", a.split, "Split name, .yaml definition or .sqlite store")->required();
  cmd->add_option("--data", a.data_dir,
                  "Directory of the scene stores (default: scenarios/data in the source tree)");
}

std::string seconds(std::int64_t us) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.1f", static_cast<double>(us) / 1e6);
  return buffer;
}

void generate(const std::string& split_arg, int jobs, const std::string& out_dir, bool quiet,
              bool force) {
  const std::string file = sc::split_definition_file(split_arg);
  const sc::SplitDefinition def = sc::load_split_definition(file);
  sc::GenerationOptions options;
  options.jobs =
      jobs > 0 ? jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  options.output_file = sc::default_store_file(def.name, out_dir);
  options.replace_existing = force;
  options.progress = !quiet && ::isatty(2);
  if (def.difficulty) {
    options.filter =
        scoring::difficulty_filter_stage(scoring::difficulty_thresholds(*def.difficulty));
  }
  std::printf("generating %s: %zu logs, target %zu scenes, %d worker processes\n", def.name.c_str(),
              def.logs.size(), def.target_scenes, options.jobs);
  std::fflush(stdout);
  const sc::GenerationReport r = sc::generate_split(def, options);
  std::printf("%s: %zu scenes from %zu logs in %.1f s (%.0f scenes/s mined)\n",
              options.output_file.c_str(), r.scenes, r.logs, r.seconds,
              r.seconds > 0 ? static_cast<double>(r.counts.kept) / r.seconds : 0.0);
  std::printf(
      "candidates %zu: kept %zu, ego not moving %zu, teleport/collision %zu, off the "
      "drivable area %zu, hits a static object %zu\n",
      r.counts.candidates, r.counts.kept, r.counts.not_moving, r.counts.incident,
      r.counts.off_drivable, r.counts.hits_static);
  if (def.difficulty) {
    const auto dropped = [&](const char* rule) {
      const auto it = r.dropped_by_rule.find(rule);
      return it == r.dropped_by_rule.end() ? std::size_t{0} : it->second;
    };
    std::printf(
        "difficulty filtering (%s): dropped %zu where the human scores below %.2f, %zu where "
        "constant velocity scores above %.2f, %zu that cannot be prepared; %zu pass\n",
        def.difficulty->scorer.c_str(), dropped("human_fails"), def.difficulty->min_human_score,
        dropped("trivial"), def.difficulty->max_constant_velocity_score, dropped("unpreparable"),
        r.mined);
  }
  if (r.mined < def.target_scenes) {
    std::printf("warning: only %zu scenes passed the filters (target %zu)\n", r.mined,
                def.target_scenes);
  }
  std::printf("hash: %s\n", r.split_hash.c_str());
}

void list(const StoreArgs& a) {
  const sc::SceneStore store = sc::SceneStore::open(store_path(a));
  std::printf("%-16s  %-24s  %8s  %-8s  %6s  %7s\n", "token", "log", "t0_s", "command", "v_mps",
              "objects");
  for (const sc::SceneSummary& s : store.list()) {
    std::printf("%-16s  %-24s  %8s  %-8s  %6.2f  %7d\n", s.token.c_str(), s.log_name.c_str(),
                seconds(s.t0_us).c_str(),
                std::string(sc::driving_command_name(s.driving_command)).c_str(), s.ego_speed_mps,
                s.num_objects);
  }
}

// The store's generation counts as the filter funnel: mining, difficulty filtering, selection.
void print_generation_counts(const std::string& text, std::size_t stored) {
  if (text.empty()) return;  // a store written before the counts were recorded
  std::map<std::string, std::size_t> c;
  std::istringstream in(text);
  std::string item;
  while (in >> item) {
    const auto eq = item.find('=');
    if (eq == std::string::npos) continue;
    c[item.substr(0, eq)] = static_cast<std::size_t>(std::stoull(item.substr(eq + 1)));
  }
  std::printf("generation: %zu candidate scenes\n", c["candidates"]);
  std::printf(
      "  dropped by mining: ego not moving %zu, teleport/collision %zu, off the drivable "
      "area %zu, hits a static object %zu\n",
      c["not_moving"], c["incident"], c["off_drivable"], c["hits_static"]);
  if (c.count("dropped.human_fails") || c.count("dropped.trivial") ||
      c.count("dropped.unpreparable")) {
    std::printf(
        "  dropped by difficulty filtering: human fails %zu, trivial for constant velocity "
        "%zu, cannot be prepared %zu\n",
        c["dropped.human_fails"], c["dropped.trivial"], c["dropped.unpreparable"]);
  }
  std::printf("  passed %zu, selected %zu\n", c["passed"], stored);
}

void stats(const StoreArgs& a) {
  const std::string path = store_path(a);
  const sc::SceneStore store = sc::SceneStore::open(path);
  const auto rows = store.list();
  const sc::StoreMetadata& m = store.metadata();
  std::printf("%s: split %s\n", path.c_str(), m.split_name.c_str());
  std::printf("%zu scenes\n", rows.size());
  std::printf("hash: %s\n", m.split_hash.c_str());
  std::printf("definition: %s\ns2sim: %s, %s\n", m.definition_hash.c_str(), m.s2sim_version.c_str(),
              m.sumo_version.c_str());
  print_generation_counts(m.generation_counts, rows.size());
  std::map<std::string, std::size_t> maps, logs;
  std::array<std::size_t, 4> commands{};
  std::array<std::size_t, static_cast<int>(sc::ObjectType::kNumTypes)> types{};
  constexpr std::array<double, 8> kEdges = {0, 1, 3, 6, 9, 12, 15, 20};
  std::array<std::size_t, kEdges.size()> speeds{};
  for (const auto& r : rows) {
    ++maps[r.map_name];
    ++logs[r.log_name];
    ++commands[static_cast<std::size_t>(r.driving_command)];
    std::size_t bin = 0;
    while (bin + 1 < kEdges.size() && r.ego_speed_mps >= kEdges[bin + 1]) ++bin;
    ++speeds[bin];
  }
  // Object types and signals need the scenes themselves.
  std::size_t red_at_t0 = 0, with_parked = 0;
  for (const auto& r : rows) {
    const sc::Scene scene = store.load(r.token);
    with_parked +=
        std::any_of(scene.vehicles_at_t0.begin(), scene.vehicles_at_t0.end(),
                    [](const sc::VehicleAtT0& v) { return v.parking && v.parking->parked_at_t0; });
    for (const auto& o : scene.objects) ++types[static_cast<std::size_t>(o.type)];
    red_at_t0 +=
        std::any_of(scene.traffic_lights.begin(), scene.traffic_lights.end(),
                    [](const sc::TrafficLightTrack& t) { return t.red[sc::kCurrentSample]; });
  }
  const std::size_t with_predecessor = sc::scenes_with_predecessor(rows);
  const auto share = [&](std::size_t n) {
    return rows.empty() ? 0.0 : 100.0 * static_cast<double>(n) / static_cast<double>(rows.size());
  };
  std::printf("with a scene 0.5 s earlier (same log and ego): %zu (%.1f%%)\n", with_predecessor,
              share(with_predecessor));
  std::printf("with a red lane connector near the ego at t0: %zu (%.1f%%)\n", red_at_t0,
              share(red_at_t0));
  std::printf("with a parked vehicle near the ego at t0: %zu (%.1f%%)\n", with_parked,
              share(with_parked));
  std::printf("logs: %zu\nmaps:\n", logs.size());
  for (const auto& [name, count] : maps) std::printf("  %-24s %8zu\n", name.c_str(), count);
  std::printf("driving commands:\n");
  for (std::size_t c = 0; c < commands.size(); ++c) {
    std::printf("  %-24s %8zu\n",
                std::string(sc::driving_command_name(static_cast<sc::DrivingCommand>(c))).c_str(),
                commands[c]);
  }
  std::printf("object tracks by type:\n");
  for (std::size_t t = 0; t < types.size(); ++t) {
    std::printf("  %-24s %8zu\n",
                std::string(sc::object_type_name(static_cast<sc::ObjectType>(t))).c_str(),
                types[t]);
  }
  std::printf("ego speed at t0 (m/s):\n");
  const std::size_t peak =
      std::max<std::size_t>(1, *std::max_element(speeds.begin(), speeds.end()));
  for (std::size_t b = 0; b < kEdges.size(); ++b) {
    char label[32];
    if (b + 1 < kEdges.size()) {
      std::snprintf(label, sizeof label, "[%g, %g)", kEdges[b], kEdges[b + 1]);
    } else {
      std::snprintf(label, sizeof label, ">= %g", kEdges[b]);
    }
    std::printf("  %-10s %8zu  %s\n", label, speeds[b],
                std::string(40 * speeds[b] / peak, '#').c_str());
  }
}

void show(const StoreArgs& a, const std::string& token) {
  const sc::SceneStore store = sc::SceneStore::open(store_path(a));
  const sc::Scene s = store.load(token);
  const sc::EgoSample& e = s.ego[sc::kCurrentSample];
  std::printf("scene %s\n", s.token.c_str());
  std::printf("  log %s, map %s, ego %s, t0 %s s (%lld us)\n", s.log_name.c_str(),
              s.map_name.c_str(), s.ego_vehicle_id.c_str(), seconds(s.t0_us).c_str(),
              static_cast<long long>(s.t0_us));
  std::printf("  command %s\n", std::string(sc::driving_command_name(s.driving_command)).c_str());
  std::printf("  ego at t0: x %.3f  y %.3f  heading %.4f rad  vx %.3f  ax %.3f  ay %.3f\n", e.x,
              e.y, e.heading, e.vx, e.ax, e.ay);
  std::printf("  ego lane %s at %.2f m, SUMO type %s\n", s.ego_at_t0.lane_id.c_str(),
              s.ego_at_t0.lane_position_m, s.ego_at_t0.sumo_type.c_str());
  std::printf("  human future (t0 frame, 0.5 s .. 4 s):\n");
  for (const auto& p : sc::human_future(s)) {
    std::printf("    %8.3f %8.3f %8.4f\n", p.x, p.y, p.heading);
  }
  std::map<std::string, std::size_t> types;
  for (const auto& o : s.objects) ++types[std::string(sc::object_type_name(o.type))];
  std::printf("  objects: %zu", s.objects.size());
  for (const auto& [t, n] : types) std::printf(", %s %zu", t.c_str(), n);
  std::printf("\n  present at t0: %zu\n", sc::objects_at(s, sc::kCurrentSample).size());
  std::size_t red = 0;
  for (const auto& tl : s.traffic_lights) red += tl.red[sc::kCurrentSample] ? 1 : 0;
  std::printf("  traffic-light connectors: %zu (%zu red at t0)\n", s.traffic_lights.size(), red);
  std::printf("  route: %zu roadblocks:", s.route_roadblock_ids.size());
  for (std::size_t i = 0; i < std::min<std::size_t>(8, s.route_roadblock_ids.size()); ++i) {
    std::printf(" %s", s.route_roadblock_ids[i].c_str());
  }
  std::printf("%s\n", s.route_roadblock_ids.size() > 8 ? " ..." : "");
  const auto parked = std::count_if(s.vehicles_at_t0.begin(), s.vehicles_at_t0.end(),
                                    [](const sc::VehicleAtT0& v) { return v.parking.has_value(); });
  std::printf("  for re-simulation: %zu vehicles (%zu with a parking stop), %zu pedestrians\n",
              s.vehicles_at_t0.size(), static_cast<std::size_t>(parked),
              s.pedestrians_at_t0.size());
}

void export_json(const StoreArgs& a, const std::string& token, const std::string& out) {
  if (out != "-") sim::refuse_output_over_input("--output", out, "split store", store_path(a));
  const sc::SceneStore store = sc::SceneStore::open(store_path(a));
  const std::string text = sc::scene_to_json_text(store.load(token));
  if (out.empty() || out == "-") {
    write_standard_output(text);
  } else {
    sim::write_file_atomically(out, text);
  }
}

void import_json(const std::string& file, const StoreArgs& a) {
  const sc::Scene scene = sc::read_scene_json_file(file);
  const std::string path = store_path(a);
  const bool replaced = sc::SceneStore::open(path).contains(scene.token);
  const std::string hash = sc::import_scene(path, scene);
  std::printf("%s scene %s in %s\nhash: %s\n", replaced ? "replaced" : "added", scene.token.c_str(),
              path.c_str(), hash.c_str());
}

struct EpisodesArgs {
  StoreArgs store;
  double horizon_s = 15.0;
  int jobs = 0;
  std::string out;
  bool quiet = false;
  bool force = false;
};

// Re-runs the logs of a stored split and stores every scene's episode log beside it.
void episodes(const EpisodesArgs& a) {
  const std::string store_file = store_path(a.store);
  const std::string split_name = sc::SceneStore::open(store_file).metadata().split_name;
  // The definition the store came from: the one named, else the store's split by name.
  const std::string yaml =
      sc::split_definition_file(a.store.split.ends_with(".yaml") ? a.store.split : split_name);
  const sc::SplitDefinition def = sc::load_split_definition(yaml);
  sc::EpisodeGenerationOptions options;
  options.horizon_s = a.horizon_s;
  options.jobs =
      a.jobs > 0 ? a.jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  options.output_file = a.out.empty() ? sc::default_episode_store_file(store_file) : a.out;
  options.replace_existing = a.force;
  options.progress = !a.quiet && ::isatty(2);
  std::printf("episode logs of %s (%s): horizon %.1f s, %d worker processes\n", def.name.c_str(),
              store_file.c_str(), options.horizon_s, options.jobs);
  std::fflush(stdout);
  const sc::EpisodeGenerationReport r = sc::generate_episode_logs(store_file, def, options);
  std::printf(
      "%s: %zu episodes from %zu logs in %.1f s, %.1f MB; mean horizon %.2f s, %zu shorter than "
      "%.1f s (the ego's track ends)\n",
      options.output_file.c_str(), r.episodes, r.logs, r.seconds,
      static_cast<double>(r.file_bytes) / 1e6, r.mean_horizon_s, r.shorter_than_horizon,
      options.horizon_s);
}

}  // namespace

void add_scenes_command(CLI::App& app) {
  CLI::App* scenes = app.add_subcommand("scenes", "Generate and inspect scene splits");
  scenes->require_subcommand(1);

  auto gen = std::make_shared<std::tuple<std::string, int, std::string, bool, bool>>("", 0, "",
                                                                                     false, false);
  CLI::App* g = scenes->add_subcommand("generate", "Generate a split from SUMO traffic");
  g->add_option("--split", std::get<0>(*gen), "Split name or .yaml definition")->required();
  g->add_option("--jobs,-j", std::get<1>(*gen), "Worker processes (default 0: one per core)")
      ->check(whole_in(0, 4096));
  g->add_option("--out", std::get<2>(*gen),
                "Output directory (default: scenarios/data in the source tree)");
  g->add_flag("--quiet,-q", std::get<3>(*gen), "No progress line");
  g->add_flag("--force", std::get<4>(*gen),
              "Replace an existing store of the split (its scenes, also imported ones, are lost)");
  g->callback([gen] {
    generate(std::get<0>(*gen), std::get<1>(*gen), std::get<2>(*gen), std::get<3>(*gen),
             std::get<4>(*gen));
  });

  auto ep = std::make_shared<EpisodesArgs>();
  CLI::App* epc = scenes->add_subcommand(
      "episodes", "Store every scene's log past its 5 s (closed-loop episodes) beside the split");
  epc->add_option("--split", ep->store.split, "Split name, .yaml definition or .sqlite store")
      ->required();
  epc->add_option("--data", ep->store.data_dir,
                  "Directory of the scene stores (default: scenarios/data in the source tree)");
  epc->add_option("--horizon", ep->horizon_s, "Seconds after t0 (default 15, at least 5)")
      ->check(CLI::Range(5.0, 3600.0));
  epc->add_option("--jobs,-j", ep->jobs, "Worker processes (default 0: one per core)")
      ->check(whole_in(0, 4096));
  epc->add_option("--out", ep->out,
                  "Episode store file (default: <store>.episodes.sqlite beside the scene store)");
  epc->add_flag("--quiet,-q", ep->quiet, "No progress line");
  epc->add_flag("--force", ep->force, "Replace an existing episode store");
  epc->callback([ep] { episodes(*ep); });

  auto list_args = std::make_shared<StoreArgs>();
  CLI::App* l = scenes->add_subcommand("list", "List the scenes of a split");
  add_store_options(l, *list_args);
  l->callback([list_args] { list(*list_args); });

  auto stats_args = std::make_shared<StoreArgs>();
  CLI::App* st = scenes->add_subcommand("stats", "Counts, hash and histograms of a split");
  add_store_options(st, *stats_args);
  st->callback([stats_args] { stats(*stats_args); });

  auto show_args = std::make_shared<std::pair<StoreArgs, std::string>>();
  CLI::App* sh = scenes->add_subcommand("show", "Summary of one scene");
  add_store_options(sh, show_args->first);
  sh->add_option("token", show_args->second, "Scene token")->required();
  sh->callback([show_args] { show(show_args->first, show_args->second); });

  struct ExportArgs {
    StoreArgs store;
    std::string token;
    bool json = false;
    std::string out;
  };
  auto ex = std::make_shared<ExportArgs>();
  CLI::App* e = scenes->add_subcommand("export", "Write one scene as JSON");
  add_store_options(e, ex->store);
  e->add_option("token", ex->token, "Scene token")->required();
  e->add_flag("--json", ex->json, "JSON output (the only format)")->required();
  e->add_option("--output,-o", ex->out, "Output file (default: standard output)");
  e->callback([ex] { export_json(ex->store, ex->token, ex->out); });

  auto im = std::make_shared<std::pair<std::string, StoreArgs>>();
  CLI::App* i = scenes->add_subcommand("import", "Add or replace a scene from a JSON file");
  i->add_option("file", im->first, "Scene JSON file")->required();
  i->add_option("--into", im->second.split, "Split name or .sqlite store")->required();
  i->add_option("--data", im->second.data_dir, "Directory of the scene stores");
  i->callback([im] { import_json(im->first, im->second); });

  add_export_case_command(*scenes);
}

}  // namespace s2sim::app
