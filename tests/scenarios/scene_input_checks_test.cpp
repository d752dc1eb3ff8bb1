// Hostile values in imported scenes: map names that are paths, integers outside int64 or below 0.

#include <cstdint>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <sqlite3.h>

#include <s2sim/maps/map_name.h>
#include <s2sim/scenarios/scene_codec.h>
#include <s2sim/scenarios/scene_json.h>
#include <s2sim/scenarios/scene_store.h>
#include <s2sim/sim/input_error.h>

#include "test_scenes.h"

namespace s2sim::scenarios {
namespace {

std::string json_error(const nlohmann::json& j) {
  try {
    scene_from_json_text(j.dump(), "edited.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

nlohmann::json scene_json() {
  return nlohmann::json::parse(scene_to_json_text(testing::make_scene(0)));
}

TEST(MapName, OnlyLettersDigitsUnderscoreAndDash) {
  EXPECT_TRUE(maps::is_valid_map_name("urban_grid"));
  EXPECT_TRUE(maps::is_valid_map_name("lust-city-centre2"));
  EXPECT_TRUE(maps::is_valid_map_name(std::string(128, 'a')));
  EXPECT_FALSE(maps::is_valid_map_name(std::string(129, 'a')));
  EXPECT_FALSE(maps::is_valid_map_name(""));
  EXPECT_FALSE(maps::is_valid_map_name("../../etc/passwd"));
  EXPECT_FALSE(maps::is_valid_map_name("/tmp/x.net.xml"));
  EXPECT_FALSE(maps::is_valid_map_name("grid3.net.xml"));
  EXPECT_FALSE(maps::is_valid_map_name(".."));
  EXPECT_FALSE(maps::is_valid_map_name("a b"));
  EXPECT_FALSE(maps::is_valid_map_name(std::string("a\0b", 3)));
  EXPECT_EQ(maps::find_bundled_map("../maps/urban_grid"), "");
  EXPECT_NE(maps::find_bundled_map("urban_grid"), "");
  EXPECT_EQ(maps::find_bundled_map("no_such_map"), "");
}

TEST(SceneInputChecks, MapNameThatIsAPathIsRefusedNamingSceneAndField) {
  auto j = scene_json();
  const std::string token = j["token"];
  j["map_name"] = "../../etc/passwd";
  EXPECT_EQ(json_error(j), "edited.json (scene " + token +
                               "): map_name: \"../../etc/passwd\" is not a map name (a map name "
                               "is 1 to 128 letters, digits, '_' or '-')");
  j["map_name"] = "/usr/share/sumo/x.net.xml";
  EXPECT_NE(json_error(j).find("map_name: \"/usr/share/sumo/x.net.xml\" is not a map name"),
            std::string::npos);
  j["map_name"] = "";
  EXPECT_NE(json_error(j).find("map_name: \"\" is not a map name"), std::string::npos);
}

TEST(SceneInputChecks, T0OutsideInt64OrNegativeIsRefused) {
  auto j = scene_json();
  const std::string token = j["token"];
  const std::string range = " is out of range (0 to 4611686018427387904)";
  j["t0_us"] = std::uint64_t{1} << 63;  // stored as INT64_MIN before
  EXPECT_EQ(json_error(j), "edited.json (scene " + token + "): t0_us: 9223372036854775808" + range);
  j["t0_us"] = ~std::uint64_t{0};  // stored as -1 before
  EXPECT_EQ(json_error(j),
            "edited.json (scene " + token + "): t0_us: 18446744073709551615" + range);
  j["t0_us"] = -1;
  EXPECT_EQ(json_error(j), "edited.json (scene " + token + "): t0_us: -1" + range);
  j["t0_us"] = (std::int64_t{1} << 62) + 1;
  EXPECT_EQ(json_error(j), "edited.json (scene " + token + "): t0_us: 4611686018427387905" + range);
  j["t0_us"] = std::int64_t{1} << 62;  // the largest allowed
  EXPECT_EQ(json_error(j), "");
  j["t0_us"] = 0;
  EXPECT_EQ(json_error(j), "");
  j["t0_us"] = 1.5e6;
  EXPECT_EQ(json_error(j), "edited.json: t0_us: expected an integer");
}

TEST(SceneInputChecks, VersionBeyondInt64IsRefused) {
  auto j = scene_json();
  j["version"] = ~std::uint64_t{0};
  EXPECT_EQ(json_error(j), "edited.json: version: expected 1 to 2, got 18446744073709551615");
}

TEST(SceneInputChecks, DecodingABadMapNameFailsBeforeAnyFileIsOpened) {
  Scene s = testing::make_scene(1);
  s.map_name = "../../etc/passwd";
  const std::string bytes = encode_scene(s);
  try {
    decode_scene(bytes, "store.sqlite");
    FAIL() << "decoded";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "store.sqlite: scene " + s.token +
                                         ": map_name: \"../../etc/passwd\" is not a map name (a "
                                         "map name is 1 to 128 letters, digits, '_' or '-')");
  }
  try {
    decode_scene(bytes, "store.sqlite: scene " + s.token);
    FAIL() << "decoded";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).find("store.sqlite: scene " + s.token + ": map_name: "), 0u)
        << e.what();
  }
  s.map_name = "test_map";
  s.t0_us = -100'000;
  EXPECT_THROW(decode_scene(encode_scene(s), "store.sqlite"), InputError);
}

TEST(SceneInputChecks, StoreRowWithAPathAsMapNameIsAnInputError) {
  const testing::TempDir dir;
  const std::string path = dir.file("edited.sqlite");
  const Scene scene = testing::make_scene(2);
  {
    SceneStoreWriter w(path, StoreMetadata{});
    w.add(scene);
    w.commit();
  }
  {
    Scene bad = scene;
    bad.map_name = "../x";
    SceneStoreWriter w(dir.file("other.sqlite"), StoreMetadata{});
    try {
      w.add(bad);
      FAIL() << "added";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("(scene " + scene.token + "): map_name: \"../x\""),
                std::string::npos)
          << e.what();
    }
  }
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(path.c_str(), &db), SQLITE_OK);
  ASSERT_EQ(sqlite3_exec(db, "UPDATE scenes SET map_name = '../../etc/passwd'", nullptr, nullptr,
                         nullptr),
            SQLITE_OK);
  sqlite3_close(db);
  const SceneStore store = SceneStore::open(path);
  try {
    store.list();
    FAIL() << "listed";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), path + ": scene " + scene.token +
                                         ": map_name: \"../../etc/passwd\" is not a map name (a "
                                         "map name is 1 to 128 letters, digits, '_' or '-')");
  }
}

}  // namespace
}  // namespace s2sim::scenarios
