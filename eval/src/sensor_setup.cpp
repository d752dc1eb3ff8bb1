#include "sensor_setup.h"

#include <fstream>
#include <iterator>

#include <s2sim/policy/observation_builder.h>
#include <s2sim/sensors/sensor_files.h>
#include <s2sim/sim/content_hash.h>
#include <s2sim/sim/input_error.h>

namespace s2sim::eval {
namespace {

using nlohmann::ordered_json;

ordered_json lidar_json(const sensors::LidarModel& l) {
  return {{"beams", l.beams},
          {"vertical_min_deg", l.vertical_min_deg},
          {"vertical_max_deg", l.vertical_max_deg},
          {"azimuth_step_deg", l.azimuth_step_deg},
          {"max_range_m", l.max_range_m},
          {"mount_m", {l.mount_x_m, l.mount_y_m, l.mount_z_m}}};
}

}  // namespace

SensorSetup sensor_setup(const std::string& rig, bool distortion, const policy::PolicyInfo& info) {
  SensorSetup setup;
  // The rig is read even for policies without sensors, so a bad --rig fails every run alike.
  try {
    setup.settings.rig = sensors::resolve_camera_rig(rig);
  } catch (const std::exception& e) {
    throw InputError(std::string("--rig: ") + e.what());
  }
  setup.settings.distortion = distortion;
  setup.request = policy::combined_request(info, setup.settings.rig);
  if (!setup.request.empty()) {
    if (const std::string why = sensors::unsupported_sensors(setup.request, setup.settings.rig);
        !why.empty()) {
      throw InputError("policy '" + info.name + "' " + why);
    }
    std::ifstream in(setup.settings.rig.source, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    setup.rig_sha256 = sim::sha256_hex(bytes);
  }
  return setup;
}

ordered_json sensors_manifest(const SensorSetup& sensors) {
  return {{"request", sensors::format_sensor_request(sensors.request)},
          {"rig", sensors.settings.rig.name},
          {"rig_sha256", sensors.rig_sha256},
          {"distortion", sensors.settings.distortion},
          {"lidar", lidar_json(sensors.settings.lidar)}};
}

}  // namespace s2sim::eval
