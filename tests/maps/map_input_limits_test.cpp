// Bounds on what a network or a compiled-map cache may hold: coordinates, decompressed size,
// index size. Every input here is generated, so the tests stay small and fast.

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>

#include <gtest/gtest.h>
#include <unistd.h>
#include <zlib.h>

#include <s2sim/maps/map_store.h>
#include <s2sim/maps/polygon_index.h>
#include <s2sim/maps/sumo_import.h>
#include <s2sim/sim/input_error.h>

namespace s2sim::maps {
namespace {

namespace fs = std::filesystem;

// A one-edge network; line 4 is the lane, line 6 a junction.
std::string network(const std::string& lane_shape, const std::string& junction_x = "0.00",
                    const std::string& padding = "") {
  return "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
         "<net version=\"1.9\">\n"
         "    <edge id=\"E\" from=\"A\" to=\"B\">\n"
         "        <lane id=\"E_0\" index=\"0\" speed=\"13.89\" shape=\"" +
         lane_shape +
         "\"/>\n"
         "    </edge>\n"
         "    <junction id=\"A\" type=\"dead_end\" x=\"" +
         junction_x +
         "\" y=\"0.00\" shape=\"0.00,1.60 0.00,-1.60\"/>\n"
         "<!--" +
         padding + "-->\n</net>\n";
}

class MapInputLimits : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("s2sim_map_limits_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "cache");
    ::setenv("S2SIM_CACHE_DIR", (dir_ / "cache").c_str(), 1);
  }
  void TearDown() override {
    ::unsetenv("S2SIM_CACHE_DIR");
    fs::remove_all(dir_);
  }
  std::string write(const std::string& name, const std::string& text) const {
    const std::string path = (dir_ / name).string();
    std::ofstream(path, std::ios::binary) << text;
    return path;
  }
  std::string write_gz(const std::string& name, const std::string& text) const {
    const std::string path = (dir_ / name).string();
    gzFile gz = gzopen(path.c_str(), "wb9");
    EXPECT_NE(gz, nullptr);
    EXPECT_EQ(gzwrite(gz, text.data(), static_cast<unsigned>(text.size())),
              static_cast<int>(text.size()));
    gzclose(gz);
    return path;
  }
  std::string import_error(const std::string& path, ImportOptions options = {}) const {
    try {
      import_sumo_network(path, options);
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  }
  fs::path dir_;
};

TEST_F(MapInputLimits, HugeCoordinatesNameFileLineLaneAndPoint) {
  const std::string e12 = write("e12.net.xml", network("0.00,0.00 1000000000000.00,0.00"));
  EXPECT_EQ(import_error(e12), e12 +
                                   ":4: <lane id=\"E_0\">: attribute 'shape': point 1 "
                                   "\"1000000000000.00,0.00\" is outside the supported range "
                                   "|x|, |y| <= 2e7 m");
  const std::string e15 = write("e15.net.xml", network("0.00,-1e15 10.00,0.00"));
  EXPECT_EQ(import_error(e15), e15 +
                                   ":4: <lane id=\"E_0\">: attribute 'shape': point 0 "
                                   "\"0.00,-1e15\" is outside the supported range |x|, |y| <= "
                                   "2e7 m");
  const std::string junction = write("junction.net.xml", network("0,0 10,0", "1e15"));
  EXPECT_EQ(import_error(junction),
            junction +
                ":6: <junction id=\"A\">: attribute 'x': 1e15 is outside the supported range "
                "(magnitude <= 2e7 m)");
  // Just outside and just inside the bound.
  EXPECT_NE(import_error(write("over.net.xml", network("0,0 20000000.01,0"))), "");
  EXPECT_EQ(import_error(write("at.net.xml", network("0,0 20000000,0"))), "");
}

TEST_F(MapInputLimits, NanAndInfinityStringsAreNotPoints) {
  const std::string nan = write("nan.net.xml", network("0.00,0.00 nan,0.00"));
  EXPECT_EQ(import_error(nan),
            nan + ":4: <lane id=\"E_0\">: attribute 'shape': \"nan,0.00\" is not an x,y point");
  const std::string inf = write("inf.net.xml", network("0.00,0.00 10.00,-inf"));
  EXPECT_EQ(import_error(inf),
            inf + ":4: <lane id=\"E_0\">: attribute 'shape': \"10.00,-inf\" is not an x,y point");
  const std::string x = write("x.net.xml", network("0,0 10,0", "NaN"));
  EXPECT_EQ(import_error(x),
            x + ":6: <junction id=\"A\">: attribute 'x' is not a finite number: \"NaN\"");
}

TEST_F(MapInputLimits, UnshiftedUtmCoordinatesImport) {
  // Southern-hemisphere UTM without SUMO's offset: northings near 10,000 km.
  const std::string utm =
      write("utm.net.xml", network("833000.00,9999000.00 833100.00,9999000.00", "833000.00"));
  const LoadedMap m = load_map(utm, {.use_cache = false});
  EXPECT_EQ(m.map.lanes().size(), 1u);
  EXPECT_TRUE(m.map.in_drivable_area({833050.0, 9999000.5}));
  EXPECT_FALSE(m.map.in_drivable_area({833050.0, 9999002.0}));
}

TEST_F(MapInputLimits, InflatingStopsAtTheBound) {
  const std::size_t limit = std::size_t{1} << 20;
  const std::string base = network("0,0 10,0");
  // Highly compressible: limit + 1 bytes inflate from ~1 KiB.
  const std::string big = network("0,0 10,0", "0.00", std::string(limit + 1 - base.size(), ' '));
  ASSERT_EQ(big.size(), limit + 1);
  const std::string gz = write_gz("bomb.net.xml.gz", big);
  EXPECT_LT(fs::file_size(gz), 8192u);
  EXPECT_EQ(import_error(gz, {.max_file_bytes = limit}),
            gz + ": inflates to more than 1048576 bytes (the limit for map files)");
  // Exactly at the limit still imports.
  const std::string fits = write_gz(
      "fits.net.xml.gz", network("0,0 10,0", "0.00", std::string(limit - base.size(), ' ')));
  EXPECT_EQ(import_error(fits, {.max_file_bytes = limit}), "");
  const std::string plain = write("big.net.xml", big);
  EXPECT_EQ(import_error(plain, {.max_file_bytes = limit}),
            plain + ": holds more than 1048576 bytes (the limit for map files)");
  // load_map hashes the files first: the same bound applies there.
  try {
    load_map(gz, {.use_cache = true, .import = {.max_file_bytes = limit}});
    FAIL() << "loaded";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              gz + ": inflates to more than 1048576 bytes (the limit for map files)");
  }
  EXPECT_EQ(kMaxMapFileBytes, std::size_t{512} << 20);
}

std::string straight_shape(std::size_t points) {
  std::string shape;
  for (std::size_t i = 0; i < points; ++i) {
    shape += (i ? " " : "") + std::to_string(i * 0.5) + ",0.00";
  }
  return shape;
}

TEST_F(MapInputLimits, ShapesAboveThePointLimitAreRefusedAndLongOnesWarned) {
  const std::string over = write("over.net.xml", network(straight_shape(10001)));
  EXPECT_EQ(import_error(over), over +
                                    ":4: <lane id=\"E_0\">: attribute 'shape' has 10001 points; "
                                    "at most 10000 are supported");
  const std::string junction = write(
      "junction.net.xml",
      network("0,0 10,0")
          .replace(network("0,0 10,0").find("0.00,1.60 0.00,-1.60"), 20, straight_shape(12000)));
  EXPECT_NE(import_error(junction).find(":6: <junction id=\"A\">: attribute 'shape' has 12000 "
                                        "points; at most 10000 are supported"),
            std::string::npos);
  const std::string warned = write("warned.net.xml", network(straight_shape(2001)));
  const MapData data = import_sumo_network(warned);
  ASSERT_EQ(data.warnings.size(), 1u);
  EXPECT_EQ(data.warnings[0],
            warned + ":4: lane 'E_0' has 2001 points; importing lanes this long takes seconds");
  EXPECT_TRUE(
      import_sumo_network(write("fine.net.xml", network(straight_shape(2000)))).warnings.empty());
}

MapPolygon square(const std::string& id, double x, double y, double size) {
  return {
      id, MapLayer::kRoadblock, {{x, y}, {x + size, y}, {x + size, y + size}, {x, y + size}}, {}};
}

TEST(PolygonIndexLimits, LongThinExtentKeepsTheGridBounded) {
  // 4e7 m by 1 m: the area bound alone allowed 4e7 x 1 cells of 1 m (nx overflowed an int).
  std::vector<MapPolygon> polys{
      {"long", MapLayer::kRoadblock, {{-2e7, 0.0}, {2e7, 0.0}, {2e7, 1.0}, {-2e7, 1.0}}, {}}};
  const PolygonIndex index(polys, 1.0);
  const auto stats = index.stats();
  EXPECT_LE(stats.cells, std::size_t{65537} * 2);
  EXPECT_GE(stats.cell_size_m, 4e7 / 65536);
  EXPECT_TRUE(index.any_contains({1e7, 0.5}, kAllLayers));
  EXPECT_FALSE(index.any_contains({1e7, 1.0}, kAllLayers));  // border
  EXPECT_FALSE(index.any_contains({1e300, 0.5}, kAllLayers));
  EXPECT_FALSE(index.any_contains({std::nan(""), 0.5}, kAllLayers));
}

TEST(PolygonIndexLimits, HugeTrianglesAmongSmallOnesCoarsenTheGrid) {
  // 1,000 overlapping thin triangles 4e7 m long through a map of small squares: at the default
  // cell size each would be listed in thousands of cells (~2 GB at 1e12 m); the item budget
  // coarsens the grid instead.
  std::vector<MapPolygon> polys;
  for (int i = 0; i < 100; ++i) polys.push_back(square("s" + std::to_string(i), i * 10.0, 0, 5));
  for (int i = 0; i < 1000; ++i) {
    const double y = -2e7 + i * 1.0;
    polys.push_back({"t" + std::to_string(i),
                     MapLayer::kLane,
                     {{-2e7, y}, {2e7, y + 2e7}, {-2e7, y + 0.5}},
                     {}});
  }
  const PolygonIndex index(polys, 1.0);
  const auto stats = index.stats();
  EXPECT_LE(stats.cells, std::size_t{17} << 20);
  EXPECT_LE(stats.cell_items, std::size_t{1} << 25);
  EXPECT_TRUE(index.any_contains({2.5, 2.5}, layer_bit(MapLayer::kRoadblock)));
  EXPECT_FALSE(index.any_contains({7.5, 2.5}, layer_bit(MapLayer::kRoadblock)));
  EXPECT_FALSE(index.any_contains({5.0, 2.5}, layer_bit(MapLayer::kRoadblock)));  // border
}

TEST_F(MapInputLimits, CacheWithAValidChecksumButANanCoordinateIsRebuilt) {
  const std::string net = write("road.net.xml", network("0.00,0.00 100.00,0.00"));
  const LoadedMap first = load_map(net);
  ASSERT_FALSE(first.from_cache);
  for (const bool nan : {true, false}) {
    MapData edited = first.map.data();
    if (nan) {
      edited.lanes[0].centreline[1].x = std::numeric_limits<double>::quiet_NaN();
    } else {
      edited.polygons[0].ring[0].y = 1e12;  // finite, but no import makes it
    }
    const std::string bytes = serialize_map_data(edited);  // a valid checksum
    EXPECT_FALSE(deserialize_map_data(bytes).has_value());
    std::ofstream(first.cache_file, std::ios::binary | std::ios::trunc) << bytes;
    const LoadedMap rebuilt = load_map(net);
    EXPECT_FALSE(rebuilt.from_cache);
    EXPECT_EQ(rebuilt.cache_warning,
              first.cache_file +
                  ": the compiled map cannot be used (corrupt, old format or out-of-range "
                  "values); importing " +
                  net + " again");
    EXPECT_EQ(rebuilt.map.lanes()[0].centreline[1].x, 100.0);
    const LoadedMap again = load_map(net);  // the rebuild replaced the bad file
    EXPECT_TRUE(again.from_cache);
    EXPECT_EQ(again.cache_warning, "");
  }
}

}  // namespace
}  // namespace s2sim::maps
