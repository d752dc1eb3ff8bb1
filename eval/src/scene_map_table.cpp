#include "scene_map_table.h"

#include <algorithm>

#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

namespace s2sim::eval {

SceneMapTable load_maps(scoring::SceneMaps& maps,
                        const std::vector<scenarios::SceneSummary>& scenes, int jobs,
                        const RunLog* log) {
  // Distinct maps in scene order, loaded side by side (each builds its own polygon index); the
  // table and the warnings follow that order, whatever finished first.
  std::vector<std::string> names;
  for (const auto& s : scenes) {
    if (std::find(names.begin(), names.end(), s.map_name) == names.end())
      names.push_back(s.map_name);
  }
  std::vector<const maps::Map*> loaded(names.size(), nullptr);
  std::vector<std::string> errors(names.size());
  tbb::task_arena arena(jobs);
  arena.execute([&] {
    tbb::parallel_for(std::size_t{0}, names.size(), [&](std::size_t i) {
      try {
        loaded[i] = &maps.get(names[i]);
      } catch (const InputError& e) {
        errors[i] = e.what();
      }
    });
  });
  SceneMapTable table;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (loaded[i]) {
      table.loaded.emplace(names[i], loaded[i]);
      continue;
    }
    table.errors.emplace(names[i], errors[i]);
    if (log) {
      log->warn("map " + names[i] + " cannot be loaded, its scenes are invalid: " + errors[i]);
    }
  }
  return table;
}

}  // namespace s2sim::eval
