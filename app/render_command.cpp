// `s2sim render SPLIT TOKEN`: a stored scene's camera images (RGB and semantic), LiDAR point
// clouds, calibration and a contact sheet with the BEV, as a policy would receive them
// (docs/sensors.md).

#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include <s2sim/scenarios/scene_store.h>
#include <s2sim/scenarios/split_store.h>
#include <s2sim/scoring/scene_maps.h>
#include <s2sim/scoring/trajectory_file.h>
#include <s2sim/sensors/contact_sheet.h>
#include <s2sim/sensors/sensor_files.h>
#include <s2sim/sensors/sensor_suite.h>
#include <s2sim/sensors/trajectory_projection.h>
#include <s2sim/sim/atomic_file.h>
#include <s2sim/sim/input_error.h>
#include <s2sim/sim/json_input.h>

#include "commands.h"

namespace s2sim::app {
namespace {

namespace fs = std::filesystem;

struct RenderArgs {
  std::string split;
  std::string token;
  std::string data_dir;
  std::string sensors = "cam_f0";
  std::string frames = "3";
  std::string rig = "nuplan";
  std::string overlay;
  bool distortion = false;
  bool depth = false;
  std::string out;
};

std::vector<std::string> comma_list(const std::string& text) {
  std::vector<std::string> items;
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, ',');) {
    if (!item.empty()) items.push_back(item);
  }
  return items;
}

// --sensors and --frames as one request: every listed sensor at every listed frame.
sensors::SensorRequest request_of(const RenderArgs& a) {
  std::uint8_t frames = 0;
  for (const std::string& f : comma_list(a.frames)) {
    if (f.size() != 1 || f[0] < '0' || f[0] > '3') {
      throw InputError("--frames: '" + f +
                       "' is not a history frame (0..3: t = -1.5, -1.0, -0.5, 0.0 s)");
    }
    frames = static_cast<std::uint8_t>(frames | (1u << (f[0] - '0')));
  }
  if (!frames) throw InputError("--frames: no frame given");
  sensors::SensorRequest request;
  const std::vector<std::string> names = comma_list(a.sensors);
  if (names.empty()) throw InputError("--sensors: no sensor given");
  for (const std::string& name : names) {
    bool known = false;
    for (std::size_t i = 0; i < sensors::kNavsimCameraNames.size(); ++i) {
      if (name == sensors::kNavsimCameraNames[i] || name == "all" || name == "cameras") {
        request.camera_frames[i] = frames;
        known = true;
      }
    }
    if (name == "lidar" || name == "all") {
      request.lidar_frames = frames;
      known = true;
    }
    if (!known) {
      throw InputError("--sensors: unknown sensor '" + name +
                       "' (cam_f0, cam_l0, cam_l1, cam_l2, cam_r0, cam_r1, cam_r2, cam_b0, "
                       "cameras, lidar, all)");
    }
  }
  return request;
}

// The overlay: a trajectory file, or a run folder's submitted trajectory for the token.
std::optional<scoring::RelativeTrajectory> overlay_of(const RenderArgs& a) {
  if (a.overlay.empty()) return std::nullopt;
  if (!fs::is_directory(a.overlay)) return scoring::read_trajectory_file(a.overlay);
  const std::string file = (fs::path(a.overlay) / "trajectories.json").string();
  const nlohmann::json doc = json_input::parse_file(file);
  for (const nlohmann::json& t : json_input::array_value(
           json_input::field(doc, "trajectories", file), file + ": trajectories")) {
    if (json_input::string_value(json_input::field(t, "token", file), file + ": token") !=
        a.token) {
      continue;
    }
    scoring::RelativeTrajectory r;
    r.interval_s =
        json_input::finite_number(json_input::field(t, "interval_s", file), file + ": interval_s");
    r.poses = json_input::pose_list(json_input::field(t, "poses", file), file + ": poses");
    if (r.poses.empty()) throw InputError(file + ": scene " + a.token + " has no trajectory");
    return r;
  }
  throw InputError(file + ": no trajectory for scene " + a.token);
}

