#include "s2sim/policy/plugin_policy.h"

#include <algorithm>
#include <cstddef>
#include <exception>
#include <iterator>
#include <string>
#include <vector>

#include <dlfcn.h>

#include <s2sim/policy/plugin_abi.h>
#include <s2sim/sim/input_error.h>

namespace s2sim::policy {
namespace {

constexpr auto kTrajectoryCapacity = static_cast<std::uint32_t>(kPluginTrajectoryCapacity);

// ABI v1's structs are prefixes of v2's: its observation ends where v2's sensor fields begin, and
// its info struct held name, version, inputs and thread_safe (padded to pointer alignment).
constexpr std::size_t kV1ObservationSize = offsetof(S2simObservation, num_cameras);
constexpr std::size_t kV1InfoSize = 24;
static_assert(offsetof(S2simPolicyInfo, sensors) == 20, "ABI v1 prefix of S2simPolicyInfo moved");

struct LibraryHandle {
  void* handle = nullptr;
  ~LibraryHandle() {
    if (handle) ::dlclose(handle);
  }
};

std::string safe_string(const char* s) {
  return s ? std::string(s) : std::string("(null)");
}

int32_t in_drivable_area_trampoline(const void* context, double x, double y) {
  const auto* map = static_cast<const PrivilegedMap*>(context);
  return map && map->in_drivable_area && map->in_drivable_area(x, y) ? 1 : 0;
}

class PluginPolicy final : public Policy {
 public:
  PluginPolicy(std::shared_ptr<LibraryHandle> library, const S2simPolicyApi* api, void* handle,
               PolicyInfo info)
      : library_(std::move(library)), api_(api), handle_(handle), info_(std::move(info)) {}

  ~PluginPolicy() override {
    if (handle_) api_->destroy(handle_);
  }

  const PolicyInfo& info() const override { return info_; }

