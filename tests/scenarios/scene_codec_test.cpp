#include <bit>
#include <cmath>
#include <fstream>
#include <iterator>
#include <limits>

#include <gtest/gtest.h>

#include <s2sim/scenarios/scene_codec.h>
#include <s2sim/sim/input_error.h>

#include "test_scenes.h"

namespace s2sim::scenarios {
namespace {

bool bitwise_equal(double a, double b) {
  return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}

TEST(SceneCodec, RoundTripIsExactOnAndOffTheGrid) {
  for (const bool quantised : {true, false}) {
    const Scene s = testing::make_scene(3, quantised);
    const std::string bytes = encode_scene(s);
    const Scene back = decode_scene(bytes, "test");
    EXPECT_EQ(back, s);
    for (int i = 0; i < kNumSamples; ++i) {
      EXPECT_TRUE(bitwise_equal(back.ego[i].x, s.ego[i].x));
      EXPECT_TRUE(bitwise_equal(back.ego[i].heading, s.ego[i].heading));
    }
    EXPECT_EQ(encode_scene(back), bytes);
  }
}

TEST(SceneCodec, QuantisedScenesAreCompact) {
  const std::size_t raw = encode_scene(testing::make_scene(1, false)).size();
  const std::size_t grid = encode_scene(testing::make_scene(1, true)).size();
  EXPECT_LT(grid * 2, raw) << grid << " vs " << raw;
}

TEST(SceneCodec, QuantiseRoundsToTheGrid) {
  Scene s = testing::make_scene(0, false);
  s.ego[0].x = 12.345678;
  s.ego[0].heading = 3.14159265358979;  // rounds up past pi: must stay inside [-pi, pi]
  s.ego[1].heading = -3.14159265358979;
  quantise_for_storage(s);
  EXPECT_DOUBLE_EQ(s.ego[0].x, 12.3457);
  EXPECT_LE(s.ego[0].heading, 3.141592653589793);
  EXPECT_DOUBLE_EQ(s.ego[0].heading, 3.141592);
  EXPECT_DOUBLE_EQ(s.ego[1].heading, -3.141592);
}

TEST(SceneCodec, SignedZeroAndExtremeValuesSurvive) {
  Scene s = testing::make_scene(0, true);
  s.ego[5].vy = -0.0;
  s.ego[6].x = 1e300;
  s.ego[7].x = std::numeric_limits<double>::denorm_min();
  s.objects[0].samples[20].x = -123456789.00001;
  const Scene back = decode_scene(encode_scene(s), "test");
  EXPECT_TRUE(std::signbit(back.ego[5].vy));
  EXPECT_EQ(back.ego[6].x, 1e300);
  EXPECT_EQ(back.ego[7].x, std::numeric_limits<double>::denorm_min());
  EXPECT_EQ(back.objects[0].samples[20].x, -123456789.00001);
}

TEST(SceneCodec, HashChangesWithContent) {
  Scene a = testing::make_scene(2);
  Scene b = a;
  EXPECT_EQ(scene_content_hash(a), scene_content_hash(b));
  b.objects[1].samples[3].y += 0.0001;
  EXPECT_NE(scene_content_hash(a), scene_content_hash(b));
  EXPECT_EQ(scene_content_hash(a).size(), 64u);
}

TEST(SceneCodec, DamagedBytesAreInputErrorsNamingTheContext) {
  const std::string bytes = encode_scene(testing::make_scene(0));
  const auto expect_error = [](const std::string& data, const std::string& fragment) {
    try {
      decode_scene(data, "store.sqlite: scene abc");
      FAIL() << "no error for " << fragment;
    } catch (const InputError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("store.sqlite: scene abc"), std::string::npos) << what;
      EXPECT_NE(what.find(fragment), std::string::npos) << what;
    }
  };
  expect_error(bytes.substr(0, bytes.size() / 2), "unexpected end");
  expect_error(bytes + "x", "trailing bytes");
  expect_error("XXXX" + bytes.substr(4), "bad magic");
  std::string future = bytes;
  future[4] = 9;
  expect_error(future, "version 9");
  expect_error("", "unexpected end");
}

// Found by fuzz_scene_codec: a 3 KB row whose object count (37,346) is within kMaxCount
// made decode_scene allocate 120 MB of tracks before failing; a count beyond the bytes left now
// fails first.
TEST(SceneCodec, CountBeyondTheRemainingBytesFailsBeforeAllocating) {
  const std::string file =
      std::string(S2SIM_SOURCE_DIR) + "/tests/fuzz/scene_codec/oom_object_count.bin";
  std::ifstream in(file, std::ios::binary);
  ASSERT_TRUE(in) << file;
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  ASSERT_EQ(bytes.size(), 2934u);
  try {
    decode_scene(bytes, "store.sqlite: scene f3408cebbfbf214c");
    FAIL() << "decoded";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("store.sqlite: scene f3408cebbfbf214c"), std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("implausible object count 37346"), std::string::npos)
        << e.what();
  }
}

TEST(SceneCodec, ValidateRejectsNonFiniteAndBadFields) {
  const auto expect_error = [](Scene s, const std::string& fragment) {
    try {
      validate_scene(s, "x.json");
      FAIL() << "no error for " << fragment;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    }
  };
  Scene s = testing::make_scene(0);
  validate_scene(s, "x.json");
  Scene nan = s;
  nan.ego[17].ay = std::nan("");
  expect_error(nan, "ego[17].ay");
  Scene bad_token = s;
  bad_token.token = "XYZ";
  expect_error(bad_token, "token");
  Scene dup = s;
  dup.objects[1].token = dup.objects[0].token;
  expect_error(dup, "objects[1].token");
  Scene zero = s;
  zero.objects[2].width = 0.0;
  expect_error(zero, "objects[2].width");
  Scene inf = s;
  inf.objects[0].samples[30].vx = INFINITY;
  expect_error(inf, "objects[0].samples[30].vx");
  Scene no_route = s;
  no_route.route_roadblock_ids.clear();
  expect_error(no_route, "route_roadblock_ids");
}

}  // namespace
}  // namespace s2sim::scenarios
