#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <s2sim/sensors/learning_targets.h>
#include <s2sim/sensors/sensor_suite.h>

namespace s2sim::maps {
class Map;
}
namespace s2sim::scenarios {
struct Scene;
}

namespace s2sim::sensors {

// The training sample format's feature sets (docs/models.md, "Sample format"): what a sample
// holds besides token, ego status, ego history and the human's trajectory.
enum class FeatureSet {
  kEgoMlp,      // nothing more
  kTransfuser,  // transfuser_camera, lidar_histogram, bev_semantic, agent_states, agent_labels
  kS2vla,       // cam_f0_tiles, bev_semantic, agent_states, agent_labels
};
std::string_view feature_set_name(FeatureSet features);  // "ego_mlp", "transfuser", "s2vla"
std::optional<FeatureSet> parse_feature_set(std::string_view name);

// The model's input resolution.
struct SampleResolution {
  // TransFuser's stitched camera; 1024 x 256 is NAVSIM's, bit-identical to the Python features.
  int camera_width_px = 1024;
  int camera_height_px = 256;
  // S2-VLA's tiles: 448, or 448 / vit_pool (112 for `tiny`, which pools by 4 anyway).
  int tile_px = 448;

  bool operator==(const SampleResolution&) const = default;
};

// One sample, in the arrays' layouts (row-major, per sample).
struct TrainingSample {
  std::string token;
  std::array<float, 8> ego_status{};    // vx, vy, ax, ay, command one-hot (left, straight, right,
                                        // unknown) of the current frame
  std::array<float, 28> ego_history{};  // 4 frames oldest first x (x, y, heading, vx, vy, ax, ay)
  std::array<float, 24> trajectory{};   // the human's 8 poses x (x, y, heading), t0 rear axle
  std::vector<std::uint8_t> transfuser_camera;  // camera_height_px x camera_width_px x 3
  std::vector<float> lidar_histogram;           // 256 x 256
  std::vector<std::uint8_t> bev_semantic;       // 128 x 256
  AgentTargets agents;
  std::vector<std::uint8_t> cam_f0_tiles;  // 9 x 3 x tile_px x tile_px
};

// The keys every feature set has (ego_mlp's whole sample): token, ego status and history as the
// plugin ABI gives them (float32), the logged future.
TrainingSample ego_sample(const scenarios::Scene& scene);

// The sample of one stored scene: ego status and history as the plugin ABI gives them (float32),
// the logged future, and what `features` needs rendered with `settings` at frame 3. Throws
// std::invalid_argument naming the scene when CAM_F0 does not tile into 9 patches (S2-VLA's
// spatial stream needs 9) or a resolution is unusable. Deterministic.
TrainingSample training_sample(const maps::Map& map, const scenarios::Scene& scene,
                               FeatureSet features, const SampleResolution& resolution,
                               const SensorSettings& settings);

}  // namespace s2sim::sensors
