#include "s2sim/maps/map_name.h"

#include <filesystem>

#include <s2sim/maps/map_store.h>

namespace s2sim::maps {

bool is_valid_map_name(std::string_view name) {
  if (name.empty() || name.size() > kMaxMapNameLength) return false;
  for (const char c : name) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '_' || c == '-';
    if (!ok) return false;
  }
  return true;
}

std::string find_bundled_map(std::string_view name) {
  if (!is_valid_map_name(name)) return "";
  const std::string n(name);
  const std::string file = bundled_maps_dir() + "/" + n + "/" + n + ".net.xml";
  std::error_code ec;
  return std::filesystem::is_regular_file(file, ec) ? file : "";
}

}  // namespace s2sim::maps
