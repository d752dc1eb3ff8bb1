#pragma once
// The maps a set of scenes needs, loaded once (compiled-map cache) before the threads start. A
// map that cannot be loaded (missing, broken network file) costs only its own scenes: they are
// invalid with the map's error as the reason.

#include <map>
#include <string>
#include <vector>

#include <s2sim/eval/scene_runner.h>
#include <s2sim/maps/map.h>
#include <s2sim/scenarios/scene_store.h>
#include <s2sim/scoring/scene_maps.h>
#include <s2sim/sim/input_error.h>

namespace s2sim::eval {

struct SceneMapTable {
  std::map<std::string, const maps::Map*> loaded;
  std::map<std::string, std::string> errors;

  const maps::Map& at(const std::string& map_name) const {
    if (const auto e = errors.find(map_name); e != errors.end()) throw InputError(e->second);
    return *loaded.at(map_name);
  }
};

// Distinct maps in scene order, loaded side by side; a map that fails is warned about in `log`
// (when given).
SceneMapTable load_maps(scoring::SceneMaps& maps,
                        const std::vector<scenarios::SceneSummary>& scenes, int jobs,
                        const RunLog* log = nullptr);

}  // namespace s2sim::eval
