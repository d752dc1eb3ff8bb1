#include "s2sim/maps/map_store.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <type_traits>

#include <s2sim/sim/atomic_file.h>
#include <s2sim/sim/content_hash.h>
#include <s2sim/sim/input_error.h>
#include <s2sim/sim/sealed_payload.h>

#include "byte_io.h"
#include "content_hash.h"

#ifndef S2SIM_MAPS_SOURCE_DIR
#error "S2SIM_MAPS_SOURCE_DIR must be defined by the build"
#endif

namespace s2sim::maps {
namespace {

constexpr char kMagic[8] = {'S', '2', 'S', 'I', 'M', 'M', 'A', 'P'};
constexpr char kIndexMagic[8] = {'S', '2', 'S', 'I', 'M', 'I', 'D', 'X'};
constexpr std::size_t kIndexHeaderBytes = sizeof kIndexMagic + 8 + 32;
// Bump when the file layout or the import's output changes: old files are then rebuilt.
constexpr std::uint32_t kFormatVersion = 5;  // 5: the polygon indices' built state appended
constexpr std::uint32_t kImportVersion = 2;  // 2: smoothed lanes, zero-length connectors dropped

// The payload's checksum: its SHA-256 digest.
std::array<std::uint8_t, 32> checksum_of(std::string_view payload) {
  sim::Sha256 h;
  h.update(payload);
  return h.finish();
}

using detail::Reader;
using detail::Writer;

void write_area(Writer& w, const AreaObject& a) {
  w.str(a.id);
  w.indices(a.polygons);
  w.pod(a.lane);
  w.pod(static_cast<std::int32_t>(a.capacity));
}
AreaObject read_area(Reader& r) {
  AreaObject a;
  a.id = r.str();
  a.polygons = r.indices();
  a.lane = r.pod<std::int32_t>();
  a.capacity = r.pod<std::int32_t>();
  return a;
}

bool finite_within(const Point2& p, double bound) {
  return std::abs(p.x) <= bound && std::abs(p.y) <= bound;  // false for NaN
}
bool points_within(const std::vector<Point2>& points, double bound) {
  return std::all_of(points.begin(), points.end(),
                     [&](const Point2& p) { return finite_within(p, bound); });
}

// The import's bounds (sumo_import.h) hold for what it built: a cache file that passes its
// checksum but breaks them (a bug, or an edit that re-computed the checksum) is not used.
// Polygons are lanes grown by their width, so they get twice the room of the input points.
bool within_import_bounds(const MapData& d) {
  const double bound = kMaxMapCoordinate_m;
  const auto number = [&](double v) { return std::abs(v) <= bound; };
  for (const Lane& l : d.lanes) {
    if (!points_within(l.centreline, bound) || !number(l.length_m) || !(l.width_m > 0.0) ||
        !number(l.width_m) || !number(l.speed_limit_mps)) {
      return false;
    }
  }
  for (const Intersection& i : d.intersections) {
    if (!finite_within(i.position, bound)) return false;
  }
  for (const MapPolygon& p : d.polygons) {
    if (!points_within(p.ring, 2.0 * bound)) return false;
    for (const auto& hole : p.holes) {
      if (!points_within(hole, 2.0 * bound)) return false;
    }
  }
  return true;
}

std::string env_or_empty(const char* name) {
  const char* v = std::getenv(name);
  return v ? std::string(v) : std::string();
}

std::string cache_key(const std::vector<std::string>& sources, const ImportOptions& options) {
  std::string key = detail::content_hash_of_files(sources, options.max_file_bytes);
  // The import's parameters are part of what was compiled.
  // And the format: builds of different formats sharing a cache directory keep their own files
  // instead of replacing each other's.
  key += std::to_string(options.gap_closing_m) + ":" + std::to_string(kImportVersion) + ":" +
         std::to_string(options.smoothing_chord_error_m) + ":" + std::to_string(kFormatVersion);
  return sim::sha256_hex(key);
}

}  // namespace

std::string bundled_maps_dir() {
  const std::string env = env_or_empty("S2SIM_MAPS_DIR");
  return env.empty() ? std::string(S2SIM_MAPS_SOURCE_DIR) : env;
}

std::vector<std::string> bundled_map_names() {
  return {"urban_grid", "arterial", "roundabouts", "highway", "west_oakland"};
}

std::string resolve_map_path(const std::string& arg) {
  std::error_code ec;
  if (std::filesystem::is_regular_file(arg, ec)) return arg;
  const std::string bundled = bundled_maps_dir() + "/" + arg + "/" + arg + ".net.xml";
  if (arg.find('/') == std::string::npos && std::filesystem::is_regular_file(bundled, ec)) {
    return bundled;
  }
  std::string names;
  for (const std::string& n : bundled_map_names()) names += (names.empty() ? "" : ", ") + n;
  throw InputError("map '" + arg + "': no such file, and not a bundled map (" + names + ")");
}

std::string map_cache_dir() {
  std::string dir = env_or_empty("S2SIM_CACHE_DIR");
  if (!dir.empty()) return dir;
  dir = env_or_empty("XDG_CACHE_HOME");
  if (!dir.empty()) return dir + "/s2sim";
  const std::string home = env_or_empty("HOME");
  return (home.empty() ? std::string(".") : home) + "/.cache/s2sim";
}

std::string serialize_map_data(const MapData& d) {
  Writer w;
  w.str(d.name);
  w.str(d.source);
  w.str(d.content_hash);
  w.pod(static_cast<std::uint32_t>(d.additional_files.size()));
  for (const std::string& f : d.additional_files) w.str(f);
  w.pod(static_cast<std::uint32_t>(d.lanes.size()));
  for (const Lane& l : d.lanes) {
    w.str(l.id);
    w.pod(static_cast<std::uint8_t>(l.is_connector));
    w.pod(l.roadblock);
    w.pod(static_cast<std::int32_t>(l.sumo_index));
    w.points(l.centreline);
    w.pod(l.length_m), w.pod(l.width_m), w.pod(l.speed_limit_mps);
    w.pod(static_cast<std::uint8_t>(l.allows_passenger));
    w.pod(static_cast<std::uint8_t>(l.allows_bicycle));
    w.pod(l.left), w.pod(l.right);
    w.indices(l.successors);
    w.indices(l.predecessors);
    w.str(l.traffic_light);
    w.pod(l.link_index);
    w.pod(static_cast<std::uint8_t>(l.turn));
    w.pod(l.intersection);
    w.indices(l.polygons);
  }
  w.pod(static_cast<std::uint32_t>(d.roadblocks.size()));
  for (const Roadblock& r : d.roadblocks) {
    w.str(r.id);
    w.pod(static_cast<std::uint8_t>(r.is_connector));
    w.indices(r.lanes);
    w.indices(r.successors);
    w.indices(r.predecessors);
    w.pod(r.intersection);
    w.str(r.from_junction);
    w.str(r.to_junction);
    w.indices(r.polygons);
  }
  w.pod(static_cast<std::uint32_t>(d.intersections.size()));
  for (const Intersection& i : d.intersections) {
    w.str(i.id);
    w.str(i.type);
    w.pod(static_cast<std::uint8_t>(i.signalised));
    w.pod(i.position.x), w.pod(i.position.y);
    w.indices(i.connectors);
    w.indices(i.polygons);
  }
  for (const auto* list : {&d.crosswalks, &d.walkways, &d.carparks}) {
    w.pod(static_cast<std::uint32_t>(list->size()));
    for (const AreaObject& a : *list) write_area(w, a);
  }
  w.pod(static_cast<std::uint32_t>(d.polygons.size()));
  for (const MapPolygon& p : d.polygons) {
    w.str(p.id);
    w.pod(static_cast<std::uint8_t>(p.layer));
    w.points(p.ring);
    w.pod(static_cast<std::uint32_t>(p.holes.size()));
    for (const auto& h : p.holes) w.points(h);
  }
  w.indices(d.polygon_owner);
  w.pod(static_cast<std::uint32_t>(d.warnings.size()));
  for (const std::string& s : d.warnings) w.str(s);
  const std::string payload = w.take();

  return sim::seal_payload({kMagic, sizeof kMagic}, kFormatVersion, payload);
}

std::string serialize_compiled_map(const Map& map) {
  const std::string indices = map.built_indices();
  Writer part;
  for (char c : kIndexMagic) part.pod(c);
  part.pod(static_cast<std::uint64_t>(indices.size()));
  for (const std::uint8_t b : checksum_of(indices)) part.pod(b);
  return serialize_map_data(map.data()) + part.take() + indices;
}

std::optional<Map> deserialize_compiled_map(std::string_view bytes) {
  // The map data's own header says where it ends.
  const std::optional<std::size_t> data_end = sim::sealed_size(bytes);
  if (!data_end) return std::nullopt;
  std::optional<MapData> data = deserialize_map_data(bytes.substr(0, *data_end));
  if (!data) return std::nullopt;
  const std::string_view rest = bytes.substr(*data_end);
  if (rest.size() < kIndexHeaderBytes || std::memcmp(rest.data(), kIndexMagic, 8) != 0) {
    return std::nullopt;
  }
  Reader r(rest.substr(sizeof kIndexMagic, kIndexHeaderBytes - sizeof kIndexMagic));
  const auto size = r.pod<std::uint64_t>();
  std::array<std::uint8_t, 32> checksum{};
  for (std::uint8_t& b : checksum) b = r.pod<std::uint8_t>();
  const std::string_view indices = rest.substr(kIndexHeaderBytes);
  if (size != indices.size() || checksum_of(indices) != checksum) return std::nullopt;
  try {
    return Map(std::move(*data), indices);
  } catch (const std::exception&) {
    return std::nullopt;  // indices that do not fit the data: as stale as a bad checksum
  }
}

std::string compiled_map_hash(const MapData& data) {
  return sim::sha256_hex(serialize_map_data(data));
}

std::optional<MapData> deserialize_map_data(std::string_view bytes) {
  const std::optional<std::string_view> payload =
      sim::unseal_payload(bytes, {kMagic, sizeof kMagic}, kFormatVersion);
  if (!payload) return std::nullopt;
  Reader r(*payload);
  MapData d;
  d.name = r.str();
  d.source = r.str();
  d.content_hash = r.str();
  d.additional_files.resize(r.count(4));
  for (std::string& f : d.additional_files) f = r.str();
  d.lanes.resize(r.count(8));
  for (Lane& l : d.lanes) {
    l.id = r.str();
    l.is_connector = r.pod<std::uint8_t>() != 0;
    l.roadblock = r.pod<std::uint32_t>();
    l.sumo_index = r.pod<std::int32_t>();
    l.centreline = r.points();
    l.length_m = r.pod<double>(), l.width_m = r.pod<double>(), l.speed_limit_mps = r.pod<double>();
    l.allows_passenger = r.pod<std::uint8_t>() != 0;
    l.allows_bicycle = r.pod<std::uint8_t>() != 0;
    l.left = r.pod<std::int32_t>(), l.right = r.pod<std::int32_t>();
    l.successors = r.indices();
    l.predecessors = r.indices();
    l.traffic_light = r.str();
    l.link_index = r.pod<std::int32_t>();
    l.turn = static_cast<TurnDirection>(r.pod<std::uint8_t>());
    l.intersection = r.pod<std::int32_t>();
    l.polygons = r.indices();
  }
  d.roadblocks.resize(r.count(8));
  for (Roadblock& rb : d.roadblocks) {
    rb.id = r.str();
    rb.is_connector = r.pod<std::uint8_t>() != 0;
    rb.lanes = r.indices();
    rb.successors = r.indices();
    rb.predecessors = r.indices();
    rb.intersection = r.pod<std::int32_t>();
    rb.from_junction = r.str();
    rb.to_junction = r.str();
    rb.polygons = r.indices();
  }
  d.intersections.resize(r.count(8));
  for (Intersection& i : d.intersections) {
    i.id = r.str();
    i.type = r.str();
    i.signalised = r.pod<std::uint8_t>() != 0;
    i.position.x = r.pod<double>(), i.position.y = r.pod<double>();
    i.connectors = r.indices();
    i.polygons = r.indices();
  }
  for (auto* list : {&d.crosswalks, &d.walkways, &d.carparks}) {
    list->resize(r.count(8));
    for (AreaObject& a : *list) a = read_area(r);
  }
  d.polygons.resize(r.count(8));
  for (MapPolygon& p : d.polygons) {
    p.id = r.str();
    const auto layer = r.pod<std::uint8_t>();
    if (layer >= static_cast<std::uint8_t>(MapLayer::kNumLayers)) return std::nullopt;
    p.layer = static_cast<MapLayer>(layer);
    p.ring = r.points();
    p.holes.resize(r.count(4));
    for (auto& hole : p.holes) hole = r.points();
    if (p.ring.size() < 3) return std::nullopt;
    for (const auto& hole : p.holes) {
      if (hole.size() < 3) return std::nullopt;
    }
  }
  d.polygon_owner = r.indices();
  d.warnings.resize(r.count(4));
  for (std::string& s : d.warnings) s = r.str();
  if (!r.ok() || !r.at_end()) return std::nullopt;
  // Cross-references must be in range: a file that passes the checksum but was written by a
  // buggy build must still never make queries read out of bounds.
  const auto in_range = [](const std::vector<std::uint32_t>& v, std::size_t n) {
    for (std::uint32_t i : v) {
      if (i >= n) return false;
    }
    return true;
  };
  const std::size_t nl = d.lanes.size(), nr = d.roadblocks.size(), np = d.polygons.size();
  if (d.polygon_owner.size() != np) return std::nullopt;
  for (std::size_t i = 0; i < np; ++i) {
    std::size_t objects = 0;
    switch (d.polygons[i].layer) {
      case MapLayer::kLane:
      case MapLayer::kLaneConnector:
        objects = nl;
        break;
      case MapLayer::kRoadblock:
      case MapLayer::kRoadblockConnector:
        objects = nr;
        break;
      case MapLayer::kIntersection:
        objects = d.intersections.size();
        break;
      case MapLayer::kCrosswalk:
        objects = d.crosswalks.size();
        break;
      case MapLayer::kWalkway:
        objects = d.walkways.size();
        break;
      case MapLayer::kCarparkArea:
        objects = d.carparks.size();
        break;
      default:
        break;
    }
    if (d.polygon_owner[i] >= objects) return std::nullopt;
  }
  for (const Lane& l : d.lanes) {
    if (l.roadblock >= nr || l.centreline.size() < 2 || !in_range(l.successors, nl) ||
        !in_range(l.predecessors, nl) || !in_range(l.polygons, np) || l.left >= (int)nl ||
        l.right >= (int)nl || l.intersection >= (int)d.intersections.size()) {
      return std::nullopt;
    }
  }
  for (const Roadblock& rb : d.roadblocks) {
    if (!in_range(rb.lanes, nl) || !in_range(rb.successors, nr) || !in_range(rb.predecessors, nr) ||
        !in_range(rb.polygons, np) || rb.intersection >= (int)d.intersections.size()) {
      return std::nullopt;
    }
  }
  for (const Intersection& i : d.intersections) {
    if (!in_range(i.connectors, nl) || !in_range(i.polygons, np)) return std::nullopt;
  }
  for (const auto* list : {&d.crosswalks, &d.walkways, &d.carparks}) {
    for (const AreaObject& a : *list) {
      if (!in_range(a.polygons, np) || a.lane < -1 || a.lane >= (int)nl) return std::nullopt;
    }
  }
  if (!within_import_bounds(d)) return std::nullopt;
  return d;
}

LoadedMap load_map(const std::string& path_or_name, const LoadOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  const std::string path = resolve_map_path(path_or_name);
  const std::vector<std::string> sources = import_sources(path, options.import);
  const std::string key = cache_key(sources, options.import);
  std::string stem = std::filesystem::path(path).filename().string();
  stem = stem.substr(0, stem.find('.'));
  const std::string cache_file = map_cache_dir() + "/" + stem + "-" + key + ".s2map";
  std::string cache_warning;
  const auto elapsed = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  };
  if (options.use_cache) {
    std::ifstream in(cache_file, std::ios::binary | std::ios::ate);
    if (in) {
      // One read of the whole file (with its indices, tens of MB for a city).
      std::string bytes(static_cast<std::size_t>(std::max<std::streamoff>(in.tellg(), 0)), '\0');
      in.seekg(0);
      if (!in.read(bytes.data(), static_cast<std::streamsize>(bytes.size()))) bytes.clear();
      if (auto map = deserialize_compiled_map(bytes)) {
        return {std::move(*map), true, elapsed(), cache_file, ""};
      }
      // Stale, corrupt or out of bounds: rebuilt below, and the rewrite replaces it.
      cache_warning = cache_file +
                      ": the compiled map cannot be used (corrupt, old format or "
                      "out-of-range values); importing " +
                      path + " again";
      std::fprintf(stderr, "s2sim: warning: %s\n", cache_warning.c_str());
    }
  }
  MapData data = import_sumo_network(path, options.import);
  Map map(std::move(data));
  if (options.use_cache) {
    try {
      sim::write_file_atomically(cache_file, serialize_compiled_map(map));
    } catch (const std::exception&) {
      // An unwritable cache is not an error: the map was imported.
    }
  }
  return {std::move(map), false, elapsed(), cache_file, std::move(cache_warning)};
}

}  // namespace s2sim::maps
