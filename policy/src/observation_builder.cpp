#include "s2sim/policy/observation_builder.h"

#include <cmath>

#include <s2sim/maps/map.h>
#include <s2sim/policy/plugin_abi.h>
#include <s2sim/scenarios/scene.h>
#include <s2sim/sensors/bev_raster.h>

namespace s2sim::policy {
namespace {

// NAVSIM keeps EgoStatus pose, velocity and acceleration as float32.
double as_float32(double v) {
  return static_cast<double>(static_cast<float>(v));
}

std::string input_name(std::uint32_t bit) {
  switch (bit) {
    case S2SIM_INPUT_FRONT_CAMERA:
      return "front camera";
    case S2SIM_INPUT_ALL_CAMERAS:
      return "all cameras";
    case S2SIM_INPUT_LIDAR_BEV:
      return "LiDAR BEV";
    case S2SIM_INPUT_BEV_SEMANTIC_MAP:
      return "BEV semantic map";
    case S2SIM_INPUT_PRIVILEGED_OBJECTS:
      return "privileged objects";
    case S2SIM_INPUT_PRIVILEGED_MAP:
      return "privileged map";
    default:
      return "input bit " + std::to_string(bit);
  }
}

// A v2 request plus what the v1 input bits imply (cameras and the LiDAR histogram only).
sensors::SensorRequest merged(sensors::SensorRequest request, const sensors::SensorRequest& v1) {
  for (std::size_t i = 0; i < request.camera_frames.size(); ++i) {
    request.camera_frames[i] =
        static_cast<std::uint8_t>(request.camera_frames[i] | v1.camera_frames[i]);
  }
  request.lidar_histogram = request.lidar_histogram || v1.lidar_histogram;
  return request;
}

}  // namespace

void append_v1_images(Observation& obs, const sensors::SensorRequest& v1) {
  for (const sensors::RenderedCamera& c : obs.sensors.cameras) {
    if (c.frame != 3 || !(v1.camera_frames[static_cast<std::size_t>(c.camera)] & 0x8)) continue;
    SensorImage image;
    image.name = c.calibration->name;
    image.width = c.image.width;
    image.height = c.image.height;
    image.channels = 3;
    image.data = c.image.rgb;
    image.intrinsics = c.calibration->intrinsics;
    image.sensor_to_ego = sensors::camera_to_ego_matrix(*c.calibration);
    obs.images.push_back(std::move(image));
  }
  if (v1.lidar_histogram && obs.sensors.lidar_histogram) {
    SensorImage image;
    image.name = "lidar_bev";
    image.width = image.height = sensors::kLidarHistogramSize;
    image.channels = 1;
    image.data.reserve(obs.sensors.lidar_histogram->size());
    // The histogram is count / 5 with counts 0..5: 8 bits hold it exactly as count * 51.
    for (const float v : *obs.sensors.lidar_histogram) {
      image.data.push_back(static_cast<std::uint8_t>(std::lround(v * 255.0f)));
    }
    image.metres_per_pixel = 0.25;
    for (int i = 0; i < 4; ++i) image.sensor_to_ego[static_cast<std::size_t>(i * 5)] = 1.0;
    obs.images.push_back(std::move(image));
  }
}

sensors::SensorRequest request_of_inputs(std::uint32_t inputs, const sensors::CameraRig& rig) {
  sensors::SensorRequest request;
  if (inputs & S2SIM_INPUT_FRONT_CAMERA) request.camera_frames[0] = sensors::kCurrentFrameMask;
  if (inputs & S2SIM_INPUT_ALL_CAMERAS) {
    for (std::size_t i = 0; i < sensors::kNavsimCameraNames.size(); ++i) {
      if (rig.find(sensors::kNavsimCameraNames[i])) {
        request.camera_frames[i] = sensors::kCurrentFrameMask;
      }
    }
  }
  if (inputs & S2SIM_INPUT_LIDAR_BEV) request.lidar_histogram = true;
  return request;
}

sensors::SensorRequest combined_request(const PolicyInfo& info, const sensors::CameraRig& rig) {
  return merged(info.sensors, request_of_inputs(info.inputs, rig));
}

std::string unsupported_inputs(std::uint32_t inputs) {
  std::string missing;
  for (std::uint32_t bit = 1; bit != 0; bit <<= 1) {
    if ((inputs & bit) && !(kSupportedInputs & bit)) {
      missing += (missing.empty() ? "" : ", ") + input_name(bit);
    }
  }
  return missing.empty() ? "" : "asks for " + missing + ", which this s2sim does not render yet";
}

Observation build_observation(const scenarios::Scene& scene, std::uint32_t inputs,
                              const PrivilegedSceneInputs& privileged,
                              const SensorInputs& sensor_inputs) {
  Observation obs;
  obs.scene_token = scene.token;
  obs.timestamp_us = scene.t0_us;
  const auto history = scenarios::ego_history_2hz(scene);
  for (std::size_t i = 0; i < history.size(); ++i) {
    const auto& h = history[i];
    obs.ego_history[i] = {{as_float32(h.pose_in_t0_frame.x), as_float32(h.pose_in_t0_frame.y),
                           as_float32(h.pose_in_t0_frame.heading)},
                          as_float32(h.vx),
                          as_float32(h.vy),
                          as_float32(h.ax),
                          as_float32(h.ay)};
  }
  obs.driving_command = {0.f, 0.f, 0.f, 0.f};
  obs.driving_command[static_cast<std::size_t>(scene.driving_command)] = 1.f;

  const sim::Pose2 ego = scenarios::ego_pose(scene, scenarios::kCurrentSample);
  const auto to_ego = [&](double x, double y) {
    const sim::Pose2 p = sim::relative_to(ego, {x, y, 0.0});
    return sim::Point2{p.x, p.y};
  };

  if (inputs & S2SIM_INPUT_PRIVILEGED_OBJECTS) {
    const double c = std::cos(ego.heading), s = std::sin(ego.heading);
    for (const auto& o : scenarios::objects_at(scene, scenarios::kCurrentSample)) {
      const sim::Pose2 box = sim::relative_to(ego, o.box.center);
      ObjectBox b;
      b.token = scene.objects[o.track_index].token;
      b.type = static_cast<int>(o.type);
      b.x = box.x;
      b.y = box.y;
      b.heading = box.heading;
      b.length = o.box.length;
      b.width = o.box.width;
      b.vx = c * o.vx + s * o.vy;
      b.vy = -s * o.vx + c * o.vy;
      obs.objects.push_back(std::move(b));
    }
  }
  if ((inputs & S2SIM_INPUT_PRIVILEGED_MAP) && privileged.map) {
    PrivilegedMap map;
    for (std::size_t i = 0; i < privileged.centerline.size(); ++i) {
      const sim::Point2 p = to_ego(privileged.centerline[i].x, privileged.centerline[i].y);
      map.centerline_xy.push_back(p.x);
      map.centerline_xy.push_back(p.y);
      map.centerline_speed_limit_mps.push_back(i < privileged.centerline_speed_limits_mps.size()
                                                   ? privileged.centerline_speed_limits_mps[i]
                                                   : 0.0);
    }
    for (const sim::Point2& stop : privileged.red_light_stops) {
      const sim::Point2 p = to_ego(stop.x, stop.y);
      map.red_light_stop_xy.push_back(p.x);
      map.red_light_stop_xy.push_back(p.y);
    }
    const maps::Map* m = privileged.map;
    map.in_drivable_area = [m, ego](double x, double y) {
      const sim::Pose2 g = sim::compose(ego, {x, y, 0.0});
      return m->in_drivable_area({g.x, g.y});
    };
    obs.map = std::move(map);
  }
  if ((inputs & S2SIM_INPUT_BEV_SEMANTIC_MAP) && privileged.map) {
    const sensors::RasterSpec spec = sensors::s2sim_vla_map_head();
    const sensors::BevRaster raster = sensors::rasterize_bev(*privileged.map, ego, spec);
    SensorImage image;
    image.name = "bev_semantic";
    image.width = spec.width_px;
    image.height = spec.height_px;
    image.channels = 1;
    image.data = sensors::class_id_image(raster);
    image.metres_per_pixel = (spec.x_max_m - spec.x_min_m) / spec.height_px;
    for (int i = 0; i < 4; ++i) image.sensor_to_ego[static_cast<std::size_t>(i * 5)] = 1.0;
    obs.images.push_back(std::move(image));
  }
  const std::uint32_t v1_sensor_bits =
      S2SIM_INPUT_FRONT_CAMERA | S2SIM_INPUT_ALL_CAMERAS | S2SIM_INPUT_LIDAR_BEV;
  if ((!sensor_inputs.request.empty() || (inputs & v1_sensor_bits)) && sensor_inputs.settings &&
      privileged.map) {
    const sensors::SensorSettings& settings = *sensor_inputs.settings;
    const sensors::SensorRequest v1 = request_of_inputs(inputs, settings.rig);
    obs.sensors = sensors::render_sensors(*privileged.map, scene, settings,
                                          merged(sensor_inputs.request, v1));
    append_v1_images(obs, v1);
  }
  return obs;
}

}  // namespace s2sim::policy