  Plan plan(const Observation& obs) override {
    // Marshal into the C structs; everything stays alive for the duration of the call.
    std::vector<S2simEgoStatus> history(obs.ego_history.size());
    for (std::size_t i = 0; i < obs.ego_history.size(); ++i) {
      const EgoStatus& e = obs.ego_history[i];
      history[i] = {{e.pose.x, e.pose.y, e.pose.heading}, {e.vx, e.vy}, {e.ax, e.ay}};
    }
    std::vector<S2simImage> images(obs.images.size());
    for (std::size_t i = 0; i < obs.images.size(); ++i) {
      const SensorImage& s = obs.images[i];
      S2simImage& c = images[i];
      c.name = s.name.c_str();
      c.width = s.width;
      c.height = s.height;
      c.channels = s.channels;
      c.stride_bytes = s.width * s.channels;
      c.data = s.data.data();
      std::copy(s.intrinsics.begin(), s.intrinsics.end(), c.intrinsics);
      std::copy(s.sensor_to_ego.begin(), s.sensor_to_ego.end(), c.sensor_to_ego);
      c.metres_per_pixel = s.metres_per_pixel;
    }
    std::vector<S2simObjectBox> objects(obs.objects.size());
    for (std::size_t i = 0; i < obs.objects.size(); ++i) {
      const ObjectBox& o = obs.objects[i];
      objects[i] = {o.token.c_str(), o.type, o.x, o.y, o.heading, o.length, o.width, o.vx, o.vy};
    }
    S2simMapAccess map{};
    if (obs.map) {
      map.num_centerline_points = static_cast<uint32_t>(obs.map->centerline_xy.size() / 2);
      map.centerline_xy = obs.map->centerline_xy.data();
      map.centerline_speed_limit_mps = obs.map->centerline_speed_limit_mps.data();
      map.num_red_light_stops = static_cast<uint32_t>(obs.map->red_light_stop_xy.size() / 2);
      map.red_light_stop_xy = obs.map->red_light_stop_xy.data();
      map.context = &*obs.map;
      map.in_drivable_area = &in_drivable_area_trampoline;
    }
    S2simObservation c_obs{};
    c_obs.scene_token = obs.scene_token.c_str();
    c_obs.timestamp_us = obs.timestamp_us;
    c_obs.num_history = static_cast<uint32_t>(history.size());
    c_obs.ego_history = history.data();
    for (int i = 0; i < 4; ++i) c_obs.driving_command[i] = obs.driving_command[i];
    c_obs.num_images = static_cast<uint32_t>(images.size());
    c_obs.images = images.empty() ? nullptr : images.data();
    c_obs.num_objects = static_cast<uint32_t>(objects.size());
    c_obs.objects = objects.empty() ? nullptr : objects.data();
    c_obs.map = obs.map ? &map : nullptr;

    // ABI v2 fields; a v1 plugin never reads past c_obs.map.
    std::vector<S2simCameraImage> cameras(obs.sensors.cameras.size());
    for (std::size_t i = 0; i < cameras.size(); ++i) {
      const sensors::RenderedCamera& r = obs.sensors.cameras[i];
      S2simCameraImage& c = cameras[i];
      c.name = r.calibration->name.c_str();
      c.camera = r.camera;
      c.frame = r.frame;
      c.width = r.image.width;
      c.height = r.image.height;
      c.stride_bytes = r.image.width * 3;
      c.rgb = r.image.rgb.data();
      std::copy(r.calibration->intrinsics.begin(), r.calibration->intrinsics.end(), c.intrinsics);
      std::copy(r.calibration->distortion.begin(), r.calibration->distortion.end(), c.distortion);
      const auto m = sensors::camera_to_ego_matrix(*r.calibration);
      std::copy(m.begin(), m.end(), c.camera_to_ego);
    }
    std::vector<S2simPointCloud> lidars(obs.sensors.lidars.size());
    for (std::size_t i = 0; i < lidars.size(); ++i) {
      const sensors::RenderedLidar& l = obs.sensors.lidars[i];
      lidars[i] = {l.frame, static_cast<uint32_t>(l.cloud.num_points), l.cloud.data.data()};
    }
    S2simLearningTargets targets{};
    std::vector<float> agent_states;
    const sensors::SensorSuite& suite = obs.sensors;
    const bool any_target =
        suite.bev_semantic || suite.agents || suite.transfuser_camera || suite.lidar_histogram;
    if (suite.bev_semantic) targets.bev_semantic = suite.bev_semantic->data();
    if (suite.agents) {
      for (const auto& state : suite.agents->states) {
        agent_states.insert(agent_states.end(), state.begin(), state.end());
      }
      targets.num_agents = static_cast<uint32_t>(suite.agents->count);
      targets.agent_states = agent_states.data();
      targets.agent_labels = suite.agents->labels.data();
    }
    if (suite.transfuser_camera) targets.transfuser_camera = suite.transfuser_camera->data();
    if (suite.lidar_histogram) targets.lidar_histogram = suite.lidar_histogram->data();
    if (info_.abi_version >= 2) {
      c_obs.num_cameras = static_cast<uint32_t>(cameras.size());
      c_obs.cameras = cameras.empty() ? nullptr : cameras.data();
      c_obs.num_lidars = static_cast<uint32_t>(lidars.size());
      c_obs.lidars = lidars.empty() ? nullptr : lidars.data();
      c_obs.targets = any_target ? &targets : nullptr;
    }

    std::vector<S2simPose> buffer(kTrajectoryCapacity);
    S2simTrajectory out{kTrajectoryCapacity, 0, 0.0, buffer.data()};
    int32_t rc = S2SIM_ERROR;
    try {
      rc = api_->plan(handle_, &c_obs, &out);
    } catch (const std::exception& e) {
      throw PolicyError(std::string("plugin threw an exception: ") + e.what());
    } catch (...) {
      throw PolicyError("plugin threw a non-standard exception");
    }
    if (rc != S2SIM_OK) {
      throw PolicyError("plugin returned error " + std::to_string(rc) + ": " +
                        safe_string(api_->last_error(handle_)));
    }
    if (out.num_poses > kTrajectoryCapacity) {
      throw PolicyError("plugin wrote " + std::to_string(out.num_poses) +
                        " poses into a buffer of " + std::to_string(kTrajectoryCapacity));
    }
    Plan plan;
    plan.interval_s = out.interval_s;
    plan.poses.reserve(out.num_poses);
    for (uint32_t i = 0; i < out.num_poses; ++i) {
      plan.poses.push_back({buffer[i].x, buffer[i].y, buffer[i].heading});
    }
    return plan;
  }

