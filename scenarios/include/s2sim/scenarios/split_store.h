#pragma once

#include <string>

namespace s2sim::scenarios {

// A SPLIT argument: a store file (*.sqlite), a split definition (*.yaml: its store in the data
// directory) or a split name -> the store file. `data_dir` empty: scenarios/data in the tree.
std::string split_store_path(const std::string& split, const std::string& data_dir);

// For a SPLIT given by name or definition whose store exists: the warning to print when the store
// was generated from another version of the definition (e.g. before the traffic model changed),
// empty otherwise. Such a store still evaluates, but not on the scenes the definition now makes.
std::string outdated_store_warning(const std::string& split, const std::string& store_path);

}  // namespace s2sim::scenarios