std::vector<std::array<double, 2>> xy_of(const std::vector<sim::Pose2>& poses) {
  std::vector<std::array<double, 2>> xy{{0.0, 0.0}};
  for (const sim::Pose2& p : poses) xy.push_back({p.x, p.y});
  return xy;
}

nlohmann::ordered_json matrix_rows(const double* m, int rows, int cols) {
  nlohmann::ordered_json out = nlohmann::ordered_json::array();
  for (int r = 0; r < rows; ++r) {
    nlohmann::ordered_json row = nlohmann::ordered_json::array();
    for (int c = 0; c < cols; ++c) row.push_back(m[r * cols + c]);
    out.push_back(std::move(row));
  }
  return out;
}

// A top-down picture of a point cloud (x up, y left), coloured by height.
sensors::RgbPicture lidar_picture(const sensors::PointCloud& cloud, double half_size_m,
                                  int size_px) {
  sensors::RgbPicture p;
  p.width = p.height = size_px;
  p.rgb.assign(static_cast<std::size_t>(size_px) * size_px * 3, 10);
  const double px_per_m = size_px / (2.0 * half_size_m);
  for (std::size_t i = 0; i < cloud.num_points; ++i) {
    const double x = cloud.row(0)[i], y = cloud.row(1)[i], z = cloud.row(2)[i];
    const int col = static_cast<int>((half_size_m - y) * px_per_m);
    const int row = static_cast<int>((half_size_m - x) * px_per_m);
    if (col < 0 || row < 0 || col >= size_px || row >= size_px) continue;
    const double t = std::clamp(z / 3.0, 0.0, 1.0);
    auto* px = &p.rgb[(static_cast<std::size_t>(row) * size_px + col) * 3];
    px[0] = static_cast<std::uint8_t>(60 + 195 * t);
    px[1] = static_cast<std::uint8_t>(200 - 120 * t);
    px[2] = static_cast<std::uint8_t>(255 - 200 * t);
  }
  return p;
}

