#include <bit>
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <s2sim/scenarios/scene_codec.h>
#include <s2sim/scenarios/scene_json.h>
#include <s2sim/sim/input_error.h>

#include "test_scenes.h"

namespace s2sim::scenarios {
namespace {

TEST(SceneJson, ExportImportIsExact) {
  for (const bool quantised : {true, false}) {
    const Scene s = testing::make_scene(5, quantised);
    const std::string text = scene_to_json_text(s);
    const Scene back = scene_from_json_text(text, "scene.json");
    EXPECT_EQ(back, s);
    EXPECT_EQ(scene_content_hash(back), scene_content_hash(s));
    EXPECT_EQ(scene_to_json_text(back), text);
  }
}

TEST(SceneJson, FormatIsReadable) {
  const std::string text = scene_to_json_text(testing::make_scene(0));
  const auto j = nlohmann::json::parse(text);
  EXPECT_EQ(j["format"], "s2sim.scene");
  EXPECT_EQ(j["ego"].size(), 66u);
  EXPECT_EQ(j["ego"][15].size(), 7u);
  EXPECT_TRUE(j["objects"][0]["samples"][0].is_null());  // the car appears at sample 10
  EXPECT_EQ(j["objects"][0]["samples"][10].size(), 5u);
  EXPECT_EQ(j["traffic_lights"][0]["red"].get<std::string>().substr(28, 4), "--RR");
  EXPECT_EQ(j["driving_command"], "left");
  EXPECT_EQ(j["version"], 2);
  EXPECT_EQ(j["vehicles_at_t0"][1]["parking"]["parking_area_id"], "park2");
  EXPECT_FALSE(j["vehicles_at_t0"][0].contains("parking"));
  EXPECT_EQ(j["pedestrians_at_t0"][0]["remaining_walk"][1], "E6");
  // One line per ego sample: a person can edit it.
  EXPECT_GT(std::count(text.begin(), text.end(), '\n'), 66);
  EXPECT_LT(std::count(text.begin(), text.end(), '\n'), 100);
}

std::string error_of(const std::string& text) {
  try {
    scene_from_json_text(text, "edited.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(SceneJson, BadInputNamesTheFileAndField) {
  const std::string good = scene_to_json_text(testing::make_scene(0));
  auto j = nlohmann::json::parse(good);

  auto missing = j;
  missing.erase("map_name");
  EXPECT_NE(error_of(missing.dump()).find("edited.json: map_name: missing field"),
            std::string::npos)
      << error_of(missing.dump());

  auto nan = j;
  nan["ego"][20][3] = "NaN";
  EXPECT_NE(error_of(nan.dump()).find("ego[20][3]"), std::string::npos) << error_of(nan.dump());
  // A literal NaN is not JSON at all.
  std::string literal = good;
  literal.replace(literal.find("\"ego\": [\n    [") + 14, 0, "NaN, ");
  EXPECT_NE(error_of(literal).find("edited.json: invalid JSON"), std::string::npos);
  // Found by fuzz_scene_json: a number beyond double range escaped as nlohmann's out_of_range.
  std::string overflow = good;
  overflow.replace(overflow.find("\"version\": ") + 11, 1, "4e677");
  EXPECT_NE(error_of(overflow).find("edited.json: invalid JSON: "), std::string::npos)
      << error_of(overflow);
  EXPECT_NE(error_of(overflow).find("number overflow parsing '4e677'"), std::string::npos)
      << error_of(overflow);

  auto short_ego = j;
  short_ego["ego"].erase(0);
  EXPECT_NE(error_of(short_ego.dump()).find("ego: expected 66 samples, got 65"), std::string::npos);

  auto unknown = j;
  unknown["objects"][1]["colour"] = "red";
  EXPECT_NE(error_of(unknown.dump()).find("objects[1].colour: unknown field"), std::string::npos)
      << error_of(unknown.dump());

  auto type = j;
  type["objects"][0]["type"] = "truck";
  EXPECT_NE(error_of(type.dump()).find("objects[0].type: \"truck\""), std::string::npos);

  auto red = j;
  red["traffic_lights"][0]["red"] = "RRX";
  EXPECT_NE(error_of(red.dump()).find("traffic_lights[0].red"), std::string::npos);

  auto token = j;
  token["token"] = "not-a-token";
  EXPECT_NE(error_of(token.dump()).find("token"), std::string::npos);

  auto command = j;
  command["driving_command"] = "north";
  EXPECT_NE(error_of(command.dump()).find("driving_command"), std::string::npos);

  auto parked = j;
  parked["vehicles_at_t0"][1]["parking"]["parked_at_t0"] = "yes";
  EXPECT_NE(error_of(parked.dump()).find("vehicles_at_t0[1].parking.parked_at_t0: expected true"),
            std::string::npos)
      << error_of(parked.dump());

  auto ped = j;
  ped["pedestrians_at_t0"][0].erase("remaining_walk");
  EXPECT_NE(error_of(ped.dump()).find("pedestrians_at_t0[0]"), std::string::npos)
      << error_of(ped.dump());
  auto ped_nan = j;
  ped_nan["pedestrians_at_t0"][0]["speed_mps"] = "NaN";
  EXPECT_NE(error_of(ped_nan.dump()).find("pedestrians_at_t0[0].speed_mps"), std::string::npos);

  auto future = j;
  future["version"] = 3;
  EXPECT_NE(error_of(future.dump()).find("version: expected 1 to 2, got 3"), std::string::npos)
      << error_of(future.dump());

  EXPECT_NE(error_of("[1, 2]").find("edited.json: expected a JSON object"), std::string::npos);
}

TEST(SceneJson, VersionOneFilesStillRead) {
  // Version 1 had no parking stops and no pedestrians for re-simulation.
  Scene scene = testing::make_scene(0);
  scene.pedestrians_at_t0.clear();
  for (VehicleAtT0& v : scene.vehicles_at_t0) v.parking.reset();
  auto j = nlohmann::json::parse(scene_to_json_text(scene));
  j["version"] = 1;
  j.erase("pedestrians_at_t0");
  EXPECT_EQ(scene_from_json_text(j.dump(), "old.json"), scene);
  j["pedestrians_at_t0"] = nlohmann::json::array();
  EXPECT_NE(error_of(j.dump()).find("pedestrians_at_t0: not part of version 1"), std::string::npos);
}

TEST(SceneJson, ReadsFiles) {
  testing::TempDir dir;
  const Scene s = testing::make_scene(4);
  { std::ofstream(dir.file("s.json")) << scene_to_json_text(s); }
  EXPECT_EQ(read_scene_json_file(dir.file("s.json")), s);
  EXPECT_THROW(read_scene_json_file(dir.file("missing.json")), InputError);
}

}  // namespace
}  // namespace s2sim::scenarios
