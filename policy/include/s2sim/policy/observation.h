#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <s2sim/sensors/sensor_suite.h>
#include <s2sim/sim/ego_state.h>
#include <s2sim/sim/pose2.h>

namespace s2sim::scenarios {
struct Scene;
}

namespace s2sim::policy {

// One ego history frame: pose relative to the current rear-axle frame, velocity and
// acceleration in that frame's own ego frame (NAVSIM's EgoStatus).
struct EgoStatus {
  sim::Pose2 pose;
  double vx = 0.0, vy = 0.0;
  double ax = 0.0, ay = 0.0;
};

// A ground-truth object at t0 in the current rear-axle frame (privileged input).
struct ObjectBox {
  std::string token;
  int type = 0;  // S2simObjectType
  double x = 0.0, y = 0.0, heading = 0.0;
  double length = 0.0, width = 0.0;
  double vx = 0.0, vy = 0.0;
};

// An image-like sensor buffer (camera or raster); see S2simImage.
struct SensorImage {
  std::string name;
  int width = 0, height = 0, channels = 0;
  std::vector<std::uint8_t> data;
  std::array<double, 9> intrinsics{};
  std::array<double, 16> sensor_to_ego{};
  double metres_per_pixel = 0.0;
};

// Privileged map input, all in the current rear-axle frame: the route centreline with speed
// limits, red-light stop points on it, and an exact drivable-area test.
struct PrivilegedMap {
  std::vector<double> centerline_xy;
  std::vector<double> centerline_speed_limit_mps;
  std::vector<double> red_light_stop_xy;  // where the route enters a red lane connector
  std::function<bool(double x, double y)> in_drivable_area;
};

// Ground truth only the in-process built-in policies use (never passed through the plugin ABI):
// the stored scene (its logged future for `human`) and PDM-Closed's plan for it (global rear-axle
// poses at t0 + 0.1 k s, for `pdm_closed`).
struct BuiltinWorld {
  const scenarios::Scene* scene = nullptr;
  sim::EgoState ego;  // the scene's initial ego state (rear axle, global)
  std::span<const sim::Pose2> pdm_closed_trajectory;
};

// What a policy sees at one planning step (NAVSIM's AgentInput plus optional extras).
struct Observation {
  std::string scene_token;
  std::int64_t timestamp_us = 0;
  std::array<EgoStatus, 4> ego_history{};                    // t = -1.5, -1.0, -0.5, 0.0 s
  std::array<float, 4> driving_command{0.f, 0.f, 0.f, 1.f};  // left, straight, right, unknown
  std::vector<SensorImage> images;  // ABI v1 inputs: cameras at frame 3, rasters
  sensors::SensorSuite sensors;     // ABI v2: what PolicyInfo::sensors asked for
  std::vector<ObjectBox> objects;
  std::optional<PrivilegedMap> map;
  const BuiltinWorld* world = nullptr;
};

// What a policy may return besides its poses, for replays (remote policies: the reply's `aux`,
// docs/protocol.md): its BEV semantic prediction (empty or kBevTargetRows x kBevTargetCols class
// ids, the learning target's layout) and its detected boxes (x, y, heading, length, width), all
// at t0 in the current rear-axle frame.
struct PlanAux {
  std::vector<std::uint8_t> bev_semantic;
  std::vector<std::array<double, 5>> boxes;
  bool empty() const { return bev_semantic.empty() && boxes.empty(); }
};

// A plan: poses in the current rear-axle frame at t = interval * (1..n).
struct Plan {
  std::vector<sim::Pose2> poses;
  double interval_s = 0.5;
  PlanAux aux = {};
};

}  // namespace s2sim::policy
