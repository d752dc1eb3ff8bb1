#include "s2sim/scoring/scene_maps.h"

#include <s2sim/maps/map_name.h>

#include "s2sim/sim/input_error.h"

namespace s2sim::scoring {

SceneMaps::SceneMaps(scenarios::MapSearchPath search, maps::LoadOptions options)
    : search_(std::move(search)), options_(std::move(options)) {}

const maps::Map& SceneMaps::get(const std::string& map_name) {
  // A scene's map name is data from a file: it names a map, it is never a path.
  if (!maps::is_valid_map_name(map_name)) {
    throw InputError("map name \"" + map_name + "\" is not valid (" + maps::kMapNameRule + ")");
  }
  Slot* slot = nullptr;
  {
    const std::lock_guard lock(mutex_);
    std::unique_ptr<Slot>& entry = slots_[map_name];
    if (!entry) entry = std::make_unique<Slot>();
    slot = entry.get();
  }
  std::call_once(slot->once, [&] {
    try {
      slot->map = std::make_unique<maps::LoadedMap>(load(map_name));
    } catch (...) {
      slot->error = std::current_exception();
    }
  });
  if (slot->error) std::rethrow_exception(slot->error);
  return slot->map->map;
}

maps::LoadedMap SceneMaps::load(const std::string& map_name) const {
  std::string file = search_.find(map_name);
  if (file.empty()) file = maps::find_bundled_map(map_name);
  if (file.empty()) {
    std::string dirs;
    for (const std::string& d : search_.directories) dirs += (dirs.empty() ? "" : ", ") + d;
    throw InputError("map '" + map_name + "': no network file of that name in " + dirs +
                     " and no bundled map");
  }
  return maps::load_map(file, options_);
}

}  // namespace s2sim::scoring
