// The envelope of the binary cache files: what opens, and every way a file is refused.
#include <gtest/gtest.h>

#include <s2sim/sim/content_hash.h>
#include <s2sim/sim/sealed_payload.h>

namespace s2sim::sim {
namespace {

constexpr std::string_view kMagic = "S2SIMTST";

TEST(SealedPayload, LayoutIsMagicVersionSizeDigestPayload) {
  const std::string sealed = seal_payload(kMagic, 7, "abc");
  ASSERT_EQ(sealed.size(), kSealHeaderBytes + 3);
  EXPECT_EQ(sealed.substr(0, 8), kMagic);
  EXPECT_EQ(sealed.substr(8, 4), std::string("\x07\0\0\0", 4));
  EXPECT_EQ(sealed.substr(12, 8), std::string("\x03\0\0\0\0\0\0\0", 8));
  // SHA-256("abc") begins ba 78 16 bf.
  EXPECT_EQ(sealed.substr(20, 4), "\xba\x78\x16\xbf");
  EXPECT_EQ(sealed.substr(kSealHeaderBytes), "abc");
  EXPECT_EQ(unseal_payload(sealed, kMagic, 7), std::optional<std::string_view>("abc"));
  EXPECT_EQ(sealed_size(sealed + "trailing"), sealed.size());
}

TEST(SealedPayload, RefusesAnyOtherFile) {
  const std::string sealed = seal_payload(kMagic, 7, "payload");
  EXPECT_FALSE(unseal_payload(sealed, "S2SIMXXX", 7));  // another kind of file
  EXPECT_FALSE(unseal_payload(sealed, kMagic, 8));      // another format version
  EXPECT_FALSE(unseal_payload(sealed.substr(0, sealed.size() - 1), kMagic, 7));  // truncated
  EXPECT_FALSE(unseal_payload(sealed + "x", kMagic, 7));  // something after it
  std::string flipped = sealed;
  flipped.back() ^= 1;  // damaged: the digest no longer matches
  EXPECT_FALSE(unseal_payload(flipped, kMagic, 7));
  EXPECT_FALSE(unseal_payload("", kMagic, 7));
  EXPECT_FALSE(sealed_size(sealed.substr(0, kSealHeaderBytes + 3)));
  EXPECT_THROW(seal_payload("short", 1, ""), std::invalid_argument);
}

}  // namespace
}  // namespace s2sim::sim
