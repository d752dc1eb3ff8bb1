#include "s2sim/sensors/internvl_tiles.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace s2sim::sensors {
namespace {

// PIL's / torch's antialiasing bicubic kernel (a = -0.5).
double bicubic_aa(double x) {
  constexpr double a = -0.5;
  x = std::abs(x);
  if (x < 1.0) return ((a + 2.0) * x - (a + 3.0)) * x * x + 1.0;
  if (x < 2.0) return (((x - 5.0) * x + 8.0) * x - 4.0) * a;
  return 0.0;
}

// Per output index: the first input index and the normalised weights (torch's
// _compute_indices_weights_aa with align_corners=False).
struct Taps {
  std::vector<int> first;
  std::vector<int> count;
  std::vector<float> weights;  // count.size() x max_count
  int max_count = 0;
};

Taps taps_of(int in_size, int out_size) {
  const double scale = static_cast<double>(in_size) / out_size;
  const double support = scale >= 1.0 ? 2.0 * scale : 2.0;
  const double inv_scale = scale >= 1.0 ? 1.0 / scale : 1.0;
  Taps t;
  t.max_count = static_cast<int>(std::ceil(support)) * 2 + 1;
  t.first.resize(static_cast<std::size_t>(out_size));
  t.count.resize(static_cast<std::size_t>(out_size));
  t.weights.assign(static_cast<std::size_t>(out_size) * t.max_count, 0.0f);
  for (int i = 0; i < out_size; ++i) {
    const double center = scale * (i + 0.5);
    const int lo = std::max(static_cast<int>(center - support + 0.5), 0);
    const int n = std::min(static_cast<int>(center + support + 0.5), in_size) - lo;
    double total = 0.0;
    std::vector<double> w(static_cast<std::size_t>(t.max_count));
    const int kept = std::min(n, t.max_count);
    for (int j = 0; j < kept; ++j) {
      w[static_cast<std::size_t>(j)] = bicubic_aa((j + lo - center + 0.5) * inv_scale);
      total += w[static_cast<std::size_t>(j)];
    }
    t.first[static_cast<std::size_t>(i)] = lo;
    t.count[static_cast<std::size_t>(i)] = kept;
    for (int j = 0; j < kept; ++j) {
      t.weights[static_cast<std::size_t>(i) * t.max_count + j] =
          static_cast<float>(total != 0.0 ? w[static_cast<std::size_t>(j)] / total : 0.0);
    }
  }
  return t;
}

// The image (H x W x 3 uint8) resized to out_w x out_h, channel-first, rounded to 0..255.
std::vector<std::uint8_t> resize_chw(const CameraImage& image, int out_w, int out_h) {
  const int in_w = image.width, in_h = image.height;
  const Taps tx = taps_of(in_w, out_w), ty = taps_of(in_h, out_h);
  // Horizontal pass into float planes (in_h x out_w per channel).
  std::vector<float> wide(static_cast<std::size_t>(3) * in_h * out_w);
  for (int y = 0; y < in_h; ++y) {
    const std::uint8_t* row = &image.rgb[static_cast<std::size_t>(y) * in_w * 3];
    for (int x = 0; x < out_w; ++x) {
      const int lo = tx.first[static_cast<std::size_t>(x)],
                n = tx.count[static_cast<std::size_t>(x)];
      const float* w = &tx.weights[static_cast<std::size_t>(x) * tx.max_count];
      float acc[3] = {0.0f, 0.0f, 0.0f};
      for (int j = 0; j < n; ++j) {
        const std::uint8_t* p = row + static_cast<std::size_t>(lo + j) * 3;
        for (int c = 0; c < 3; ++c) acc[c] += w[j] * static_cast<float>(p[c]);
      }
      for (int c = 0; c < 3; ++c) {
        wide[(static_cast<std::size_t>(c) * in_h + y) * out_w + x] = acc[c];
      }
    }
  }
  std::vector<std::uint8_t> out(static_cast<std::size_t>(3) * out_h * out_w);
  for (int c = 0; c < 3; ++c) {
    const float* plane = &wide[static_cast<std::size_t>(c) * in_h * out_w];
    for (int y = 0; y < out_h; ++y) {
      const int lo = ty.first[static_cast<std::size_t>(y)],
                n = ty.count[static_cast<std::size_t>(y)];
      const float* w = &ty.weights[static_cast<std::size_t>(y) * ty.max_count];
      for (int x = 0; x < out_w; ++x) {
        float acc = 0.0f;
        for (int j = 0; j < n; ++j)
          acc += w[j] * plane[static_cast<std::size_t>(lo + j) * out_w + x];
        out[(static_cast<std::size_t>(c) * out_h + y) * out_w + x] =
            static_cast<std::uint8_t>(std::clamp(std::nearbyint(acc), 0.0f, 255.0f));
      }
    }
  }
  return out;
}

// One tile of a channel-first picture (width `stride_w`), pooled by `pool`, appended to `out`.
void append_tile(std::vector<std::uint8_t>& out, const std::vector<std::uint8_t>& chw, int height,
                 int stride_w, int x0, int y0, int pool) {
  const int side = kInternvlTilePx / pool;
  const float inv_area = 1.0f / static_cast<float>(pool * pool);
  for (int c = 0; c < 3; ++c) {
    for (int y = 0; y < side; ++y) {
      for (int x = 0; x < side; ++x) {
        int sum = 0;
        for (int dy = 0; dy < pool; ++dy) {
          const std::size_t row =
              (static_cast<std::size_t>(c) * height + y0 + y * pool + dy) * stride_w + x0 +
              x * pool;
          for (int dx = 0; dx < pool; ++dx) sum += chw[row + dx];
        }
        out.push_back(
            static_cast<std::uint8_t>(std::nearbyint(static_cast<float>(sum) * inv_area)));
      }
    }
  }
}

}  // namespace

