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
