// Map benchmarks: drivable-area and lane queries, proximal polygons, BEV raster, centreline
// progress, import and cache load. Run explicitly, e.g.
//   build/tests/bench/bench_maps --benchmark_min_time=1
// The drivable-area target is <= 100 ns per query on the bundled maps.

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>
#include <unistd.h>

#include <s2sim/maps/centreline.h>
#include <s2sim/maps/lane_graph.h>
#include <s2sim/maps/map_store.h>
#include <s2sim/maps/polygon_index.h>
#include <s2sim/maps/sumo_import.h>
#include <s2sim/sensors/bev_raster.h>
#include <s2sim/sim/oriented_box.h>

namespace s2sim::maps {
namespace {

const char* const kMaps[] = {"urban_grid", "arterial", "roundabouts", "highway", "lust"};

std::string network_path(const std::string& name) {
  if (name == "lust") return std::string(S2SIM_SHARED_DIR) + "/data/maps/lust_city_centre.net.xml";
  return std::string(S2SIM_SOURCE_DIR) + "/maps/" + name + "/" + name + ".net.xml";
}

const Map& map_named(const std::string& name) {
  static std::map<std::string, std::unique_ptr<Map>> maps;
  auto& slot = maps[name];
  if (!slot) slot = std::make_unique<Map>(import_sumo_network(network_path(name)));
  return *slot;
}

// Where a scorer asks: the corners and centre of a Pacifica box every metre along the lanes,
// shifted sideways by up to 1 m and turned by up to 0.2 rad (about 1/4 of them off the road).
std::vector<Point2> ego_points(const Map& map, bool shuffled = true) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> lateral(-1.0, 1.0), yaw(-0.2, 0.2);
  std::vector<Point2> pts;
  for (const Lane& lane : map.lanes()) {
    const Centreline c(lane.centreline);
    for (double s = 0.0; s <= c.length(); s += 1.0) {
      Pose2 p = c.pose_at(s);
      const double d = lateral(rng);
      p = {p.x - std::sin(p.heading) * d, p.y + std::cos(p.heading) * d, p.heading + yaw(rng)};
      const auto f = sim::ego_footprint(p, sim::pacifica_parameters());
      for (const Point2& q : f.corners) pts.push_back(q);
      pts.push_back(f.center);
    }
  }
  if (shuffled) std::shuffle(pts.begin(), pts.end(), rng);
  return pts;
}

std::vector<Point2> uniform_points(const Map& map, std::size_t n) {
  std::mt19937 rng(2);
  const Bounds b = map.bounds();
  std::uniform_real_distribution<double> ux(b.min_x, b.max_x), uy(b.min_y, b.max_y);
  std::vector<Point2> pts(n);
  for (Point2& p : pts) p = {ux(rng), uy(rng)};
  return pts;
}

void BM_InDrivableArea_EgoPoints(benchmark::State& state, const char* name) {
  const Map& map = map_named(name);
  const std::vector<Point2> pts = ego_points(map);
  std::size_t i = 0, inside = 0;
  for (auto _ : state) {
    inside += map.in_drivable_area(pts[i]);
    if (++i == pts.size()) i = 0;
  }
  benchmark::DoNotOptimize(inside);
  state.counters["points"] = static_cast<double>(pts.size());
  state.counters["ns_per_query"] =
      benchmark::Counter(static_cast<double>(state.iterations()),
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

// The same points in lane order: consecutive queries are near each other, as a scorer's are
// (5 points of one box, then the next time step).
void BM_InDrivableArea_AlongLanes(benchmark::State& state, const char* name) {
  const Map& map = map_named(name);
  const std::vector<Point2> pts = ego_points(map, false);
  std::size_t i = 0, inside = 0;
  for (auto _ : state) {
    inside += map.in_drivable_area(pts[i]);
    if (++i == pts.size()) i = 0;
  }
  benchmark::DoNotOptimize(inside);
  state.counters["inside"] = static_cast<double>(inside) / static_cast<double>(state.iterations());
}

void BM_InDrivableArea_Uniform(benchmark::State& state, const char* name) {
  const Map& map = map_named(name);
  const std::vector<Point2> pts = uniform_points(map, 1 << 20);
  std::size_t i = 0, inside = 0;
  for (auto _ : state) {
    inside += map.in_drivable_area(pts[i]);
    if (++i == pts.size()) i = 0;
  }
  benchmark::DoNotOptimize(inside);
}

void BM_LanesContaining(benchmark::State& state, const char* name) {
  const Map& map = map_named(name);
  const std::vector<Point2> pts = ego_points(map);
  std::size_t i = 0, hits = 0;
  std::vector<std::uint32_t> out;
  for (auto _ : state) {
    out.clear();
    map.polygon_index().polygons_containing(pts[i], kLaneLayers, out);
    hits += out.size();
    if (++i == pts.size()) i = 0;
  }
  benchmark::DoNotOptimize(hits);
}

void BM_ProximalPolygons100m(benchmark::State& state, const char* name) {
  const Map& map = map_named(name);
  const std::vector<Point2> pts = uniform_points(map, 256);
  const LayerMask layers = kDrivableLayers | kLaneLayers;
  std::size_t i = 0, n = 0;
  for (auto _ : state) {
    n += map.proximal_polygons(pts[i], 100.0, layers).size();
    if (++i == pts.size()) i = 0;
  }
  state.counters["polygons"] = static_cast<double>(n) / static_cast<double>(state.iterations());
}

void BM_ProximalIndexBuild100m(benchmark::State& state, const char* name) {
  // What the scorer does per scene: build a PolygonIndex from NAVSIM's 200 m x 200 m patch.
  const Map& map = map_named(name);
  const std::vector<Point2> pts = uniform_points(map, 16);
  std::size_t i = 0;
  for (auto _ : state) {
    PolygonIndex index(map.proximal_polygons(pts[i], 100.0, kDrivableLayers | kLaneLayers));
    benchmark::DoNotOptimize(index.size());
    if (++i == pts.size()) i = 0;
  }
}

void BM_NearestLane(benchmark::State& state, const char* name) {
  const Map& map = map_named(name);
  const std::vector<Point2> pts = ego_points(map);
  std::size_t i = 0, found = 0;
  for (auto _ : state) {
    found += map.nearest_lane({pts[i].x, pts[i].y, 0.0}, 5.0).has_value();
    if (++i == pts.size()) i = 0;
  }
  benchmark::DoNotOptimize(found);
}

void BM_RasterizeMapHead(benchmark::State& state, const char* name) {
  const Map& map = map_named(name);
  std::vector<Pose2> poses;
  for (const Lane& l : map.lanes()) {
    if (!l.is_connector) poses.push_back(Centreline(l.centreline).pose_at(l.length_m / 2));
  }
  std::size_t i = 0;
  for (auto _ : state) {
    const sensors::BevRaster r =
        sensors::rasterize_bev(map, poses[i], sensors::s2sim_vla_map_head());
    benchmark::DoNotOptimize(r.masks[0].data());
    if (++i == poses.size()) i = 0;
  }
}

void BM_CentrelineProgress(benchmark::State& state) {
  // A 500-point route centreline (NAVSIM projects ~41 poses x 15 proposals on it per scene).
  std::vector<Point2> pts;
  for (int k = 0; k < 500; ++k) pts.push_back({k * 1.0, 5.0 * std::sin(k * 0.05)});
  const Centreline c(pts);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> ux(0.0, 500.0), uy(-10.0, 10.0);
  std::vector<Point2> q(1024);
  for (Point2& p : q) p = {ux(rng), uy(rng)};
  std::size_t i = 0;
  double sum = 0;
  for (auto _ : state) {
    sum += c.progress(q[i]);
    i = (i + 1) & 1023;
  }
  benchmark::DoNotOptimize(sum);
}

void BM_Import(benchmark::State& state, const char* name) {
  for (auto _ : state) {
    const Map map(import_sumo_network(network_path(name)));
    benchmark::DoNotOptimize(map.polygons().size());
  }
}

// One lane of N points (a gentle S-curve, 0.5 m apart): import time must grow near-linearly
// with N (it was quadratic: 8,000 points took 22 s).
void BM_ImportLongLane(benchmark::State& state) {
  const auto points = static_cast<int>(state.range(0));
  const auto file = std::filesystem::temp_directory_path() /
                    ("s2sim_bench_lane_" + std::to_string(::getpid()) + ".net.xml");
  {
    std::ofstream out(file);
    out << "<net version=\"1.9\">\n<edge id=\"E\" from=\"A\" to=\"B\">\n"
           "<lane id=\"E_0\" index=\"0\" speed=\"13.89\" shape=\"";
    char buf[64];
    for (int i = 0; i < points; ++i) {
      std::snprintf(buf, sizeof buf, "%s%.2f,%.2f", i ? " " : "", i * 0.5,
                    20.0 * std::sin(i * 0.005));
      out << buf;
    }
    out << "\"/>\n</edge>\n</net>\n";
  }
  for (auto _ : state) {
    const Map map(import_sumo_network(file.string()));
    benchmark::DoNotOptimize(map.polygons().size());
  }
  std::filesystem::remove(file);
}

// The index of one polygon of N vertices (a scoring case's drivable polygon: 100,000 points took
// 16.7 s to index).
void BM_IndexLargePolygon(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  MapPolygon poly{"big", MapLayer::kRoadblock, {}, {}};
  for (std::size_t i = 0; i < n; ++i) {
    const double a = 2.0 * M_PI * static_cast<double>(i) / static_cast<double>(n);
    const double r = 100.0 + 5.0 * std::sin(40.0 * a);
    poly.ring.push_back({r * std::cos(a), r * std::sin(a)});
  }
  for (auto _ : state) {
    const PolygonIndex index({poly}, 1.0);
    benchmark::DoNotOptimize(index.stats().triangles);
  }
}

void BM_LoadFromCache(benchmark::State& state, const char* name) {
  const auto dir =
      std::filesystem::temp_directory_path() / ("s2sim_bench_cache_" + std::to_string(::getpid()));
  ::setenv("S2SIM_CACHE_DIR", dir.c_str(), 1);
  load_map(network_path(name));  // fills the cache
  for (auto _ : state) {
    const LoadedMap m = load_map(network_path(name));
    if (!m.from_cache) state.SkipWithError("not loaded from the cache");
    benchmark::DoNotOptimize(m.map.polygons().size());
  }
  std::filesystem::remove_all(dir);
  ::unsetenv("S2SIM_CACHE_DIR");
}

// What a cache load cost before format 5 kept the indices: the map data read from the file,
// then both polygon indices triangulated and gridded again.
void BM_LoadFromCacheRebuildingIndices(benchmark::State& state, const char* name) {
  const Map imported(import_sumo_network(network_path(name)));
  const std::string bytes = serialize_compiled_map(imported);
  for (auto _ : state) {
    std::optional<MapData> data = deserialize_map_data(
        std::string_view(bytes).substr(0, serialize_map_data(imported.data()).size()));
    const Map m(std::move(*data));
    benchmark::DoNotOptimize(m.polygons().size());
  }
}

// The same file read with its stored indices (what load_map does from format 5 on).
void BM_LoadFromCacheStoredIndices(benchmark::State& state, const char* name) {
  const Map imported(import_sumo_network(network_path(name)));
  const std::string bytes = serialize_compiled_map(imported);
  for (auto _ : state) {
    std::optional<Map> m = deserialize_compiled_map(bytes);
    if (!m) state.SkipWithError("the compiled map does not read back");
    benchmark::DoNotOptimize(m->polygons().size());
  }
}

void register_all() {
  for (const char* name : kMaps) {
    const std::string n(name);
    benchmark::RegisterBenchmark(("InDrivableArea/ego_points/" + n).c_str(),
                                 BM_InDrivableArea_EgoPoints, name);
    benchmark::RegisterBenchmark(("InDrivableArea/along_lanes/" + n).c_str(),
                                 BM_InDrivableArea_AlongLanes, name);
    benchmark::RegisterBenchmark(("InDrivableArea/uniform/" + n).c_str(), BM_InDrivableArea_Uniform,
                                 name);
    benchmark::RegisterBenchmark(("LanesContaining/" + n).c_str(), BM_LanesContaining, name);
    benchmark::RegisterBenchmark(("NearestLane/" + n).c_str(), BM_NearestLane, name);
    benchmark::RegisterBenchmark(("ProximalPolygons100m/" + n).c_str(), BM_ProximalPolygons100m,
                                 name)
        ->Unit(benchmark::kMicrosecond);
    benchmark::RegisterBenchmark(("ProximalIndexBuild100m/" + n).c_str(), BM_ProximalIndexBuild100m,
                                 name)
        ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("RasterizeMapHead/" + n).c_str(), BM_RasterizeMapHead, name)
        ->Unit(benchmark::kMicrosecond);
    benchmark::RegisterBenchmark(("Import/" + n).c_str(), BM_Import, name)
        ->Unit(benchmark::kMillisecond)
        ->Iterations(n == "lust" ? 1 : 3);
    benchmark::RegisterBenchmark(("LoadFromCache/" + n).c_str(), BM_LoadFromCache, name)
        ->Unit(benchmark::kMillisecond)
        ->Iterations(3);
    benchmark::RegisterBenchmark(("LoadFromCache/rebuilding_indices/" + n).c_str(),
                                 BM_LoadFromCacheRebuildingIndices, name)
        ->Unit(benchmark::kMillisecond)
        ->Iterations(3);
    benchmark::RegisterBenchmark(("LoadFromCache/stored_indices/" + n).c_str(),
                                 BM_LoadFromCacheStoredIndices, name)
        ->Unit(benchmark::kMillisecond)
        ->Iterations(3);
  }
  benchmark::RegisterBenchmark("CentrelineProgress/500_points", BM_CentrelineProgress);
  benchmark::RegisterBenchmark("ImportLongLane", BM_ImportLongLane)
      ->Arg(2000)
      ->Arg(8000)
      ->Arg(20000)
      ->Unit(benchmark::kMillisecond)
      ->Iterations(1);
  benchmark::RegisterBenchmark("IndexLargePolygon", BM_IndexLargePolygon)
      ->Arg(10000)
      ->Arg(100000)
      ->Unit(benchmark::kMillisecond)
      ->Iterations(1);
}

}  // namespace
}  // namespace s2sim::maps

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  s2sim::maps::register_all();
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
