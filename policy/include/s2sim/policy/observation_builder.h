#pragma once

#include <cstdint>
#include <span>
#include <string>

#include <s2sim/policy/observation.h>
#include <s2sim/policy/policy.h>
#include <s2sim/sim/oriented_box.h>

namespace s2sim::maps {
class Map;
}
namespace s2sim::scenarios {
struct Scene;
}

namespace s2sim::policy {

// The privileged map inputs of a scene in the global frame, as scene preparation computes them
// (the route centreline PDM-Closed follows, its speed limits, red-light stops) plus the map.
struct PrivilegedSceneInputs {
  std::span<const sim::Point2> centerline;
  std::span<const double> centerline_speed_limits_mps;
  std::span<const sim::Point2> red_light_stops;
  const maps::Map* map = nullptr;
};

// The S2simPolicyInput bits s2sim serves; a policy asking for anything else is refused up front.
inline constexpr std::uint32_t kSupportedInputs = 0x3Fu;

// How the sensors of a run are rendered, and what the policy asked for (PolicyInfo::sensors).
struct SensorInputs {
  const sensors::SensorSettings* settings = nullptr;  // required when anything is asked for
  sensors::SensorRequest request;
};

// What the ABI v1 camera/LiDAR input bits ask for, as a sensor request: S2SIM_INPUT_FRONT_CAMERA
// cam_f0 at frame 3, S2SIM_INPUT_ALL_CAMERAS every NAVSIM camera of the rig at frame 3,
// S2SIM_INPUT_LIDAR_BEV the LiDAR histogram.
sensors::SensorRequest request_of_inputs(std::uint32_t inputs, const sensors::CameraRig& rig);
// Everything a policy needs rendered: its ABI v2 request and what its input bits imply.
sensors::SensorRequest combined_request(const PolicyInfo& info, const sensors::CameraRig& rig);

// Appends to obs.images the ABI v1 input bits' share of obs.sensors (`v1`, from
// request_of_inputs): the frame-3 cameras, and the LiDAR histogram as 8-bit counts.
void append_v1_images(Observation& obs, const sensors::SensorRequest& v1);

// Why a policy's requested inputs cannot be served, or "" if they can.
std::string unsupported_inputs(std::uint32_t inputs);

// What a policy sees of a stored scene at t0, NAVSIM's AgentInput: the 4 ego history frames at
// 2 Hz relative to the t0 rear axle (stored as float32, as NAVSIM's EgoStatus), the driving
// command, and what `inputs` (S2simPolicyInput bits) asks for: ground-truth boxes at t0 and the
// route centreline / red-light stops / drivable-area query in the t0 rear-axle frame, and the
// S2-VLA map-head BEV raster (class ids, 128 x 256); and the sensors of `sensor_inputs`, rendered
// from the scene (Observation::sensors) with the v1 input bits' share also as images.
Observation build_observation(const scenarios::Scene& scene, std::uint32_t inputs,
                              const PrivilegedSceneInputs& privileged,
                              const SensorInputs& sensor_inputs = {});

}  // namespace s2sim::policy
