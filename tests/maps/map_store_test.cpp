#include <cstdlib>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <unistd.h>

#include <s2sim/maps/map_store.h>
#include <s2sim/sim/input_error.h>

namespace s2sim::maps {
namespace {

namespace fs = std::filesystem;
const std::string kData = std::string(S2SIM_SOURCE_DIR) + "/tests/data/maps/";

class MapStore : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("s2sim_map_store_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "cache");
    ::setenv("S2SIM_CACHE_DIR", (dir_ / "cache").c_str(), 1);
    // A private copy of a network and its parking file, so the test can edit them.
    fs::copy_file(kData + "two_lane_road.net.xml", dir_ / "two_lane_road.net.xml");
    fs::copy_file(kData + "two_lane_road.parking.add.xml", dir_ / "two_lane_road.parking.add.xml");
  }
  void TearDown() override {
    ::unsetenv("S2SIM_CACHE_DIR");
    fs::remove_all(dir_);
  }
  std::string net() const { return (dir_ / "two_lane_road.net.xml").string(); }
  fs::path dir_;
};

TEST_F(MapStore, SecondLoadComesFromTheCacheAndEqualsTheImport) {
  const LoadedMap first = load_map(net());
  EXPECT_FALSE(first.from_cache);
  EXPECT_TRUE(fs::exists(first.cache_file));
  EXPECT_EQ(fs::path(first.cache_file).parent_path(), dir_ / "cache");
  const LoadedMap second = load_map(net());
  EXPECT_TRUE(second.from_cache);
  EXPECT_EQ(second.cache_file, first.cache_file);
  // The compiled map is the imported one, field for field where it matters.
  const MapData& a = first.map.data();
  const MapData& b = second.map.data();
  EXPECT_EQ(serialize_map_data(a), serialize_map_data(b));
  EXPECT_EQ(b.additional_files.size(), 1u);
  ASSERT_EQ(a.polygons.size(), b.polygons.size());
  for (std::size_t i = 0; i < a.polygons.size(); ++i) {
    ASSERT_EQ(a.polygons[i].ring.size(), b.polygons[i].ring.size());
    for (std::size_t k = 0; k < a.polygons[i].ring.size(); ++k) {
      EXPECT_EQ(a.polygons[i].ring[k].x, b.polygons[i].ring[k].x);
      EXPECT_EQ(a.polygons[i].ring[k].y, b.polygons[i].ring[k].y);
    }
  }
  EXPECT_EQ(second.map.count(MapLayer::kCarparkArea), 1u);
  EXPECT_EQ(second.map.carparks()[0].lane, first.map.carparks()[0].lane);
  EXPECT_EQ(second.map.carparks()[0].capacity, 4);
  EXPECT_TRUE(second.map.in_drivable_area({30.0, -4.5}));
  // Keyed by SHA-256: 64 hex digits in the file name and the content hash.
  EXPECT_EQ(b.content_hash.size(), 64u);
  const std::string name = fs::path(first.cache_file).filename().string();
  ASSERT_TRUE(name.ends_with(".s2map")) << name;
  const std::string key = name.substr(name.size() - 6 - 64, 64);
  EXPECT_EQ(key.find_first_not_of("0123456789abcdef"), std::string::npos) << name;
  EXPECT_EQ(name[name.size() - 6 - 65], '-') << name;
}

TEST_F(MapStore, EditingASourceFileChangesTheKey) {
  const LoadedMap first = load_map(net());
  {
    std::ofstream add(dir_ / "two_lane_road.parking.add.xml", std::ios::trunc);
    add << "<additional>\n  <parkingArea id=\"Q\" lane=\"E_1\" startPos=\"10\" endPos=\"30\"/>\n"
           "</additional>\n";
  }
  const LoadedMap edited = load_map(net());
  EXPECT_FALSE(edited.from_cache);
  EXPECT_NE(edited.cache_file, first.cache_file);
  ASSERT_EQ(edited.map.count(MapLayer::kCarparkArea), 1u);
  EXPECT_EQ(edited.map.carparks()[0].id, "Q");
}

TEST_F(MapStore, CorruptOrTruncatedCacheFilesAreRebuiltNotTrusted) {
  const LoadedMap first = load_map(net());
  const std::string good = serialize_map_data(first.map.data());
  // Flip one byte in the payload: the checksum no longer matches.
  std::string bad = good;
  bad[bad.size() / 2] ^= 0x5a;
  EXPECT_FALSE(deserialize_map_data(bad).has_value());
  EXPECT_FALSE(deserialize_map_data(good.substr(0, good.size() - 3)).has_value());
  EXPECT_FALSE(deserialize_map_data("").has_value());
  EXPECT_FALSE(deserialize_map_data("S2SIMMAP").has_value());
  std::string other_version = good;
  other_version[8] = 99;  // format version field
  EXPECT_FALSE(deserialize_map_data(other_version).has_value());
  { std::ofstream(first.cache_file, std::ios::binary | std::ios::trunc) << bad; }
  const LoadedMap again = load_map(net());
  EXPECT_FALSE(again.from_cache);
  EXPECT_EQ(again.map.lanes().size(), 2u);
  EXPECT_TRUE(load_map(net()).from_cache);  // the rebuilt file replaced the corrupt one
}

TEST_F(MapStore, ACachedMapKeepsItsIndicesAndAnswersAsTheImport) {
  const LoadedMap first = load_map(net());
  const LoadedMap second = load_map(net());
  ASSERT_TRUE(second.from_cache);
  // The stored triangulation and grid are the built ones, byte for byte.
  EXPECT_EQ(second.map.built_indices(), first.map.built_indices());
  EXPECT_EQ(second.map.polygon_index().stats().triangles,
            first.map.polygon_index().stats().triangles);
  // And every query agrees, on a 0.37 m lattice over the road (borders included by chance).
  int inside = 0;
  for (double x = -5.0; x <= 105.0; x += 0.37) {
    for (double y = -9.0; y <= 9.0; y += 0.37) {
      const Point2 p{x, y};
      ASSERT_EQ(second.map.in_drivable_area(p), first.map.in_drivable_area(p)) << x << "," << y;
      ASSERT_EQ(second.map.lanes_containing(p), first.map.lanes_containing(p)) << x << "," << y;
      inside += first.map.in_drivable_area(p) ? 1 : 0;
    }
  }
  EXPECT_GT(inside, 1000);
}

TEST_F(MapStore, OldFormatCacheFilesAreRebuiltNotMisread) {
  const LoadedMap first = load_map(net());
  const std::string data_only = serialize_map_data(first.map.data());
  const std::string full = serialize_compiled_map(first.map);
  ASSERT_TRUE(deserialize_compiled_map(full).has_value());
  // Format 4 held the map data alone (same layout, version 4, a valid checksum).
  std::string format4 = data_only;
  format4[8] = 4;
  EXPECT_FALSE(deserialize_compiled_map(format4).has_value());
  EXPECT_FALSE(deserialize_compiled_map(data_only).has_value());  // no indices
  std::string bad_index = full;
  bad_index[full.size() - 5] ^= 0x21;  // inside the indices: their checksum fails
  EXPECT_FALSE(deserialize_compiled_map(bad_index).has_value());
  EXPECT_FALSE(deserialize_compiled_map(full.substr(0, full.size() - 1)).has_value());
  // Indices of another map with a valid checksum: they do not fit and are not used.
  const LoadedMap other = load_map(kData + "signalised_t.net.xml");
  const std::string swapped = data_only + serialize_compiled_map(other.map).substr(
                                              serialize_map_data(other.map.data()).size());
  EXPECT_FALSE(deserialize_compiled_map(swapped).has_value());

  { std::ofstream(first.cache_file, std::ios::binary | std::ios::trunc) << format4; }
  const LoadedMap again = load_map(net());
  EXPECT_FALSE(again.from_cache);
  EXPECT_NE(again.cache_warning.find(first.cache_file + ": the compiled map cannot be used"),
            std::string::npos)
      << again.cache_warning;
  const LoadedMap third = load_map(net());
  EXPECT_TRUE(third.from_cache);  // the rebuilt file replaced the old one
  EXPECT_EQ(third.map.built_indices(), first.map.built_indices());
}

TEST_F(MapStore, TheCompiledMapHashFollowsTheData) {
  const LoadedMap first = load_map(net());
  const std::string hash = compiled_map_hash(first.map.data());
  EXPECT_EQ(hash.size(), 64u);
  EXPECT_EQ(compiled_map_hash(load_map(net()).map.data()), hash);
  MapData moved = first.map.data();
  moved.lanes[0].centreline[0].x += 1e-9;
  EXPECT_NE(compiled_map_hash(moved), hash);
}

TEST_F(MapStore, NoCacheOptionImportsAndWritesNothing) {
  const LoadedMap m = load_map(net(), {.use_cache = false, .import = {}});
  EXPECT_FALSE(m.from_cache);
  EXPECT_FALSE(fs::exists(m.cache_file));
}

TEST_F(MapStore, MapArgumentsResolveToFilesOrBundledMaps) {
  EXPECT_EQ(resolve_map_path(net()), net());
  EXPECT_EQ(resolve_map_path("highway"), bundled_maps_dir() + "/highway/highway.net.xml");
  try {
    resolve_map_path("no_such_map");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(),
                 "map 'no_such_map': no such file, and not a bundled map (urban_grid, arterial, "
                 "roundabouts, highway, west_oakland)");
  }
}

TEST(MapCacheDir, FollowsTheEnvironment) {
  ::setenv("S2SIM_CACHE_DIR", "/x/cache", 1);
  EXPECT_EQ(map_cache_dir(), "/x/cache");
  ::unsetenv("S2SIM_CACHE_DIR");
  ::setenv("XDG_CACHE_HOME", "/y", 1);
  EXPECT_EQ(map_cache_dir(), "/y/s2sim");
  ::unsetenv("XDG_CACHE_HOME");
  const char* home = std::getenv("HOME");
  if (home) {
    EXPECT_EQ(map_cache_dir(), std::string(home) + "/.cache/s2sim");
  }
}

}  // namespace
}  // namespace s2sim::maps
