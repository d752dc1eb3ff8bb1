// InternVL's grids and tiles against python/s2sim/models/s2vla/tiling.py (the numbers below are
// tiles_uint8's on the same synthetic image).
#include <cstdlib>
#include <numeric>

#include <gtest/gtest.h>

#include <s2sim/sensors/internvl_tiles.h>

namespace s2sim::sensors {
namespace {

TEST(InternvlGrid, MatchesTheGridsOfThePythonTiling) {
  const TileGrid hd = internvl_grid(1920, 1080);
  EXPECT_EQ(hd.cols, 4);
  EXPECT_EQ(hd.rows, 2);
  EXPECT_EQ(hd.patches(), 9);
  EXPECT_EQ(internvl_grid(960, 540).patches(), 3);  // 2 x 1 wins: 960 * 540 < 0.5 * 448^2 * 8
  EXPECT_EQ(internvl_grid(1024, 256).patches(), 5);
  const TileGrid wide = internvl_grid(3000, 1000);
  EXPECT_EQ(wide.cols, 6);
  EXPECT_EQ(wide.rows, 2);
  EXPECT_EQ(internvl_grid(448, 448).patches(), 1);  // one tile, no thumbnail
}

// A smooth synthetic CAM_F0: channel c at (x, y) is (x / 8 + y / 6 + 40 c) mod 256.
CameraImage smooth_image() {
  CameraImage image;
  image.width = 1920;
  image.height = 1080;
  image.rgb.resize(1920u * 1080u * 3u);
  for (int y = 0; y < 1080; ++y) {
    for (int x = 0; x < 1920; ++x) {
      for (int c = 0; c < 3; ++c) {
        image.rgb[(static_cast<std::size_t>(y) * 1920 + x) * 3 + c] =
            static_cast<std::uint8_t>((x / 8 + y / 6 + c * 40) % 256);
      }
    }
  }
  return image;
}

int at(const std::vector<std::uint8_t>& tiles, int side, int patch, int c, int y, int x) {
  return tiles[((static_cast<std::size_t>(patch) * 3 + c) * side + y) * side + x];
}

TEST(InternvlTiles, FullTilesAgreeWithThePythonTilingToOneLevel) {
  const std::vector<std::uint8_t> t = internvl_tiles(smooth_image(), 448);
  ASSERT_EQ(t.size(), 9u * 3u * 448u * 448u);
  EXPECT_NEAR(at(t, 448, 0, 0, 0, 0), 0, 1);
  EXPECT_NEAR(at(t, 448, 3, 1, 112, 224), 16, 1);
  EXPECT_NEAR(at(t, 448, 8, 2, 49, 7), 103, 1);  // the thumbnail
  EXPECT_NEAR(at(t, 448, 5, 0, 447, 447), 42, 1);
  EXPECT_NEAR(at(t, 448, 7, 2, 10, 298), 135, 1);
  const double sum = std::accumulate(t.begin(), t.end(), 0.0);
  EXPECT_NEAR(sum / 691879701.0, 1.0, 1e-4);
}

TEST(InternvlTiles, TinyTilesArePooledByFour) {
  const std::vector<std::uint8_t> t = internvl_tiles(smooth_image(), 112);
  ASSERT_EQ(t.size(), 9u * 3u * 112u * 112u);
  EXPECT_NEAR(at(t, 112, 0, 0, 0, 0), 0, 1);
  EXPECT_NEAR(at(t, 112, 3, 1, 28, 56), 16, 1);
  EXPECT_NEAR(at(t, 112, 8, 2, 12, 7), 115, 1);
  EXPECT_NEAR(at(t, 112, 5, 0, 111, 111), 42, 1);
  EXPECT_NEAR(at(t, 112, 7, 2, 10, 74), 141, 1);
  const double sum = std::accumulate(t.begin(), t.end(), 0.0);
  EXPECT_NEAR(sum / 43238776.0, 1.0, 1e-4);
  EXPECT_THROW(internvl_tiles(smooth_image(), 100), std::invalid_argument);
}

}  // namespace
}  // namespace s2sim::sensors
