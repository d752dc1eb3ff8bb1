#include "s2sim/sim/sealed_payload.h"

#include <algorithm>
#include <array>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include <s2sim/sim/atomic_file.h>
#include <s2sim/sim/binary_fields.h>
#include <s2sim/sim/content_hash.h>
#include <s2sim/sim/input_error.h>

namespace s2sim::sim {
namespace {

std::array<std::uint8_t, 32> digest_of(std::string_view payload) {
  Sha256 h;
  h.update(payload);
  return h.finish();
}

}  // namespace

std::string seal_payload(std::string_view magic, std::uint32_t version, std::string_view payload) {
  if (magic.size() != 8) throw std::invalid_argument("seal_payload: the magic is 8 bytes");
  BinaryWriter header;
  header.pod(version);
  header.pod(static_cast<std::uint64_t>(payload.size()));
  for (const std::uint8_t b : digest_of(payload)) header.pod(b);
  std::string out(magic);
  out += header.take();
  out += payload;
  return out;
}

std::optional<std::size_t> sealed_size(std::string_view bytes) {
  if (bytes.size() < kSealHeaderBytes) return std::nullopt;
  BinaryReader h(bytes.substr(8 + 4, 8));
  const auto size = h.pod<std::uint64_t>();
  if (size > bytes.size() - kSealHeaderBytes) return std::nullopt;
  return kSealHeaderBytes + static_cast<std::size_t>(size);
}

std::optional<std::string_view> unseal_payload(std::string_view bytes, std::string_view magic,
                                               std::uint32_t version) {
  if (bytes.size() < kSealHeaderBytes || magic.size() != 8 ||
      std::memcmp(bytes.data(), magic.data(), 8) != 0) {
    return std::nullopt;
  }
  BinaryReader h(bytes.substr(8, kSealHeaderBytes - 8));
  const auto stored_version = h.pod<std::uint32_t>();
  const auto size = h.pod<std::uint64_t>();
  std::array<std::uint8_t, 32> digest{};
  for (std::uint8_t& b : digest) b = h.pod<std::uint8_t>();
  const std::string_view payload = bytes.substr(kSealHeaderBytes);
  if (stored_version != version || size != payload.size() || digest_of(payload) != digest) {
    return std::nullopt;
  }
  return payload;
}

std::string read_cache_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) return {};
  std::string bytes(static_cast<std::size_t>(std::max<std::streamoff>(in.tellg(), 0)), '\0');
  in.seekg(0);
  if (!in.read(bytes.data(), static_cast<std::streamsize>(bytes.size()))) return {};
  return bytes;
}

void write_cache_file(const std::string& path, std::string_view bytes, const std::string& what) {
  std::error_code ec;
  std::filesystem::create_directories(std::filesystem::path(path).parent_path(), ec);
  try {
    write_file_atomically(path, bytes);
  } catch (const std::exception& e) {
    throw InputError(path + ": cannot write the " + what + " (" + e.what() + ")");
  }
}

}  // namespace s2sim::sim
