#pragma once

#include <cstdint>
#include <vector>

#include <s2sim/sensors/camera_renderer.h>

namespace s2sim::sensors {

// InternVL's dynamic tiling of an image into 448 px patches (S2-VLA's CAM_F0 input), as
// python/s2sim/models/s2vla/tiling.py does it.
inline constexpr int kInternvlTilePx = 448;

// The (cols x rows) grid InternVL picks: among grids with min_tiles..max_tiles tiles, by tile
// count, the aspect ratio closest to width / height; on a tie the larger grid wins only if
// width * height > 0.5 * 448^2 * tiles. 1920 x 1080 gives 4 x 2.
struct TileGrid {
  int cols = 1;
  int rows = 1;
  // Tiles plus the thumbnail InternVL appends when there is more than one tile.
  int patches() const { return cols * rows + (cols * rows > 1 ? 1 : 0); }
};
TileGrid internvl_grid(int width_px, int height_px, int min_tiles = 1, int max_tiles = 12);

// The patches before normalisation, patches x 3 x tile_px x tile_px uint8 (channel-first, the
// `cam_f0_tiles` layout): the image resized to 448 cols x 448 rows with antialiased bicubic
// interpolation (torch's interpolate(mode="bicubic", antialias=True): a = -0.5, support scaled
// by the downscale factor, horizontal pass first, float accumulation), rounded half to even,
// cut row-major, the 448 x 448 thumbnail last; then, for tile_px < 448, each tile averaged over
// (448 / tile_px)^2 blocks and rounded again (tiling.tiles_uint8(image, pool=448 / tile_px)).
// tile_px must divide 448. Values agree with the Python path to within one level.
std::vector<std::uint8_t> internvl_tiles(const CameraImage& image, int tile_px, int min_tiles = 1,
                                         int max_tiles = 12);

}  // namespace s2sim::sensors
