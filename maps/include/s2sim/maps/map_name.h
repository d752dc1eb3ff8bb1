#pragma once

#include <string>
#include <string_view>

// Map names, as scenes and split definitions carry them. A name only ever selects a map from the
// configured map folders or the bundled maps; it is never used as a path, so a scene from an
// untrusted JSON file cannot make s2sim read an arbitrary file.
namespace s2sim::maps {

// One or more of [A-Za-z0-9_-], at most kMaxMapNameLength characters.
inline constexpr std::size_t kMaxMapNameLength = 128;
bool is_valid_map_name(std::string_view name);

// What a valid name looks like, for error messages.
inline constexpr const char* kMapNameRule = "a map name is 1 to 128 letters, digits, '_' or '-'";

// The bundled map of that name (<bundled_maps_dir()>/<name>/<name>.net.xml), or "" when the name
// is invalid or no such map is bundled. Unlike resolve_map_path, never accepts a path.
std::string find_bundled_map(std::string_view name);

}  // namespace s2sim::maps
