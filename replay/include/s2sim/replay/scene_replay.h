#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <s2sim/eval/run_folder.h>
#include <s2sim/scenarios/scene.h>
#include <s2sim/sim/oriented_box.h>
#include <s2sim/sim/pose2.h>

namespace s2sim::replay {

// Everything one replay video shows, in the rear-axle frame of the ego at t0 (x forward, y left),
// as plain data: built from a run folder by re-simulating the stored plan with the scorer's own
// rollout (docs/formats.md, "Replays"), then drawn by write_replay.
struct ReplayObject {
  std::string token;
  scenarios::ObjectType type = scenarios::ObjectType::kVehicle;
  sim::OrientedBox box;
};

// An infraction at its step, from the scorer's findings (the same ones `score --explain` words).
struct ReplayEvent {
  enum class Kind : std::uint8_t { kCollision, kOffRoad, kTimeToCollision };
  Kind kind = Kind::kCollision;
  int step = 0;
  std::string object_token;  // collision, TTC
  std::string object_type;
  std::uint8_t corners = 0;  // off-road: bit c is corner c (FL, RL, RR, FR)
  int projection_steps = 0;  // TTC: the ego box projected this many 0.1 s steps ahead
};

// Where a point of the t0 ego frame lands in the BEV panel: forward is up, left is left.
struct BevView {
  int width_px = 640;
  int height_px = 640;
  double metres_per_px = 0.125;  // 80 m x 80 m at the least
  double x_behind_m = 16.0;      // how far behind the t0 rear axle the bottom edge is
  double x_max_m() const { return height_px * metres_per_px - x_behind_m; }
  double y_max_m() const { return 0.5 * width_px * metres_per_px; }
  // (column, row) in pixels, fractional.
  std::pair<double, double> to_pixel(double x_m, double y_m) const {
    return {(y_max_m() - y_m) / metres_per_px, (x_max_m() - x_m) / metres_per_px};
  }
};

// The view of a scene: at least 80 m x 80 m, larger (coarser) when the simulated, planned,
// human and PDM-Closed paths do not fit with 12 m to spare behind and 24 m ahead (and 12 m each
// side); between 12 m and 40% of the view behind the t0 rear axle.
BevView fit_view(const std::vector<std::vector<sim::Pose2>>& paths);

struct ReplayScene {
  std::string token;
  std::string run_label;  // the policy's name
  std::string map_name;
  std::string command;
  scoring::ScoringMode mode = scoring::ScoringMode::kNavsimV1;
  std::vector<std::pair<std::string, double>> scores;        // the run's row: column, value
  std::vector<std::pair<std::string, std::string>> reasons;  // explain(): metric, why
  std::vector<sim::Pose2> simulated;               // 41 ego rear-axle poses at 0.1 s from t0
  std::vector<double> simulated_speed;             // m/s, per simulated pose
  std::vector<sim::Pose2> plan;                    // the submitted poses (0.5 s apart)
  std::vector<sim::Pose2> human;                   // the logged future (0.5 s apart)
  std::vector<sim::Pose2> pdm_closed;              // PDM-Closed's reference at 0.1 s
  std::vector<std::vector<ReplayObject>> objects;  // per simulated step (10 Hz from t0)
  std::vector<ReplayEvent> events;
  double ego_length_m = 0.0, ego_width_m = 0.0, ego_rear_axle_to_center_m = 0.0;
  // The map around the ego at t0, one class id per pixel (sensors::class_id_image) of the view's
  // raster, row-major.
  std::vector<std::uint8_t> map_classes;
  BevView view;  // fit_view of the scene's paths; map_classes is its raster
  // The camera panel: CAM_F0 of the `nuplan` rig at a third of its resolution, rendered from the
  // simulated ego at every step (the world of sample 15 + step) with the plan drawn in; RGB,
  // row-major. Empty: no camera panel.
  int camera_width_px = 0, camera_height_px = 0;
  std::vector<std::vector<std::uint8_t>> camera_rgb;  // per simulated step
  // The boxes the policy detected at t0 (its auxiliary output, `aux/<token>.json` of the run
  // folder), in the t0 rear-axle frame; drawn as outlines on the frames of the first 0.5 s.
  std::vector<sim::OrientedBox> predicted_boxes;
};

// Colours (BGR) of the panel, public so tests can look for them in decoded frames.
struct ReplayColours {
  static constexpr std::array<std::uint8_t, 3> kEgo = {0, 140, 255};  // orange
  static constexpr std::array<std::uint8_t, 3> kPlan = {255, 80, 0};
  static constexpr std::array<std::uint8_t, 3> kHuman = {60, 200, 60};
  static constexpr std::array<std::uint8_t, 3> kPdmClosed = {200, 60, 200};
  static constexpr std::array<std::uint8_t, 3> kInfraction = {0, 0, 230};
  static constexpr std::array<std::uint8_t, 3> kPredicted = {255, 230, 0};  // cyan
};

// Builds replays of a run's scenes: the scene from the run's split store (its hash must still be
// the run's), the plan from trajectories.json, re-simulated and explained by the run's scorer
// mode. Opens the store, reads the trajectories and loads maps once for all scenes.
class RunReplayer {
 public:
  // Throws InputError naming the file for a store that is missing or changed, or bad
  // trajectories.
  explicit RunReplayer(const eval::RunFolder& run);
  RunReplayer(RunReplayer&&) noexcept;
  ~RunReplayer();
  // Throws InputError naming the run and token for an unknown or invalid scene.
  ReplayScene scene(const std::string& token) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

struct ReplayFiles {
  std::string video;  // the MP4, or the folder of the PNG sequence when no encoder opened
  std::string codec;  // "avc1", "mp4v" or "png"
  int frames = 0;
  std::vector<std::string> key_frames;  // PNGs: t0, each infraction's step, the last step
};

// Writes `<out_dir>/<token>.mp4` (10 frames/s, one frame per simulated step), key-frame PNGs
// `<out_dir>/<token>_<step>.png` and `<out_dir>/<token>.json` (what the video shows: scores,
// reasons, events, the view; docs/formats.md, "Replays"); creates out_dir.
ReplayFiles write_replay(const ReplayScene& scene, const std::string& out_dir);

// One frame of the video (BGR, row-major, width x height x 3), for tests and thumbnails.
struct Frame {
  int width = 0, height = 0;
  std::vector<std::uint8_t> bgr;
};
Frame render_replay_frame(const ReplayScene& scene, int step);

}  // namespace s2sim::replay
