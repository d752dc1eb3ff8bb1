#include "s2sim/scenarios/split_definition.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <set>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include <s2sim/maps/map_name.h>
#include <s2sim/scenarios/traffic_run.h>
#include <s2sim/sim/content_hash.h>
#include <s2sim/sim/input_error.h>

#ifndef S2SIM_SOURCE_ROOT
#define S2SIM_SOURCE_ROOT "."
#endif

namespace s2sim::scenarios {
namespace {

namespace fs = std::filesystem;

class YamlReader {
 public:
  explicit YamlReader(std::string file) : file_(std::move(file)) {}

  [[noreturn]] void fail(const YAML::Node& node, const std::string& key,
                         const std::string& what) const {
    std::string where = file_;
    if (node.IsDefined() && node.Mark().line >= 0)
      where += ":" + std::to_string(node.Mark().line + 1);
    throw InputError(where + ": " + key + ": " + what);
  }

  void check_keys(const YAML::Node& map, const std::string& path,
                  std::initializer_list<const char*> allowed) const {
    if (!map.IsMap()) fail(map, path.empty() ? "(top level)" : path, "expected a mapping");
    for (const auto& item : map) {
      // A YAML key may itself be a list or mapping ("? [a]: 1"); ours are names.
      if (!item.first.IsScalar()) {
        fail(item.first, path.empty() ? "(top level)" : path, "a key must be a plain name");
      }
      const std::string key = item.first.as<std::string>();
      bool known = false;
      for (const char* a : allowed) known = known || key == a;
      if (!known) {
        std::string list;
        for (const char* a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
        fail(item.first, join(path, key), "unknown key (known: " + list + ")");
      }
    }
  }

  static std::string join(const std::string& path, const std::string& key) {
    return path.empty() ? key : path + "." + key;
  }

  std::string text(const YAML::Node& map, const std::string& path, const char* key, bool required,
                   const std::string& fallback = "") const {
    const YAML::Node v = map[key];
    if (!v) {
      if (required) fail(map, join(path, key), "missing");
      return fallback;
    }
    if (!v.IsScalar()) fail(v, join(path, key), "expected a string");
    return v.as<std::string>();
  }

  double number(const YAML::Node& map, const std::string& path, const char* key,
                std::optional<double> fallback, double lo, double hi) const {
    const YAML::Node v = map[key];
    if (!v) {
      if (!fallback) fail(map, join(path, key), "missing");
      return *fallback;
    }
    double d = 0.0;
    try {
      d = v.as<double>();
    } catch (const YAML::Exception&) {
      fail(v, join(path, key), "expected a number, got \"" + v.as<std::string>("") + "\"");
    }
    if (!std::isfinite(d) || d < lo || d > hi) {
      std::ostringstream range;
      range << "out of range [" << lo << ", " << hi << "]";
      fail(v, join(path, key), range.str());
    }
    return d;
  }

  std::uint64_t integer(const YAML::Node& v, const std::string& path) const {
    try {
      const long long i = v.as<long long>();
      if (i < 0) fail(v, path, "expected a non-negative integer");
      return static_cast<std::uint64_t>(i);
    } catch (const YAML::Exception&) {
      fail(v, path, "expected an integer, got \"" + v.as<std::string>("") + "\"");
    }
  }

  // `seeds: [1, 2, 5]` or `seeds: "1-40"` (inclusive range).
  std::vector<std::uint64_t> seeds(const YAML::Node& map, const std::string& path) const {
    const YAML::Node v = map["seeds"];
    if (!v) fail(map, join(path, "seeds"), "missing");
    std::vector<std::uint64_t> out;
    if (v.IsSequence()) {
      for (std::size_t i = 0; i < v.size(); ++i) {
        out.push_back(integer(v[i], join(path, "seeds") + "[" + std::to_string(i) + "]"));
      }
    } else if (v.IsScalar()) {
      const std::string s = v.as<std::string>();
      const auto dash = s.find('-');
      try {
        std::size_t used = 0;
        if (dash == std::string::npos) {
          out.push_back(std::stoull(s, &used));
          if (used != s.size()) throw std::invalid_argument("trailing");
        } else {
          const std::string a = s.substr(0, dash), b = s.substr(dash + 1);
          const std::uint64_t first = std::stoull(a, &used);
          if (used != a.size()) throw std::invalid_argument("trailing");
          const std::uint64_t last = std::stoull(b, &used);
          if (used != b.size() || last < first || last - first > 1000000) {
            throw std::invalid_argument("range");
          }
          for (std::uint64_t k = first; k <= last; ++k) out.push_back(k);
        }
      } catch (const std::logic_error&) {
        fail(v, join(path, "seeds"),
             "expected a list of integers or a range \"first-last\", got \"" + s + "\"");
      }
    } else {
      fail(v, join(path, "seeds"), "expected a list of integers or a range \"first-last\"");
    }
    if (out.empty()) fail(v, join(path, "seeds"), "no seeds");
    return out;
  }

 private:
  std::string file_;
};

std::string file_sha256(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  sim::Sha256 h;
  char buffer[1 << 16];
  while (in) {
    in.read(buffer, sizeof buffer);
    h.update(std::string_view(buffer, static_cast<std::size_t>(in.gcount())));
  }
  return h.finish_hex();
}

// The network and the SUMO additional files the maps library reads with it
// (<stem>*.add.xml beside <stem>.net.xml: the car parks).
std::string map_sources_sha256(const std::string& net_file) {
  const fs::path net(net_file);
  std::string stem = net.filename().string();
  stem = stem.substr(0, stem.find(".net.xml"));
  std::vector<std::string> additional;
  for (const auto& entry : fs::directory_iterator(net.parent_path())) {
    const std::string name = entry.path().filename().string();
    if (entry.is_regular_file() && name.starts_with(stem) && name.ends_with(".add.xml")) {
      additional.push_back(name);
    }
  }
  std::sort(additional.begin(), additional.end());
  std::string text = file_sha256(net_file);
  for (const std::string& a : additional) {
    text += " " + a + " " + file_sha256((net.parent_path() / a).string());
  }
  return additional.empty() ? text : sim::sha256_hex(text);
}

std::string fmt(double v) {
  std::ostringstream out;
  out.precision(17);
  out << v;
  return out.str();
}

}  // namespace

std::string s2sim_root() {
  if (const char* env = std::getenv("S2SIM_ROOT"); env && *env) return env;
  return S2SIM_SOURCE_ROOT;
}

MapSearchPath MapSearchPath::defaults() {
  const std::string root = s2sim_root();
  return {{root + "/maps", root + "/tests/data/maps", root + "/../shared/data/maps"}};
}

std::string MapSearchPath::find(const std::string& map_name) const {
  if (!maps::is_valid_map_name(map_name)) return "";
  for (const std::string& dir : directories) {
    for (const std::string& candidate :
         {dir + "/" + map_name + "/" + map_name + ".net.xml", dir + "/" + map_name + ".net.xml"}) {
      if (fs::is_regular_file(candidate)) return fs::weakly_canonical(candidate).string();
    }
  }
  return "";
}

std::string split_definition_file(const std::string& name_or_path) {
  if (name_or_path.find('/') != std::string::npos || name_or_path.ends_with(".yaml")) {
    return name_or_path;
  }
  return s2sim_root() + "/scenarios/splits/" + name_or_path + ".yaml";
}

std::string default_store_file(const std::string& split_name, const std::string& dir) {
  const std::string d = dir.empty() ? s2sim_root() + "/scenarios/data" : dir;
  return d + "/" + split_name + ".sqlite";
}

SplitDefinition load_split_definition(const std::string& file, const MapSearchPath& maps) {
  if (!fs::is_regular_file(file)) throw InputError(file + ": no such split definition");
  YAML::Node root;
  try {
    root = YAML::LoadFile(file);
  } catch (const YAML::Exception& e) {
    throw InputError(file + ":" + std::to_string(e.mark.line + 1) + ": invalid YAML: " + e.msg);
  }
  const YamlReader r(file);
  r.check_keys(root, "",
               {"name", "description", "target_scenes", "scene_spacing_s", "burst_scenes",
                "warmup_s", "filters", "difficulty", "logs"});
  SplitDefinition def;
  def.file = file;
  def.name = r.text(root, "", "name", true);
  if (def.name.empty() ||
      def.name.find_first_not_of("abcdefghijklmnopqrstuvwxyz0123456789_-") != std::string::npos) {
    r.fail(root["name"], "name", "use lowercase letters, digits, '-' and '_'");
  }
  def.description = r.text(root, "", "description", false);
  def.target_scenes =
      static_cast<std::size_t>(r.number(root, "", "target_scenes", std::nullopt, 1, 1e7));
  def.mining.scene_spacing_s = r.number(root, "", "scene_spacing_s", 2.0, 0.5, 60.0);
  if (std::fmod(def.mining.scene_spacing_s, 0.5) != 0.0) {
    r.fail(root["scene_spacing_s"], "scene_spacing_s", "must be a multiple of 0.5 s");
  }
  def.mining.burst_scenes = static_cast<int>(r.number(root, "", "burst_scenes", 1, 1, 120));
  if (std::fmod(r.number(root, "", "burst_scenes", 1, 1, 120), 1.0) != 0.0) {
    r.fail(root["burst_scenes"], "burst_scenes", "must be a whole number");
  }
  if (def.mining.burst_scenes * 0.5 > def.mining.scene_spacing_s) {
    r.fail(root["burst_scenes"], "burst_scenes",
           "a burst of " + std::to_string(def.mining.burst_scenes) +
               " scenes 0.5 s apart does not fit in scene_spacing_s " +
               fmt(def.mining.scene_spacing_s));
  }
  def.mining.warmup_s = r.number(root, "", "warmup_s", 60.0, 0.0, 3600.0);
  if (const YAML::Node filters = root["filters"]) {
    r.check_keys(filters, "filters", {"min_ego_travel_m"});
    def.mining.min_ego_travel_m = r.number(filters, "filters", "min_ego_travel_m", 1.0, 0.0, 1e4);
  }
  if (const YAML::Node d = root["difficulty"]) {
    r.check_keys(d, "difficulty", {"scorer", "min_human_score", "max_constant_velocity_score"});
    DifficultyFilterSettings f;
    f.scorer = r.text(d, "difficulty", "scorer", false);
    if (f.scorer.empty()) f.scorer = "navsim-v1";
    if (f.scorer != "navsim-v1" && f.scorer != "navsim-v2" && f.scorer != "navsim-v2-scorer-only") {
      r.fail(d["scorer"], "difficulty.scorer",
             "unknown scorer \"" + f.scorer + "\" (navsim-v1, navsim-v2 or navsim-v2-scorer-only)");
    }
    f.min_human_score = r.number(d, "difficulty", "min_human_score", 0.8, 0.0, 1.0);
    f.max_constant_velocity_score =
        r.number(d, "difficulty", "max_constant_velocity_score", 0.8, 0.0, 1.0);
    def.difficulty = f;
  }
  const YAML::Node logs = root["logs"];
  if (!logs || !logs.IsSequence() || logs.size() == 0) {
    r.fail(logs ? logs : root, "logs", "expected a non-empty list of log groups");
  }
  std::set<std::string> names;
  std::ostringstream canonical;
  canonical << "split " << def.name << "\ntarget " << def.target_scenes << "\nspacing "
            << fmt(def.mining.scene_spacing_s) << "\nburst " << def.mining.burst_scenes
            << "\nwarmup " << fmt(def.mining.warmup_s) << "\ntravel "
            << fmt(def.mining.min_ego_travel_m) << "\n";
  // Scenes of another traffic model are another split (before the sublane model: no line).
  canonical << "traffic sublane " << fmt(kLateralResolution_m) << "\n";
  if (def.difficulty) {
    canonical << "difficulty " << def.difficulty->scorer << " "
              << fmt(def.difficulty->min_human_score) << " "
              << fmt(def.difficulty->max_constant_velocity_score) << "\n";
  }
  std::map<std::string, std::string> map_hashes;
  for (std::size_t g = 0; g < logs.size(); ++g) {
    const std::string path = "logs[" + std::to_string(g) + "]";
    const YAML::Node group = logs[g];
    r.check_keys(group, path, {"map", "seeds", "duration_s", "demand"});
    const std::string map_name = r.text(group, path, "map", true);
    if (!maps::is_valid_map_name(map_name)) {
      r.fail(group["map"], path + ".map",
             "\"" + map_name + "\" is not a map name (" + maps::kMapNameRule + ")");
    }
    const std::string net_file = maps.find(map_name);
    if (net_file.empty()) {
      std::string searched;
      for (const auto& d : maps.directories) searched += (searched.empty() ? "" : ", ") + d;
      r.fail(group["map"], path + ".map",
             "unknown map \"" + map_name + "\" (searched " + searched + ")");
    }
    const double duration = r.number(group, path, "duration_s", std::nullopt, 10.0, 86400.0);
    DemandSettings demand;
    if (const YAML::Node d = group["demand"]) {
      const std::string dp = path + ".demand";
      r.check_keys(d, dp,
                   {"vehicles_per_hour", "pacifica_share", "bicycles_per_hour",
                    "pedestrians_per_hour", "parked_vehicles", "roadside_objects", "closed_lanes"});
      demand.vehicles_per_hour = r.number(d, dp, "vehicles_per_hour", 0.0, 0.0, 1e5);
      demand.pacifica_share = r.number(d, dp, "pacifica_share", demand.pacifica_share, 0.0, 1.0);
      demand.bicycles_per_hour =
          r.number(d, dp, "bicycles_per_hour", demand.bicycles_per_hour, 0.0, 1e5);
      demand.pedestrians_per_hour =
          r.number(d, dp, "pedestrians_per_hour", demand.pedestrians_per_hour, 0.0, 1e5);
      demand.parked_vehicles =
          static_cast<int>(r.number(d, dp, "parked_vehicles", demand.parked_vehicles, 0, 1000));
      demand.roadside_objects =
          static_cast<int>(r.number(d, dp, "roadside_objects", demand.roadside_objects, 0, 1000));
      demand.closed_lanes =
          static_cast<int>(r.number(d, dp, "closed_lanes", demand.closed_lanes, 0, 100));
    }
    if (!map_hashes.count(net_file)) map_hashes[net_file] = map_sources_sha256(net_file);
    for (const std::uint64_t seed : r.seeds(group, path)) {
      LogSpec log;
      log.map_name = map_name;
      log.net_file = net_file;
      log.seed = seed;
      log.duration_s = duration;
      log.demand = demand;
      log.name = map_name + "-s" + std::to_string(seed);
      if (!names.insert(log.name).second) {
        r.fail(group["seeds"], path + ".seeds",
               "log " + log.name + " appears twice (each map + seed once per split)");
      }
      canonical << "log " << log.name << " map " << map_hashes[net_file] << " seed " << seed
                << " duration " << fmt(duration) << " demand " << fmt(demand.vehicles_per_hour)
                << " " << fmt(demand.pacifica_share) << " " << fmt(demand.bicycles_per_hour) << " "
                << fmt(demand.pedestrians_per_hour) << " " << demand.parked_vehicles << " "
                << demand.roadside_objects << " " << demand.closed_lanes << "\n";
      def.logs.push_back(std::move(log));
    }
  }
  def.definition_hash = sim::sha256_hex(canonical.str());
  return def;
}

}  // namespace s2sim::scenarios
