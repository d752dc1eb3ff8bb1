#pragma once

#include <exception>
#include <map>
#include <memory>
#include <mutex>
#include <string>

#include <s2sim/maps/map.h>
#include <s2sim/maps/map_store.h>
#include <s2sim/scenarios/split_definition.h>

namespace s2sim::scoring {

// The maps stored scenes are on, by the scene's map name: each found on the split search path
// (scenarios::MapSearchPath, as generation found it) or as a bundled map, loaded once through
// the compiled-map cache, and kept as long as this object lives (prepared scenes refer to their
// map). Thread-safe; different maps load concurrently (a map's polygon index takes up to a
// second to build), a map asked for twice at once loads once.
class SceneMaps {
 public:
  explicit SceneMaps(scenarios::MapSearchPath search = scenarios::MapSearchPath::defaults(),
                     maps::LoadOptions options = {});
  // Throws InputError naming the map when no network file of that name is found.
  const maps::Map& get(const std::string& map_name);

 private:
  scenarios::MapSearchPath search_;
  maps::LoadOptions options_;
  maps::LoadedMap load(const std::string& map_name) const;

  struct Slot {
    std::once_flag once;
    std::unique_ptr<maps::LoadedMap> map;
    std::exception_ptr error;  // a failed load fails the same way every time
  };
  std::mutex mutex_;  // guards the table, not the loads
  std::map<std::string, std::unique_ptr<Slot>> slots_;
};

}  // namespace s2sim::scoring
