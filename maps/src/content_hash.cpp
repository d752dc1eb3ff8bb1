#include "content_hash.h"

#include <s2sim/sim/content_hash.h>

#include "sumo_net.h"

namespace s2sim::maps::detail {

std::string content_hash_of_files(const std::vector<std::string>& files, std::size_t max_bytes) {
  sim::Sha256 h;
  for (const std::string& path : files) {
    const std::string contents = read_file_contents(path, max_bytes);
    h.update(std::to_string(contents.size()) + ":");
    h.update(contents);
  }
  return h.finish_hex();
}

}  // namespace s2sim::maps::detail
