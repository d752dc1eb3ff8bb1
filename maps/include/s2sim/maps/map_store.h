#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <s2sim/maps/map.h>
#include <s2sim/maps/sumo_import.h>

// Finding maps by name and the on-disk cache of compiled maps.
namespace s2sim::maps {

// The bundled maps: maps/<name>/<name>.net.xml in the source tree (or under $S2SIM_MAPS_DIR).
std::string bundled_maps_dir();
std::vector<std::string> bundled_map_names();  // urban_grid, ..., highway, west_oakland

// A MAP argument: an existing .net.xml / .net.xml.gz path, or a bundled map name. Throws
// s2sim::InputError naming the argument and the bundled names otherwise.
std::string resolve_map_path(const std::string& path_or_name);

// $S2SIM_CACHE_DIR, else $XDG_CACHE_HOME/s2sim, else ~/.cache/s2sim.
std::string map_cache_dir();

// The compiled-map file format (docs/formats.md, "Compiled map cache"). Deserialising returns
// nullopt for anything that is not an intact file of this format version.
std::string serialize_map_data(const MapData& data);
std::optional<MapData> deserialize_map_data(std::string_view bytes);

// SHA-256 (hex) of the compiled map's bytes in that format: equal for two maps exactly when
// everything a query can see is equal (what caches of results computed on a map are keyed by).
std::string compiled_map_hash(const MapData& data);

// A cache file: the map data as above, then the built state of the map's polygon indices
// (their own magic, size and checksum), so a cached map loads without triangulating. nullopt
// for anything that is not an intact file of this format whose indices fit its data.
std::string serialize_compiled_map(const Map& map);
std::optional<Map> deserialize_compiled_map(std::string_view bytes);

struct LoadOptions {
  bool use_cache = true;  // read and write the cache
  ImportOptions import = {};
};

struct LoadedMap {
  Map map;
  bool from_cache = false;
  double seconds = 0.0;    // wall time of the import or cache load, indices included
  std::string cache_file;  // where the compiled map is (or would be) cached
  // Set (and printed on stderr) when a cache file existed but could not be used and was rebuilt.
  std::string cache_warning = {};
};

// Loads a map: from the cache when a valid compiled copy keyed by the content hash of the
// network and its additional files exists, else by importing (then writing the cache
// atomically). A corrupt or outdated cache file is ignored and replaced, never trusted; an
// unwritable cache directory only costs the next load an import.
LoadedMap load_map(const std::string& path_or_name, const LoadOptions& options = {});

}  // namespace s2sim::maps
