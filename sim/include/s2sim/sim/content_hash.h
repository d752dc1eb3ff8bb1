#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <string_view>

namespace s2sim::sim {

// SHA-256 (FIPS 180-4), incremental, computed by OpenSSL's libcrypto. Content hashes of scenes,
// splits, compiled maps and run folders are SHA-256 digests printed as 64 lowercase hex
// characters. Movable, not copyable; after finish() it starts over on an empty message.
class Sha256 {
 public:
  Sha256();
  ~Sha256();
  Sha256(Sha256&&) noexcept;
  Sha256& operator=(Sha256&&) noexcept;
  Sha256(const Sha256&) = delete;
  Sha256& operator=(const Sha256&) = delete;

  void update(std::span<const std::uint8_t> bytes);
  void update(std::string_view text);
  std::array<std::uint8_t, 32> finish();
  std::string finish_hex();

 private:
  struct Context;  // libcrypto's digest context, kept out of this header
  std::unique_ptr<Context> context_;
};

std::string sha256_hex(std::string_view bytes);

}  // namespace s2sim::sim
