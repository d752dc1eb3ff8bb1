#include <algorithm>
#include <array>
#include <cstdint>
#include <span>
#include <string>

#include <gtest/gtest.h>

#include <s2sim/sim/content_hash.h>

namespace s2sim::sim {
namespace {

TEST(Sha256, FipsVectors) {
  EXPECT_EQ(sha256_hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(sha256_hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(sha256_hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  EXPECT_EQ(sha256_hex(std::string(1'000'000, 'a')),
            "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

TEST(Sha256, IncrementalEqualsOneShot) {
  std::string text;
  for (int i = 0; i < 300; ++i) text += static_cast<char>('a' + i % 26);
  // Split at every boundary around the 55/56/64-byte padding edges.
  for (std::size_t cut = 0; cut <= text.size(); cut += 7) {
    Sha256 h;
    h.update(std::string_view(text).substr(0, cut));
    h.update(std::string_view(text).substr(cut));
    EXPECT_EQ(h.finish_hex(), sha256_hex(text)) << cut;
  }
  for (std::size_t n : {55u, 56u, 63u, 64u, 65u, 119u, 120u}) {
    Sha256 h;
    for (std::size_t i = 0; i < n; ++i) h.update(std::string_view(text).substr(i, 1));
    EXPECT_EQ(h.finish_hex(), sha256_hex(text.substr(0, n))) << n;
  }
}

// 1 MiB of varied bytes (every byte value but 251..255), digest from Python's hashlib: whole, in
// uneven pieces (crossing the 64-byte blocks at every offset), and after a move.
TEST(Sha256, OneMebibyteStreamedInPiecesEqualsWhole) {
  std::string data(std::size_t{1} << 20, '\0');
  for (std::size_t i = 0; i < data.size(); ++i) data[i] = static_cast<char>((i * 31 + 7) % 251);
  const std::string known = "1c59b8670027384143781a8a8bff2f3b44bd8818d0f53b13b064c2375a1afe38";
  EXPECT_EQ(sha256_hex(data), known);
  Sha256 h;
  std::size_t at = 0;
  for (std::size_t piece = 1; at < data.size(); piece = piece * 7 % 9973 + 1) {
    const std::size_t n = std::min(piece, data.size() - at);
    h.update(
        std::span<const std::uint8_t>(reinterpret_cast<const std::uint8_t*>(data.data()) + at, n));
    at += n;
  }
  Sha256 moved = std::move(h);
  EXPECT_EQ(moved.finish_hex(), known);
}

TEST(Sha256, StartsOverAfterFinish) {
  Sha256 h;
  h.update("abc");
  const std::array<std::uint8_t, 32> digest = h.finish();
  EXPECT_EQ(digest[0], 0xba);
  EXPECT_EQ(digest[31], 0xad);
  EXPECT_EQ(h.finish_hex(), sha256_hex(""));
  h.update("12:");
  h.update(std::string_view("hello world!"));
  EXPECT_EQ(h.finish_hex(), "02eb91cbf2df3a5972948e96908c5a62548354549fcb1df4b300bb34d4be7768");
}

}  // namespace
}  // namespace s2sim::sim