TileGrid internvl_grid(int width_px, int height_px, int min_tiles, int max_tiles) {
  if (width_px < 1 || height_px < 1) {
    throw std::invalid_argument("tiling: image size " + std::to_string(width_px) + "x" +
                                std::to_string(height_px) + " must be positive");
  }
  const double aspect = static_cast<double>(width_px) / height_px;
  const double area = static_cast<double>(width_px) * height_px;
  double best_diff = INFINITY;
  TileGrid best;
  // InternVL sorts its grids by tile count only and keeps CPython's set order within a count;
  // here a count's grids go by columns. That differs only for an aspect exactly midway between
  // two ratios of one count, which no rig's camera has.
  for (int n = min_tiles; n <= max_tiles; ++n) {
    for (int cols = 1; cols <= n; ++cols) {
      if (n % cols) continue;
      const int rows = n / cols;
      const double diff = std::abs(aspect - static_cast<double>(cols) / rows);
      if (diff < best_diff) {
        best_diff = diff;
        best = {cols, rows};
      } else if (diff == best_diff &&
                 area > 0.5 * kInternvlTilePx * kInternvlTilePx * cols * rows) {
        best = {cols, rows};
      }
    }
  }
  return best;
}

std::vector<std::uint8_t> internvl_tiles(const CameraImage& image, int tile_px, int min_tiles,
                                         int max_tiles) {
  if (tile_px < 1 || kInternvlTilePx % tile_px != 0) {
    throw std::invalid_argument("tiling: tile size " + std::to_string(tile_px) +
                                " px does not divide 448");
  }
  if (image.rgb.size() != static_cast<std::size_t>(image.width) * image.height * 3) {
    throw std::invalid_argument("tiling: RGB buffer size does not match the image");
  }
  const TileGrid grid = internvl_grid(image.width, image.height, min_tiles, max_tiles);
  const int pool = kInternvlTilePx / tile_px;
  const int big_w = grid.cols * kInternvlTilePx, big_h = grid.rows * kInternvlTilePx;
  std::vector<std::uint8_t> out;
  out.reserve(static_cast<std::size_t>(grid.patches()) * 3 * tile_px * tile_px);
  const std::vector<std::uint8_t> resized = resize_chw(image, big_w, big_h);
  for (int r = 0; r < grid.rows; ++r) {
    for (int c = 0; c < grid.cols; ++c) {
      append_tile(out, resized, big_h, big_w, c * kInternvlTilePx, r * kInternvlTilePx, pool);
    }
  }
  if (grid.cols * grid.rows > 1) {
    const std::vector<std::uint8_t> thumb = resize_chw(image, kInternvlTilePx, kInternvlTilePx);
    append_tile(out, thumb, kInternvlTilePx, kInternvlTilePx, 0, 0, pool);
  }
  return out;
}

}  // namespace s2sim::sensors
