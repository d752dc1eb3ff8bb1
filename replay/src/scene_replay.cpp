// A replay re-simulates: the run folder stores the plan (trajectories.json), and the scorer's
// rollout (LQR tracking + kinematic bicycle, deterministic) gives back the very states the run
// scored, with the findings `score --explain` words (docs/formats.md, "Replays").

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>

#include <nlohmann/json.hpp>

#include <s2sim/replay/scene_replay.h>
#include <s2sim/scenarios/scene_store.h>
#include <s2sim/scoring/explanation.h>
#include <s2sim/scoring/scene_maps.h>
#include <s2sim/scoring/scene_preparation.h>
#include <s2sim/scoring/scene_scorer.h>
#include <s2sim/sensors/bev_raster.h>
#include <s2sim/sensors/camera_renderer.h>
#include <s2sim/sensors/camera_rig.h>
#include <s2sim/sensors/frame_world.h>
#include <s2sim/sensors/ground_texture.h>
#include <s2sim/sensors/trajectory_projection.h>
#include <s2sim/sim/input_error.h>
#include <s2sim/sim/json_input.h>

namespace s2sim::replay {
namespace {

std::vector<sim::Pose2> to_t0_frame(const sim::Pose2& t0, const std::vector<sim::Pose2>& global,
                                    std::size_t limit) {
  std::vector<sim::Pose2> out;
  for (std::size_t i = 0; i < global.size() && i < limit; ++i) {
    out.push_back(sim::relative_to(t0, global[i]));
  }
  return out;
}

std::string track_token(const scoring::SceneScorer& scorer, std::uint32_t track) {
  return scorer.scene().observation.occupancy->track(track).token;
}
std::string track_type(const scoring::SceneScorer& scorer, std::uint32_t track) {
  return std::string(
      scenarios::object_type_name(scorer.scene().observation.occupancy->track(track).type));
}

void add_events(ReplayScene& out, const scoring::SceneScorer& scorer,
                const scoring::ProposalFindings& f) {
  using Kind = ReplayEvent::Kind;
  if (const auto& c = f.collisions.decisive) {
    out.events.push_back({Kind::kCollision, c->step, track_token(scorer, c->track),
                          track_type(scorer, c->track), 0, 0});
  }
  if (f.first_off_road_step >= 0) {
    out.events.push_back({Kind::kOffRoad, f.first_off_road_step, "", "", f.off_road_corners, 0});
  }
  if (f.ttc.score < 1.0 && f.ttc.first) {
    const scoring::TtcEvent& e = *f.ttc.first;
    out.events.push_back({Kind::kTimeToCollision, e.step, track_token(scorer, e.track),
                          track_type(scorer, e.track), 0, e.projection_steps});
  }
}

void add_objects(ReplayScene& out, const scenarios::Scene& scene, const sim::Pose2& t0) {
  for (std::size_t step = 0; step < out.simulated.size(); ++step) {
    std::vector<ReplayObject> frame;
    const int sample = scenarios::kCurrentSample + static_cast<int>(step);
    if (sample >= scenarios::kNumSamples) break;
    for (const scenarios::ObjectAtSample& o : scenarios::objects_at(scene, sample)) {
      sim::OrientedBox box = o.box;
      box.center = sim::relative_to(t0, o.box.center);
      frame.push_back({scene.objects[o.track_index].token, o.type, box});
    }
    out.objects.push_back(std::move(frame));
  }
}

void add_map(ReplayScene& out, const maps::Map& map, const sim::Pose2& t0, const BevView& view) {
  sensors::RasterSpec spec;
  spec.width_px = view.width_px;
  spec.height_px = view.height_px;
  spec.x_min_m = -view.x_behind_m;
  spec.x_max_m = view.x_max_m();
  spec.y_min_m = -view.y_max_m();
  spec.y_max_m = view.y_max_m();
  out.map_classes = sensors::class_id_image(sensors::rasterize_bev(map, t0, spec));
}

const eval::RunRow& valid_row(const eval::RunFolder& run, const std::string& token) {
  const std::size_t i = run.row_index(token);
  if (i == std::string::npos) {
    throw InputError(run.dir + ": the run has no scene " + token);
  }
  if (!run.rows[i].valid) {
    throw InputError(run.dir + ": scene " + token +
                     " is invalid in this run (summary.json says why): nothing to replay");
  }
  return run.rows[i];
}

}  // namespace

BevView fit_view(const std::vector<std::vector<sim::Pose2>>& paths) {
  constexpr double kMargin_m = 12.0, kMinSide_m = 80.0;
  double x_min = 0.0, x_max = 0.0, y_abs = 0.0;
  for (const auto& path : paths) {
    for (const sim::Pose2& p : path) {
      x_min = std::min(x_min, p.x);
      x_max = std::max(x_max, p.x);
      y_abs = std::max(y_abs, std::abs(p.y));
    }
  }
  BevView view;
  // One margin behind, two ahead: what the ego drives into matters more.
  const double side =
      std::max({kMinSide_m, x_max - x_min + 3 * kMargin_m, 2 * (y_abs + kMargin_m)});
  view.metres_per_px = side / view.height_px;
  view.x_behind_m =
      std::clamp(side / 2 - (x_min + x_max) / 2 - kMargin_m / 2, kMargin_m, 0.4 * side);
  return view;
}

struct RunReplayer::Impl {
  explicit Impl(const eval::RunFolder& r)
      : run(r),
        trajectories(eval::read_run_trajectories(r)),
        store(scenarios::SceneStore::open(r.store_path)) {
    if (store.metadata().split_hash != run.split_hash) {
      throw InputError(run.store_path + ": the split changed since " + run.dir +
                       " was made (hash " + store.metadata().split_hash + ", the run has " +
                       run.split_hash + ")");
    }
  }
  const eval::RunFolder& run;
  std::map<std::string, scoring::RelativeTrajectory, std::less<>> trajectories;
  scenarios::SceneStore store;
  mutable scoring::SceneMaps maps;
};

RunReplayer::RunReplayer(const eval::RunFolder& run) : impl_(std::make_unique<Impl>(run)) {}
RunReplayer::RunReplayer(RunReplayer&&) noexcept = default;
RunReplayer::~RunReplayer() = default;

namespace {

// CAM_F0 at a third of its size: the panel is as wide as the BEV panel and costs ~1 ms a frame.
sensors::CameraCalibration replay_camera() {
  static const sensors::CameraCalibration camera = [] {
    sensors::CameraCalibration c = *sensors::resolve_camera_rig("nuplan").find("cam_f0");
    constexpr int kScale = 3;
    c.width_px /= kScale;
    c.height_px /= kScale;
    for (const int i : {0, 1, 2, 4, 5}) c.intrinsics[static_cast<std::size_t>(i)] /= kScale;
    return c;
  }();
  return camera;
}

void add_camera(ReplayScene& out, const maps::Map& map, const scenarios::Scene& scene,
                const sim::Pose2& t0, const std::vector<sim::EgoState>& simulated) {
  const sensors::CameraCalibration camera = replay_camera();
  // The texture's fine level covers 20 m around its centre; the ego moves up to ~80 m in 4 s, so
  // the texture follows it (rebuilt once it is 8 m away, ~3 ms each time).
  constexpr double kFollow_m = 8.0;
  sim::Point2 centre{t0.x, t0.y};
  sensors::GroundTexture ground = sensors::build_ground_texture(map, centre);
  out.camera_width_px = camera.width_px;
  out.camera_height_px = camera.height_px;
  const std::size_t steps =
      std::min<std::size_t>(simulated.size(), scenarios::kNumSamples - scenarios::kCurrentSample);
  for (std::size_t k = 0; k < steps; ++k) {
    const sim::Pose2 ego{simulated[k].x, simulated[k].y, simulated[k].heading};
    if (std::hypot(ego.x - centre.x, ego.y - centre.y) > kFollow_m) {
      centre = {ego.x, ego.y};
      ground = sensors::build_ground_texture(map, centre);
    }
    const sensors::FrameWorld world = sensors::build_world_at(
        map, scene, scenarios::kCurrentSample + static_cast<int>(k), ego, &ground);
    sensors::CameraImage image = sensors::render_camera(world, camera);
    // The plan (t0 frame) seen from the ego of this step.
    std::vector<std::array<double, 2>> plan{{0.0, 0.0}};
    for (const sim::Pose2& p : out.plan) {
      const sim::Pose2 here = sim::relative_to(ego, sim::compose(t0, p));
      plan.push_back({here.x, here.y});
    }
    // ReplayColours are BGR; the camera image is RGB.
    const auto& c = ReplayColours::kPlan;
    sensors::draw_trajectory(image, camera, plan, {c[2], c[1], c[0]}, 3);
    out.camera_rgb.push_back(std::move(image.rgb));
  }
}

}  // namespace

namespace {

// The boxes of `<run>/aux/<token>.json` (written when the policy returned auxiliary outputs);
// none when there is no such file.
std::vector<sim::OrientedBox> read_predicted_boxes(const std::string& run_dir,
                                                   const std::string& token) {
  const std::string path = run_dir + "/aux/" + token + ".json";
  std::vector<sim::OrientedBox> boxes;
  if (!std::filesystem::exists(path)) return boxes;
  const nlohmann::json j = json_input::parse_file(path);
  const nlohmann::json& list = json_input::field(j, "boxes", path);
  std::size_t i = 0;
  for (const nlohmann::json& b : json_input::array_value(list, path + ".boxes")) {
    const std::string where = path + ".boxes[" + std::to_string(i++) + "]";
    const auto& values = json_input::array_value(b, where);
    if (values.size() != 5) throw InputError(where + ": expected [x, y, heading, length, width]");
    double v[5];
    for (std::size_t k = 0; k < 5; ++k) v[k] = json_input::finite_number(values[k], where);
    boxes.push_back({{v[0], v[1], v[2]}, v[3], v[4]});
  }
  return boxes;
}

}  // namespace

ReplayScene RunReplayer::scene(const std::string& token) const {
  const eval::RunFolder& run = impl_->run;
  const eval::RunRow& row = valid_row(run, token);
  const auto plan = impl_->trajectories.find(token);
  if (plan == impl_->trajectories.end() || plan->second.poses.empty()) {
    throw InputError(run.dir + "/trajectories.json: no trajectory for scene " + token);
  }
  const scenarios::Scene scene = impl_->store.load(token);
  const maps::Map& map = impl_->maps.get(scene.map_name);
  const scoring::ScorerVersion version = scoring::scorer_version(run.mode);
  const scoring::PreparedScene prepared = scoring::prepare_scene(scene, map, version);
  const scoring::SceneScorer scorer(prepared.context, version, prepared.drivable_map,
                                    prepared.context.pdm_closed_trajectory);
  const scoring::SceneScorer::Result result = scorer.score(plan->second, true);

  ReplayScene out;
  out.token = token;
  out.run_label = run.policy_name;
  out.map_name = scene.map_name;
  out.command = std::string(scenarios::driving_command_name(scene.driving_command));
  out.mode = run.mode;
  for (std::size_t c = 0; c < run.columns.size(); ++c) {
    out.scores.emplace_back(run.columns[c], row.values[c]);
  }
  out.reasons = scoring::explain(scorer, result);
  const sim::Pose2 t0 = scenarios::ego_pose(scene, scenarios::kCurrentSample);
  for (const sim::EgoState& s : result.simulated) {
    out.simulated.push_back(sim::relative_to(t0, {s.x, s.y, s.heading}));
    out.simulated_speed.push_back(std::hypot(s.vx, s.vy));
  }
  out.plan = plan->second.poses;
  const auto human = scenarios::human_future(scene);
  out.human.assign(human.begin(), human.end());
  out.pdm_closed = to_t0_frame(t0, prepared.context.pdm_closed_trajectory, out.simulated.size());
  add_objects(out, scene, t0);
  if (result.findings) add_events(out, scorer, *result.findings);
  const sim::VehicleParameters& vehicle = scorer.scene().vehicle;
  out.ego_length_m = vehicle.length();
  out.ego_width_m = vehicle.width;
  out.ego_rear_axle_to_center_m = vehicle.rear_axle_to_center();
  out.view = fit_view({out.simulated, out.plan, out.human, out.pdm_closed});
  add_map(out, map, t0, out.view);
  add_camera(out, map, scene, t0, result.simulated);
  out.predicted_boxes = read_predicted_boxes(run.dir, token);
  return out;
}

}  // namespace s2sim::replay
