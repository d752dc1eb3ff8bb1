// The real `s2sim` binary on hostile scene JSON and networks: one line on stderr, exit code 2.

#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <sqlite3.h>

#include <s2sim/scenarios/scene_json.h>
#include <s2sim/scenarios/scene_store.h>

#include "../app/cli_run.h"
#include "test_scenes.h"

namespace s2sim::scenarios {
namespace {

using cli_test::run_s2sim;

class SceneInputCli : public ::testing::Test {
 protected:
  void SetUp() override {
    store_ = dir_.file("cli.sqlite");
    SceneStoreWriter w(store_, StoreMetadata{});
    w.add(testing::make_scene(0));
    w.commit();
    scene_ = nlohmann::json::parse(scene_to_json_text(testing::make_scene(3)));
    token_ = scene_["token"];
  }
  std::string write_scene(const std::string& name) const {
    const std::string path = dir_.file(name);
    std::ofstream(path) << scene_.dump();
    return path;
  }
  testing::TempDir dir_;
  std::string store_;
  nlohmann::json scene_;
  std::string token_;
};

TEST_F(SceneInputCli, ImportRefusesAMapNameThatIsAPath) {
  scene_["map_name"] = "../../etc/passwd";
  const std::string file = write_scene("path.json");
  const auto r = run_s2sim("scenes import " + file + " --into " + store_, dir_.path);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "s2sim: error: " + file + " (scene " + token_ +
                       "): map_name: \"../../etc/passwd\" is not a map name (a map name is 1 to "
                       "128 letters, digits, '_' or '-')\n");
  EXPECT_EQ(SceneStore::open(store_).size(), 1u);  // unchanged
}

TEST_F(SceneInputCli, ImportRefusesT0BeyondInt64) {
  scene_["t0_us"] = std::uint64_t{1} << 63;
  const std::string file = write_scene("t0.json");
  const auto r = run_s2sim("scenes import " + file + " --into " + store_, dir_.path);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "s2sim: error: " + file + " (scene " + token_ +
                       "): t0_us: 9223372036854775808 is out of range (0 to "
                       "4611686018427387904)\n");
  scene_["t0_us"] = 40'000'000;
  const auto ok =
      run_s2sim("scenes import " + write_scene("ok.json") + " --into " + store_, dir_.path);
  EXPECT_EQ(ok.exit_code, 0) << ok.err;
  EXPECT_EQ(SceneStore::open(store_).size(), 2u);
}

TEST_F(SceneInputCli, StoreRowWithAPathAsMapNameIsExitCode2) {
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(store_.c_str(), &db), SQLITE_OK);
  ASSERT_EQ(
      sqlite3_exec(db, "UPDATE scenes SET map_name = '/etc/passwd'", nullptr, nullptr, nullptr),
      SQLITE_OK);
  sqlite3_close(db);
  const auto r = run_s2sim("scenes list " + store_, dir_.path);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("s2sim: error: " + store_ + ": scene "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(": map_name: \"/etc/passwd\" is not a map name"), std::string::npos)
      << r.err;
}

TEST_F(SceneInputCli, MapWithAHugeCoordinateIsExitCode2NamingFileLineAndLane) {
  const std::string net = dir_.file("e15.net.xml");
  std::ofstream(net) << "<net version=\"1.9\">\n<edge id=\"E\">\n"
                        "<lane id=\"E_0\" speed=\"10\" shape=\"0,0 1e15,0\"/>\n</edge>\n</net>\n";
  const auto r = run_s2sim("map info " + net + " --no-cache", dir_.path);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "s2sim: error: " + net +
                       ":3: <lane id=\"E_0\">: attribute 'shape': point 1 \"1e15,0\" is outside "
                       "the supported range |x|, |y| <= 2e7 m\n");
}

}  // namespace
}  // namespace s2sim::scenarios
