#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

// The envelope of s2sim's binary cache files (compiled maps, PDM-Closed reference caches): an
// 8-byte magic, a u32 format version, the payload's u64 size and its SHA-256 digest, then the
// payload. A file that does not open is stale or damaged, never half-read.
namespace s2sim::sim {

inline constexpr std::size_t kSealHeaderBytes = 8 + 4 + 8 + 32;

// `magic` is exactly 8 bytes.
std::string seal_payload(std::string_view magic, std::uint32_t version, std::string_view payload);

// The payload of `bytes` (a sealed payload and nothing after it) when its magic and version are
// these and its size and digest match; nullopt otherwise.
std::optional<std::string_view> unseal_payload(std::string_view bytes, std::string_view magic,
                                               std::uint32_t version);

// The size of the sealed payload at the start of `bytes` (header included), read from its
// header alone; nullopt if the header does not fit or claims more than `bytes` holds.
std::optional<std::size_t> sealed_size(std::string_view bytes);

// A cache file's bytes; empty when it does not exist or cannot be read (then it is rebuilt).
std::string read_cache_file(const std::string& path);
// Writes a cache file atomically, creating its folder. Throws InputError "<path>: cannot write
// the <what> (<reason>)".
void write_cache_file(const std::string& path, std::string_view bytes, const std::string& what);

}  // namespace s2sim::sim