 private:
  std::shared_ptr<LibraryHandle> library_;
  const S2simPolicyApi* api_;
  void* handle_;
  PolicyInfo info_;
};

void check_size(const std::string& path, const char* what, std::uint32_t got, std::size_t want) {
  if (got != want) {
    throw InputError(path + ": plugin was built with sizeof(" + what +
                     ") = " + std::to_string(got) + ", s2sim has " + std::to_string(want) +
                     " (rebuild it against this s2sim's plugin_abi.h)");
  }
}

}  // namespace

std::unique_ptr<Policy> load_plugin_policy(const std::string& path, const std::string& config) {
  auto library = std::make_shared<LibraryHandle>();
  library->handle = ::dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!library->handle) {
    throw InputError(path + ": cannot load policy plugin: " + safe_string(::dlerror()));
  }
  ::dlerror();
  void* symbol = ::dlsym(library->handle, S2SIM_POLICY_ENTRY_SYMBOL);
  if (!symbol) {
    throw InputError(path + ": not an s2sim policy plugin: it does not export " +
                     S2SIM_POLICY_ENTRY_SYMBOL);
  }
  const auto entry = reinterpret_cast<S2simPolicyEntryFn>(symbol);
  const S2simPolicyApi* api = entry();
  if (!api) throw InputError(path + ": " + S2SIM_POLICY_ENTRY_SYMBOL + " returned NULL");
  const std::uint32_t abi = api->abi_version;
  if (abi != 1 && abi != S2SIM_POLICY_ABI_VERSION) {
    throw InputError(path + ": plugin ABI version " + std::to_string(abi) +
                     ", this s2sim speaks versions 1 and " +
                     std::to_string(S2SIM_POLICY_ABI_VERSION));
  }
  check_size(path, "S2simPolicyApi", api->api_size, sizeof(S2simPolicyApi));
  check_size(path, "S2simObservation", api->observation_size,
             abi == 1 ? kV1ObservationSize : sizeof(S2simObservation));
  check_size(path, "S2simTrajectory", api->trajectory_size, sizeof(S2simTrajectory));
  check_size(path, "S2simPolicyInfo", api->info_size,
             abi == 1 ? kV1InfoSize : sizeof(S2simPolicyInfo));
  if (!api->create || !api->describe || !api->plan || !api->last_error || !api->destroy) {
    throw InputError(path + ": plugin API table has a NULL function");
  }

  void* handle = api->create(config.c_str());
  if (!handle) {
    throw InputError(path +
                     ": plugin could not be created: " + safe_string(api->last_error(nullptr)));
  }
  S2simPolicyInfo c_info{};
  if (api->describe(handle, &c_info) != S2SIM_OK) {
    const std::string why = safe_string(api->last_error(handle));
    api->destroy(handle);
    throw InputError(path + ": plugin describe() failed: " + why);
  }
  if (c_info.abi_version != abi) {
    api->destroy(handle);
    throw InputError(path + ": plugin describes ABI version " + std::to_string(c_info.abi_version) +
                     ", its API table says " + std::to_string(abi));
  }
  PolicyInfo info;
  if (abi >= 2) {
    const S2simSensorRequest& r = c_info.sensors;
    for (std::size_t i = 0; i < info.sensors.camera_frames.size(); ++i) {
      info.sensors.camera_frames[i] = r.camera_frames[i];
    }
    info.sensors.lidar_frames = r.lidar_frames;
    info.sensors.bev_semantic = (r.targets & S2SIM_TARGET_BEV_SEMANTIC) != 0;
    info.sensors.agents = (r.targets & S2SIM_TARGET_AGENTS) != 0;
    info.sensors.transfuser_camera = (r.targets & S2SIM_FEATURE_TRANSFUSER_CAMERA) != 0;
    info.sensors.lidar_histogram = (r.targets & S2SIM_FEATURE_LIDAR_HISTOGRAM) != 0;
    const bool bad_frames = std::any_of(std::begin(r.camera_frames), std::end(r.camera_frames),
                                        [](uint8_t m) { return m > 0xF; }) ||
                            r.lidar_frames > 0xF;
    const uint32_t known_targets = S2SIM_TARGET_BEV_SEMANTIC | S2SIM_TARGET_AGENTS |
                                   S2SIM_FEATURE_TRANSFUSER_CAMERA | S2SIM_FEATURE_LIDAR_HISTOGRAM;
    if (bad_frames || (r.targets & ~known_targets)) {
      api->destroy(handle);
      throw InputError(path +
                       ": plugin asks for sensors outside ABI v2 (frame masks above 0xF or "
                       "unknown target bits)");
    }
  }
  info.name = safe_string(c_info.name);
  info.abi_version = c_info.abi_version;
  info.inputs = c_info.inputs;
  info.thread_safe = c_info.thread_safe != 0;
  info.source = path;
  return std::make_unique<PluginPolicy>(std::move(library), api, handle, std::move(info));
}

}  // namespace s2sim::policy
