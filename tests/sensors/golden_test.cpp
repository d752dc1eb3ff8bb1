// Golden SHA-256s of what two scenes render to: a scene built by hand on a signalised T junction
// and the first scene mined from a grid3 log (SUMO 1.15, as Debian 12 ships it). Any change to the
// rasteriser, the ground texture, the LiDAR or the targets changes them; when that is intended,
// look at the new pictures (`s2sim render`), then replace the hashes with the ones the failure
// prints.
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>
#include <vector>

#include <gtest/gtest.h>

#include <s2sim/sensors/sensor_files.h>
#include <s2sim/sensors/sensor_suite.h>
#include <s2sim/sim/content_hash.h>

#include "../support/mined_log.h"

namespace s2sim::sensors {
namespace {

std::string sha(const void* data, std::size_t bytes) {
  return sim::sha256_hex(std::string_view(static_cast<const char*>(data), bytes));
}
template <typename T>
std::string sha(const std::vector<T>& v) {
  return sha(v.data(), v.size() * sizeof(T));
}

// The ego drives east on WJ at 5 m/s towards the signalised junction J (red for it), a car waits
// at the stop line, a pedestrian crosses the south arm, a cone stands at the kerb.
scenarios::Scene junction_scene() {
  scenarios::Scene s;
  s.token = "00000000000000a1";
  s.log_name = "golden";
  s.map_name = "signalised_t";
  for (int i = 0; i < scenarios::kNumSamples; ++i) {
    auto& e = s.ego[static_cast<std::size_t>(i)];
    e.x = -45.0 + 0.5 * i;
    e.y = -1.6;
    e.vx = 5.0;
  }
  const auto track = [&](const char* token, scenarios::ObjectType type, double x, double y,
                         double heading, double length, double width, double vx, double vy) {
    scenarios::ObjectTrack t;
    t.token = token;
    t.type = type;
    t.length = length;
    t.width = width;
    for (int i = 0; i < scenarios::kNumSamples; ++i) {
      auto& o = t.samples[static_cast<std::size_t>(i)];
      o.present = true;
      o.x = x + vx * 0.1 * i;
      o.y = y + vy * 0.1 * i;
      o.heading = heading;
      o.vx = vx;
      o.vy = vy;
    }
    s.objects.push_back(t);
  };
  track("car0", scenarios::ObjectType::kVehicle, -8.0, -1.6, 0.0, 4.6, 1.9, 0.0, 0.0);
  track("ped0", scenarios::ObjectType::kPedestrian, -3.0, -8.0, 0.0, 0.5, 0.5, 0.6, 0.0);
  track("cone0", scenarios::ObjectType::kTrafficCone, -20.0, -3.6, 0.0, 0.4, 0.4, 0.0, 0.0);
  scenarios::TrafficLightTrack light;
  light.lane_connector_id = ":J_0_0";
  light.red.fill(true);
  s.traffic_lights.push_back(light);
  return s;
}

struct Hashes {
  std::string cam_f0, semantic, cam_f0_distorted, lidar, bev, transfuser;
};

// With S2SIM_GOLDEN_DUMP=DIR the test also writes the images it hashes, to look at them.
void dump(const RenderedCamera& c, const std::string& name) {
  if (const char* dir = std::getenv("S2SIM_GOLDEN_DUMP")) {
    write_rgb_png(std::string(dir) + "/" + name + ".png", c.image.width, c.image.height,
                  c.image.rgb);
  }
}

Hashes render_hashes(const maps::Map& map, const scenarios::Scene& scene) {
  SensorSettings settings;
  settings.rig = resolve_camera_rig("nuplan");
  settings.semantic = true;
  const SensorRequest request = parse_sensor_request(
      "cam_f0@3,lidar@3,bev_semantic,agents,transfuser_camera,lidar_histogram");
  const SensorSuite suite = render_sensors(map, scene, settings, request);
  settings.distortion = true;
  const SensorSuite distorted =
      render_sensors(map, scene, settings, parse_sensor_request("cam_f0"));
  dump(suite.cameras.at(0), scene.token + "_cam_f0");
  dump(distorted.cameras.at(0), scene.token + "_cam_f0_distorted");
  Hashes h;
  h.cam_f0 = sha(suite.cameras.at(0).image.rgb);
  h.semantic = sha(suite.cameras.at(0).image.semantic);
  h.cam_f0_distorted = sha(distorted.cameras.at(0).image.rgb);
  h.lidar = sha(suite.lidars.at(0).cloud.data);
  h.bev = sha(*suite.bev_semantic);
  h.transfuser = sha(*suite.transfuser_camera);
  return h;
}

TEST(Golden, HandBuiltJunctionScene) {
  const maps::LoadedMap map = test_support::load_test_map("signalised_t");
  const Hashes h = render_hashes(map.map, junction_scene());
  EXPECT_EQ(h.cam_f0, "5456cea26d79c5145e28bd7eed1e84f966f308b25b52356e606c013e3d84c8d7");
  EXPECT_EQ(h.semantic, "5dfe296a3c64c9da0f4b6ceb6f7c777b59ffdc97023eb2751dbab37f08738e48");
  EXPECT_EQ(h.cam_f0_distorted, "441ee0b2f9bf077ec74c3f4c10eb1ec0850137361df1825a3e53309eefc2e6c7");
  EXPECT_EQ(h.lidar, "3e00027623c8fdb5462bddcceaa017197bd3277c3f35f11409a8e24405436dfc");
  EXPECT_EQ(h.bev, "da6834447a81eff3b47017dbd0c37866412304c284af1de46b3b88c14e23934c");
  EXPECT_EQ(h.transfuser, "d08bb40fbf6f39383a4364760d80980fd6dfdab98351926231df72b2b20a3388");
}

TEST(Golden, MinedGrid3Scene) {
  const std::vector<scenarios::Scene> scenes = test_support::mine_test_log("grid3", 11, 40.0);
  ASSERT_FALSE(scenes.empty());
  const maps::LoadedMap map = test_support::load_test_map("grid3");
  EXPECT_EQ(scenes.front().token, "ed6728be8831b521");
  const Hashes h = render_hashes(map.map, scenes.front());
  EXPECT_EQ(h.cam_f0, "7aed03caf23a74081e22ab6bef38df6d360c8feabafd75eabf974fbe22f455aa");
  EXPECT_EQ(h.semantic, "5e2b37deace02c0c70fd2d18a34ff8c65ec05a67de789b47531ae02ca74b9959");
  EXPECT_EQ(h.cam_f0_distorted, "2787ada2d22a31f98bd23b9ca235c59f18e84855e4913ffa9754aecd24c7e244");
  EXPECT_EQ(h.lidar, "d8e181d9d04a079f09a4ccf296ba1992ec946c24e1ca0e94aad54e254c91bdcf");
  // Changed with the lane smoothing at import: grid3's junction connectors are arcs now.
  EXPECT_EQ(h.bev, "59a6dd85898880939a1886fba6ee97c16ebe6a357c61a199162f41bd35c70814");
  EXPECT_EQ(h.transfuser, "4a2db0aede51ffbd8852141b201a598ec7c610ed8ca5b25a8ae478d188822bd3");
}

}  // namespace
}  // namespace s2sim::sensors
