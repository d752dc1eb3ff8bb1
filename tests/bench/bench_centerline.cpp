// Centerline::project, the query PDM-Closed's leader search and every progress score make, on a
// 240 m curved centreline with 0.5 m spacing (as prepare_scene builds them); points like scene
// objects (anywhere within 100 m) and like ego footprints (within 2 m of the line). "InOrder" is
// the previous search (chunks scanned from the first, pruned by the best distance so far), kept
// here as the before figure; both give identical answers (tests/scoring/centerline_test.cpp).
//   build/tests/bench/bench_centerline
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include <benchmark/benchmark.h>

#include <s2sim/scoring/centerline.h>

namespace s2sim::scoring {
namespace {

std::vector<Point2> curved_line() {
  std::vector<Point2> pts;
  for (int i = 0; i <= 480; ++i) {
    const double s = 0.5 * i;
    pts.push_back({s, 20.0 * std::sin(s / 60.0)});
  }
  return pts;
}

// A fixed pseudo-random sequence (the same points every run).
std::vector<Point2> points_near(const std::vector<Point2>& line, double spread_m) {
  std::vector<Point2> out;
  std::uint64_t state = 12345;
  const auto next = [&state] {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return static_cast<double>(state >> 11) / static_cast<double>(1ULL << 53);
  };
  for (int i = 0; i < 1024; ++i) {
    const Point2& on =
        line[static_cast<std::size_t>(next() * static_cast<double>(line.size() - 1))];
    out.push_back({on.x + (2.0 * next() - 1.0) * spread_m, on.y + (2.0 * next() - 1.0) * spread_m});
  }
  return out;
}

// The previous search: chunks of 16 segments in order.
struct InOrderLine {
  struct Chunk {
    double min_x, min_y, max_x, max_y;
    std::size_t first, last;
  };
  std::vector<Point2> pts;
  std::vector<Chunk> chunks;

  explicit InOrderLine(std::vector<Point2> points) : pts(std::move(points)) {
    const std::size_t segments = pts.size() - 1;
    for (std::size_t first = 0; first < segments; first += 16) {
      const std::size_t last = std::min(first + 16, segments);
      Chunk c{pts[first].x, pts[first].y, pts[first].x, pts[first].y, first, last};
      for (std::size_t i = first; i <= last; ++i) {
        c.min_x = std::min(c.min_x, pts[i].x);
        c.min_y = std::min(c.min_y, pts[i].y);
        c.max_x = std::max(c.max_x, pts[i].x);
        c.max_y = std::max(c.max_y, pts[i].y);
      }
      chunks.push_back(c);
    }
  }
  std::size_t nearest(const Point2& p) const {
    double best = std::numeric_limits<double>::infinity();
    std::size_t best_i = 0;
    for (const Chunk& c : chunks) {
      const double dx = std::max({c.min_x - p.x, 0.0, p.x - c.max_x});
      const double dy = std::max({c.min_y - p.y, 0.0, p.y - c.max_y});
      if (std::sqrt(dx * dx + dy * dy) * (1.0 - 1e-9) > best) continue;
      for (std::size_t i = c.first; i < c.last; ++i) {
        const double d = point_to_segment_distance(p, pts[i], pts[i + 1]);
        if (d < best) {
          best = d;
          best_i = i;
        }
      }
    }
    return best_i;
  }
};

void BM_Project(benchmark::State& state) {
  const std::vector<Point2> pts = curved_line();
  const Centerline line(pts);
  const std::vector<Point2> queries = points_near(pts, static_cast<double>(state.range(0)));
  std::size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(line.project(queries[i++ % queries.size()]));
}

void BM_ProjectInOrder(benchmark::State& state) {
  const std::vector<Point2> pts = curved_line();
  const InOrderLine line(pts);
  const std::vector<Point2> queries = points_near(pts, static_cast<double>(state.range(0)));
  std::size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(line.nearest(queries[i++ % queries.size()]));
}

// Argument: how far (m) the points lie from the line in x and y.
BENCHMARK(BM_Project)->Arg(2)->Arg(100);
BENCHMARK(BM_ProjectInOrder)->Arg(2)->Arg(100);

}  // namespace
}  // namespace s2sim::scoring

BENCHMARK_MAIN();