void render(const RenderArgs& a) {
  if (a.out.empty()) throw InputError("--out: no folder given");
  const sensors::SensorRequest request = request_of(a);
  sensors::SensorSettings settings;
  try {
    settings.rig = sensors::resolve_camera_rig(a.rig);
  } catch (const std::exception& e) {
    throw InputError(std::string("--rig: ") + e.what());
  }
  settings.distortion = a.distortion;
  settings.semantic = true;
  settings.depth = a.depth;
  if (const std::string why = sensors::unsupported_sensors(request, settings.rig); !why.empty()) {
    throw InputError("--sensors " + why);
  }
  const std::optional<scoring::RelativeTrajectory> overlay = overlay_of(a);

  const scenarios::SceneStore store =
      scenarios::SceneStore::open(scenarios::split_store_path(a.split, a.data_dir));
  const scenarios::Scene scene = store.load(a.token);
  scoring::SceneMaps maps;
  const maps::Map& map = maps.get(scene.map_name);
  sensors::SensorSuite suite = sensors::render_sensors(map, scene, settings, request);

  const fs::path dir(a.out);
  fs::create_directories(dir);
  std::vector<sensors::RgbPicture> pictures;
  std::vector<std::string> labels;
  pictures.reserve(suite.cameras.size() + suite.lidars.size() + 1);
  nlohmann::ordered_json calibration;
  calibration["rig"] = settings.rig.name;
  calibration["distortion_applied"] = settings.distortion;
  calibration["frames"] =
      "0..3 at t = -1.5, -1.0, -0.5, 0.0 s; camera_to_ego is in each frame's ego frame";
  nlohmann::ordered_json cameras = nlohmann::ordered_json::object();
  for (sensors::RenderedCamera& c : suite.cameras) {
    const std::string stem = c.calibration->name + "_" + std::to_string(c.frame);
    if (overlay && c.frame == 3) {
      sensors::draw_trajectory(c.image, *c.calibration, xy_of(overlay->poses), {40, 255, 60}, 6,
                               settings.distortion);
    }
    sensors::write_rgb_png(dir / (stem + ".png"), c.image.width, c.image.height, c.image.rgb);
    sensors::write_grey_png(dir / (stem + ".semantic.png"), c.image.width, c.image.height,
                            c.image.semantic);
    if (a.depth) {
      const std::size_t shape[] = {static_cast<std::size_t>(c.image.height),
                                   static_cast<std::size_t>(c.image.width)};
      sensors::write_npy_float32(dir / (stem + ".depth.npy"), shape, c.image.depth_m);
    }
    const sensors::CameraCalibration& k = *c.calibration;
    const auto m = sensors::camera_to_ego_matrix(k);
    cameras[k.name] = {{"width", k.width_px},
                       {"height", k.height_px},
                       {"K", matrix_rows(k.intrinsics.data(), 3, 3)},
                       {"distortion", k.distortion},
                       {"camera_to_ego", matrix_rows(m.data(), 4, 4)}};
    pictures.push_back({c.image.width, c.image.height, c.image.rgb});
    labels.push_back(stem);
  }
  calibration["cameras"] = std::move(cameras);
  for (const sensors::RenderedLidar& l : suite.lidars) {
    const std::size_t shape[] = {6, l.cloud.num_points};
    sensors::write_npy_float32(dir / ("lidar_" + std::to_string(l.frame) + ".npy"), shape,
                               l.cloud.data);
    pictures.push_back(lidar_picture(l.cloud, 40.0, 800));
    labels.push_back("lidar_" + std::to_string(l.frame) + " (top down, 80 m)");
  }
  sim::write_file_atomically((dir / "calibration.json").string(), calibration.dump(2) + "\n");

  std::vector<sensors::BevPictureTrack> tracks;
  std::vector<sim::Pose2> human;
  for (const sim::Pose2& p : scenarios::human_future(scene)) human.push_back(p);
  tracks.push_back({xy_of(human), {255, 170, 0}});
  if (overlay) tracks.push_back({xy_of(overlay->poses), {40, 255, 60}});
  pictures.push_back(sensors::bev_picture(map, scene, 3, 40.0, 800, tracks));
  labels.push_back("BEV frame 3 (80 m; human orange" +
                   std::string(overlay ? ", overlay green)" : ")"));
  std::vector<sensors::LabelledPicture> sheet;
  for (std::size_t i = 0; i < pictures.size(); ++i) sheet.push_back({labels[i], &pictures[i]});
  const sensors::RgbPicture contact = sensors::contact_sheet(sheet, 3, 640);
  sensors::write_rgb_png(dir / "contact_sheet.png", contact.width, contact.height, contact.rgb);
}

}  // namespace

void add_render_command(CLI::App& app) {
  auto a = std::make_shared<RenderArgs>();
  CLI::App* cmd = app.add_subcommand(
      "render", "Render a stored scene's cameras, LiDAR and BEV as a policy would receive them");
  cmd->add_option("split", a->split, "Split name, .yaml definition or .sqlite store")->required();
  cmd->add_option("token", a->token, "Scene token")->required();
  cmd->add_option("--data", a->data_dir, "Directory of the scene stores (default: scenarios/data)");
  cmd->add_option("--sensors", a->sensors,
                  "Comma-separated: cam_f0, cam_l0, cam_l1, cam_l2, cam_r0, cam_r1, cam_r2, "
                  "cam_b0, cameras, lidar, all (default cam_f0)");
  cmd->add_option("--frames", a->frames,
                  "History frames, comma-separated: 0..3 (t = -1.5, -1.0, -0.5, 0 s; default 3)");
  cmd->add_option("--rig", a->rig, "A bundled rig (nuplan, wide_front) or a rig YAML file");
  cmd->add_option("--overlay", a->overlay,
                  "A trajectory JSON file or a run folder: draw its trajectory for this scene into "
                  "the frame-3 images and the BEV");
  cmd->add_flag("--distortion", a->distortion, "Apply the rig's lens distortion");
  cmd->add_flag("--depth", a->depth, "Also write <camera>_<frame>.depth.npy (float32 metres)");
  cmd->add_option("--out,-o", a->out, "Output folder")->required();
  cmd->callback([a] { render(*a); });
}

}  // namespace s2sim::app
