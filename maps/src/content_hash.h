#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace s2sim::maps::detail {

// SHA-256 of the files' contents, each prefixed by its size and a colon, as 64 hex digits: the
// content hash of a map's sources (and, with the import parameters, its cache key).
// Files larger than `max_bytes` (decompressed) are an InputError.
std::string content_hash_of_files(const std::vector<std::string>& files, std::size_t max_bytes);

}  // namespace s2sim::maps::detail
