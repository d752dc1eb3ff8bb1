#include "s2sim/maps/sumo_import.h"

#include <algorithm>
#include <cstring>
#include <filesystem>

#include "content_hash.h"
#include "map_builder.h"
#include "sumo_net.h"

namespace s2sim::maps {
namespace {

std::string network_stem(const std::filesystem::path& p) {
  std::string name = p.filename().string();
  for (const char* ext : {".net.xml.gz", ".net.xml", ".xml.gz", ".xml"}) {
    if (name.size() > std::strlen(ext) && name.ends_with(ext)) {
      return name.substr(0, name.size() - std::strlen(ext));
    }
  }
  return p.stem().string();
}

}  // namespace

std::vector<std::string> import_sources(const std::string& net_path, const ImportOptions& options) {
  std::vector<std::string> files{net_path};
  for (const std::string& f : options.additional_files) files.push_back(f);
  if (options.find_additional_files) {
    const std::filesystem::path p(net_path);
    const std::string stem = network_stem(p);
    std::vector<std::string> found;
    std::error_code ec;
    const auto dir = p.has_parent_path() ? p.parent_path() : std::filesystem::path(".");
    for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
      const std::string name = entry.path().filename().string();
      if (entry.is_regular_file() && name.starts_with(stem) && name.ends_with(".add.xml")) {
        found.push_back(entry.path().string());
      }
    }
    std::sort(found.begin(), found.end());
    for (const std::string& f : found) {
      if (std::find(files.begin(), files.end(), f) == files.end()) files.push_back(f);
    }
  }
  return files;
}

MapData import_sumo_network(const std::string& net_path, const ImportOptions& options) {
  const std::vector<std::string> sources = import_sources(net_path, options);
  detail::SumoNet net = detail::read_sumo_net(net_path, options.max_file_bytes);
  for (std::size_t i = 1; i < sources.size(); ++i) {
    detail::read_sumo_additional(sources[i], net, options.max_file_bytes);
  }
  MapData data = detail::build_map(net, options.gap_closing_m, options.smoothing_chord_error_m);
  data.name = network_stem(net_path);
  data.source = net_path;
  data.additional_files.assign(sources.begin() + 1, sources.end());
  data.content_hash = detail::content_hash_of_files(sources, options.max_file_bytes);
  for (std::string& w : net.warnings) data.warnings.push_back(std::move(w));
  return data;
}

}  // namespace s2sim::maps
