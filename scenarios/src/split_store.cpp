#include "s2sim/scenarios/split_store.h"

#include <filesystem>

#include <s2sim/scenarios/scene_store.h>
#include <s2sim/scenarios/split_definition.h>
#include <s2sim/sim/input_error.h>

namespace s2sim::scenarios {

std::string split_store_path(const std::string& split, const std::string& data_dir) {
  if (split.ends_with(".sqlite")) return split;
  std::string name = split;
  if (split.ends_with(".yaml")) name = std::filesystem::path(split).stem().string();
  if (name.find('/') != std::string::npos) {
    throw InputError(split + ": not a split name, .sqlite store or .yaml definition");
  }
  const std::string store = default_store_file(name, data_dir);
  // A folder that cannot be searched (permissions, a link loop) would otherwise surface as a raw
  // std::filesystem_error from whatever looks at the store first.
  std::error_code ec;
  if (!std::filesystem::exists(store, ec) && ec) {
    const std::string folder =
        data_dir.empty() ? std::filesystem::path(store).parent_path().string() : data_dir;
    throw InputError((data_dir.empty() ? "" : "--data ") + folder + ": cannot read the folder (" +
                     ec.message() + ")");
  }
  return store;
}

std::string outdated_store_warning(const std::string& split, const std::string& store_path) {
  if (split.ends_with(".sqlite")) return "";
  std::error_code ec;
  if (!std::filesystem::exists(store_path, ec)) return "";
  const std::string yaml = split_definition_file(split);
  if (!std::filesystem::exists(yaml, ec)) return "";
  const std::string wanted = load_split_definition(yaml).definition_hash;
  const std::string stored = SceneStore::open(store_path).metadata().definition_hash;
  if (stored.empty() || stored == wanted) return "";
  return "warning: " + store_path + " was generated from another version of " + yaml +
         " (definition hash " + stored.substr(0, 16) + ", now " + wanted.substr(0, 16) +
         "); its scenes are not the split's current ones: regenerate with `s2sim scenes generate "
         "--split " +
         split + " --force`";
}

}  // namespace s2sim::scenarios
