// SceneMaps turns a scene's map name into a map: names only, never paths.

#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include <s2sim/scoring/scene_maps.h>
#include <s2sim/sim/input_error.h>

namespace s2sim::scoring {
namespace {

std::string error_of(SceneMaps& maps, const std::string& name) {
  try {
    maps.get(name);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(SceneMaps, APathIsNotAMapName) {
  // A readable network at an absolute path must not load through a scene's map_name.
  const std::string net = std::string(S2SIM_SOURCE_DIR) + "/tests/data/maps/straight.net.xml";
  ASSERT_TRUE(std::filesystem::exists(net));
  SceneMaps maps(scenarios::MapSearchPath{{}}, maps::LoadOptions{.use_cache = false});
  EXPECT_EQ(error_of(maps, "../../etc/passwd"),
            "map name \"../../etc/passwd\" is not valid (a map name is 1 to 128 letters, digits, "
            "'_' or '-')");
  EXPECT_EQ(
      error_of(maps, net),
      "map name \"" + net + "\" is not valid (a map name is 1 to 128 letters, digits, '_' or '-')");
  EXPECT_EQ(error_of(maps, ""),
            "map name \"\" is not valid (a map name is 1 to 128 letters, digits, '_' or '-')");
}

TEST(SceneMaps, ANameIsLookedUpInTheSearchPathAndTheBundledMapsOnly) {
  const std::string data = std::string(S2SIM_SOURCE_DIR) + "/tests/data/maps";
  SceneMaps maps(scenarios::MapSearchPath{{data}}, maps::LoadOptions{.use_cache = false});
  EXPECT_EQ(maps.get("straight").name(), "straight");
  EXPECT_EQ(&maps.get("straight"), &maps.get("straight"));  // loaded once
  // A file of that name in the working directory is not a map of that name.
  const auto cwd = std::filesystem::current_path();
  const auto dir = std::filesystem::temp_directory_path() / "s2sim_scene_maps_test";
  std::filesystem::create_directories(dir);
  std::filesystem::copy_file(data + "/bend.net.xml", dir / "curvy",
                             std::filesystem::copy_options::overwrite_existing);
  std::filesystem::current_path(dir);
  const std::string missing = error_of(maps, "curvy");
  std::filesystem::current_path(cwd);
  std::filesystem::remove_all(dir);
  EXPECT_EQ(missing,
            "map 'curvy': no network file of that name in " + data + " and no bundled map");
}

TEST(SceneMaps, ThreadsAskingForMapsAtOnceGetOneLoadEach) {
  const std::string data = std::string(S2SIM_SOURCE_DIR) + "/tests/data/maps";
  SceneMaps maps(scenarios::MapSearchPath{{data}}, maps::LoadOptions{.use_cache = false});
  std::vector<const maps::Map*> got(4, nullptr);
  std::vector<std::string> errors(4);
  std::vector<std::thread> threads;
  for (std::size_t i = 0; i < 4; ++i) {
    threads.emplace_back([&, i] {
      if (i == 3) {
        errors[i] = error_of(maps, "no_such_map");
        return;
      }
      got[i] = &maps.get(i == 2 ? "bend" : "straight");
    });
  }
  for (std::thread& t : threads) t.join();
  EXPECT_EQ(got[0], got[1]);  // the same map, loaded once
  EXPECT_EQ(got[2]->name(), "bend");
  EXPECT_EQ(errors[3],
            "map 'no_such_map': no network file of that name in " + data + " and no bundled map");
  // A map that failed fails again with the same message (it is not half-loaded).
  EXPECT_EQ(error_of(maps, "no_such_map"), errors[3]);
}

}  // namespace
}  // namespace s2sim::scoring
