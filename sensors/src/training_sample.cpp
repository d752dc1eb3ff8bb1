#include "s2sim/sensors/training_sample.h"

#include <stdexcept>

#include <opencv2/imgproc.hpp>

#include <s2sim/scenarios/scene.h>
#include <s2sim/sensors/internvl_tiles.h>

namespace s2sim::sensors {
namespace {

// S2-VLA's spatial stream hard-codes 9 x 64 visual queries = 24 x 24.
constexpr int kS2vlaPatches = 9;

std::vector<std::uint8_t> resized_camera(std::vector<std::uint8_t> stitched,
                                         const SampleResolution& r) {
  constexpr int kWidth = 1024, kHeight = 256;
  if (r.camera_width_px == kWidth && r.camera_height_px == kHeight) return stitched;
  const cv::Mat from(kHeight, kWidth, CV_8UC3, stitched.data());
  cv::Mat to;
  // INTER_AREA averages whole pixels when shrinking, so small test resolutions do not alias.
  cv::resize(from, to, cv::Size(r.camera_width_px, r.camera_height_px), 0, 0, cv::INTER_AREA);
  return {to.data, to.data + to.total() * to.elemSize()};
}

}  // namespace

std::string_view feature_set_name(FeatureSet features) {
  switch (features) {
    case FeatureSet::kEgoMlp:
      return "ego_mlp";
    case FeatureSet::kTransfuser:
      return "transfuser";
    case FeatureSet::kS2vla:
      return "s2vla";
  }
  return "?";
}

std::optional<FeatureSet> parse_feature_set(std::string_view name) {
  for (const FeatureSet f : {FeatureSet::kEgoMlp, FeatureSet::kTransfuser, FeatureSet::kS2vla}) {
    if (feature_set_name(f) == name) return f;
  }
  return std::nullopt;
}

TrainingSample ego_sample(const scenarios::Scene& scene) {
  TrainingSample s;
  s.token = scene.token;
  const auto history = scenarios::ego_history_2hz(scene);
  for (std::size_t f = 0; f < history.size(); ++f) {
    const scenarios::EgoStatusFrame& h = history[f];
    const double values[7] = {h.pose_in_t0_frame.x,
                              h.pose_in_t0_frame.y,
                              h.pose_in_t0_frame.heading,
                              h.vx,
                              h.vy,
                              h.ax,
                              h.ay};
    for (std::size_t k = 0; k < 7; ++k) s.ego_history[f * 7 + k] = static_cast<float>(values[k]);
  }
  for (std::size_t k = 0; k < 4; ++k) s.ego_status[k] = s.ego_history[3 * 7 + 3 + k];
  s.ego_status[4 + static_cast<std::size_t>(scene.driving_command)] = 1.0f;
  const auto future = scenarios::human_future(scene);
  for (std::size_t i = 0; i < future.size(); ++i) {
    s.trajectory[i * 3 + 0] = static_cast<float>(future[i].x);
    s.trajectory[i * 3 + 1] = static_cast<float>(future[i].y);
    s.trajectory[i * 3 + 2] = static_cast<float>(future[i].heading);
  }
  return s;
}

TrainingSample training_sample(const maps::Map& map, const scenarios::Scene& scene,
                               FeatureSet features, const SampleResolution& resolution,
                               const SensorSettings& settings) {
  if (resolution.camera_width_px < 1 || resolution.camera_height_px < 1 || resolution.tile_px < 1 ||
      kInternvlTilePx % resolution.tile_px != 0) {
    throw std::invalid_argument("scene " + scene.token + ": unusable sample resolution");
  }
  TrainingSample s = ego_sample(scene);
  if (features == FeatureSet::kEgoMlp) return s;

  SensorRequest request;
  request.bev_semantic = true;
  request.agents = true;
  if (features == FeatureSet::kTransfuser) {
    request.transfuser_camera = true;
    request.lidar_histogram = true;
  } else {
    request.camera_frames[0] = kCurrentFrameMask;  // cam_f0
  }
  SensorSuite suite = render_sensors(map, scene, settings, request);
  s.bev_semantic = std::move(*suite.bev_semantic);
  s.agents = *suite.agents;
  if (features == FeatureSet::kTransfuser) {
    s.transfuser_camera = resized_camera(std::move(*suite.transfuser_camera), resolution);
    s.lidar_histogram = std::move(*suite.lidar_histogram);
    return s;
  }
  const RenderedCamera* f0 = suite.find("cam_f0", 3);
  if (!f0) throw std::invalid_argument("scene " + scene.token + ": the rig has no cam_f0");
  const TileGrid grid = internvl_grid(f0->image.width, f0->image.height);
  if (grid.patches() != kS2vlaPatches) {
    throw std::invalid_argument(
        "scene " + scene.token + ": cam_f0 of " + std::to_string(f0->image.width) + "x" +
        std::to_string(f0->image.height) + " gives " + std::to_string(grid.patches()) +
        " InternVL patches; S2-VLA needs 9 (1920x1080 gives them)");
  }
  s.cam_f0_tiles = internvl_tiles(f0->image, resolution.tile_px);
  return s;
}

}  // namespace s2sim::sensors
