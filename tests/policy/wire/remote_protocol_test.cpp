#include <algorithm>
#include <cmath>
#include <cstring>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <msgpack.hpp>

#include <s2sim/policy/plugin_abi.h>
#include <s2sim/policy/remote_protocol.h>

namespace s2sim::policy::remote {
namespace {

using Bytes = std::vector<std::uint8_t>;

// ---------------------------------------------------------------------------------------------
// Hand-crafting messages

struct Writer {
  msgpack::sbuffer buffer;
  msgpack::packer<msgpack::sbuffer> pk{buffer};
  Writer& str(std::string_view s) {
    pk.pack_str(static_cast<std::uint32_t>(s.size()));
    pk.pack_str_body(s.data(), static_cast<std::uint32_t>(s.size()));
    return *this;
  }
  Writer& map(std::uint32_t n) {
    pk.pack_map(n);
    return *this;
  }
  Writer& array(std::uint32_t n) {
    pk.pack_array(n);
    return *this;
  }
  Writer& i(std::int64_t v) {
    pk.pack_int64(v);
    return *this;
  }
  Writer& d(double v) {
    pk.pack_double(v);
    return *this;
  }
  Writer& f(float v) {
    pk.pack_float(v);
    return *this;
  }
  Writer& bin(const void* data, std::size_t n) {
    pk.pack_bin(static_cast<std::uint32_t>(n));
    pk.pack_bin_body(static_cast<const char*>(data), static_cast<std::uint32_t>(n));
    return *this;
  }
  Writer& pose(double x, double y, double h) { return array(3).d(x).d(y).d(h); }
  Bytes bytes() const {
    const auto* p = reinterpret_cast<const std::uint8_t*>(buffer.data());
    return Bytes(p, p + buffer.size());
  }
};

// A reply for `id` whose results are written by `results` (n of them).
Bytes reply_with(std::uint64_t id, std::uint32_t n, const std::function<void(Writer&)>& results) {
  Writer w;
  w.map(3).str("type").str("reply").str("id").i(static_cast<std::int64_t>(id));
  w.str("results").array(n);
  results(w);
  return w.bytes();
}

// One result `{"poses": [...], "interval_s": 0.5}` with n straight poses.
void good_result(Writer& w, int n = 8) {
  w.map(2).str("poses").array(static_cast<std::uint32_t>(n));
  for (int k = 0; k < n; ++k) w.pose(1.0 + k, 0.0, 0.0);
  w.str("interval_s").d(0.5);
}

const std::vector<std::string> kOneToken = {"scene_a"};

// The error of the single result of a one-observation reply.
std::string single_result_error(const Bytes& payload) {
  const Reply reply = decode_reply(payload, 7, kOneToken);
  EXPECT_EQ(reply.results.size(), 1u);
  if (reply.results.empty()) return "";
  EXPECT_FALSE(reply.results[0].plan.has_value());
  return reply.results[0].error;
}

std::string single_result_error(const std::function<void(Writer&)>& result) {
  return single_result_error(reply_with(7, 1, result));
}

template <typename Fn>
std::string protocol_error(Fn&& fn) {
  try {
    fn();
  } catch (const ProtocolError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no ProtocolError";
  return "";
}

// ---------------------------------------------------------------------------------------------
// A full observation

sensors::CameraCalibration calibration(const std::string& name, int w, int h, double offset) {
  sensors::CameraCalibration c;
  c.name = name;
  c.width_px = w;
  c.height_px = h;
  c.intrinsics = {1545.0 + offset, 0.0, 960.0, 0.0, 1545.0, 560.0, 0.0, 0.0, 1.0};
  c.distortion = {-0.356, 0.173, -0.00045, 0.00012, -0.047 + offset};
  c.rotation_cam_to_ego = {0.0, 0.0, 1.0, -1.0, 0.0, 0.0, 0.0, -1.0, 0.0};
  c.translation_cam_to_ego_m = {1.64 + offset, 0.01, 1.51};
  return c;
}

std::vector<std::uint8_t> pattern(std::size_t n, std::uint32_t seed) {
  std::vector<std::uint8_t> v(n);
  std::uint32_t x = seed;
  for (auto& b : v) {
    x = x * 1664525u + 1013904223u;
    b = static_cast<std::uint8_t>(x >> 24);
  }
  return v;
}

struct Fixture {
  std::vector<sensors::CameraCalibration> rig;
  Observation obs;
};

Fixture full_observation() {
  Fixture f;
  f.rig.push_back(calibration("cam_f0", 1920, 1080, 0.0));
  f.rig.push_back(calibration("cam_l1", 64, 32, 0.25));
  Observation& o = f.obs;
  o.scene_token = "a1b2c3d4e5f60718";
  o.timestamp_us = 1625000000123456;
  for (int i = 0; i < 4; ++i) {
    EgoStatus& e = o.ego_history[static_cast<std::size_t>(i)];
    e.pose = {-7.5 + 2.5 * i, 0.125 * i, -0.01 * i};
    e.vx = 5.0 + i;
    e.vy = -0.1 * i;
    e.ax = 0.3;
    e.ay = -0.05 * i;
  }
  o.ego_history[3].pose = {0.0, 0.0, 0.0};
  o.driving_command = {0.f, 1.f, 0.f, 0.f};

  sensors::RenderedCamera f0;
  f0.camera = 0;
  f0.frame = 3;
  f0.calibration = &f.rig[0];
  f0.image.width = 1920;
  f0.image.height = 1080;
  f0.image.rgb = pattern(1920u * 1080u * 3u, 1);
  sensors::RenderedCamera l1;
  l1.camera = 2;
  l1.frame = 3;
  l1.calibration = &f.rig[1];
  l1.image.width = 64;
  l1.image.height = 32;
  l1.image.rgb = pattern(64u * 32u * 3u, 2);
  sensors::RenderedCamera f0_old = f0;
  f0_old.frame = 1;
  f0_old.image.rgb = pattern(1920u * 1080u * 3u, 3);
  o.sensors.cameras = {f0_old, f0, l1};

  sensors::RenderedLidar lidar;
  lidar.frame = 3;
  lidar.cloud.num_points = 1000;
  lidar.cloud.data.resize(6000);
  for (std::size_t k = 0; k < lidar.cloud.data.size(); ++k) {
    lidar.cloud.data[k] = static_cast<float>(k) * 0.37f - 100.f;
  }
  o.sensors.lidars = {lidar};

  o.sensors.bev_semantic = pattern(128u * 256u, 4);
  for (auto& b : *o.sensors.bev_semantic) b %= 7;
  sensors::AgentTargets agents;
  for (int k = 0; k < 3; ++k) {
    agents.states[static_cast<std::size_t>(k)] = {1.5f * k, -2.f * k, 0.1f * k, 4.5f, 1.9f};
    agents.labels[static_cast<std::size_t>(k)] = 1;
  }
  agents.count = 3;
  o.sensors.agents = agents;
  o.sensors.transfuser_camera = pattern(256u * 1024u * 3u, 5);
  o.sensors.lidar_histogram.emplace(256u * 256u);
  for (std::size_t k = 0; k < o.sensors.lidar_histogram->size(); ++k) {
    (*o.sensors.lidar_histogram)[k] = static_cast<float>(k % 6) / 5.f;
  }

  o.objects = {{"veh_1", 0, 12.0, -3.5, 0.02, 4.8, 2.0, 8.0, 0.1},
               {"ped_2", 1, 6.0, 4.0, 1.57, 0.6, 0.6, 0.0, 1.2}};
  PrivilegedMap map;
  map.centerline_xy = {0.0, 0.0, 1.0, 0.01, 2.0, 0.03};
  map.centerline_speed_limit_mps = {13.4, 13.4, 0.0};
  map.red_light_stop_xy = {25.0, 0.5};
  map.in_drivable_area = [](double, double) { return true; };
  o.map = map;
  return f;
}

void expect_same_calibration(const sensors::CameraCalibration& a,
                             const sensors::CameraCalibration& b) {
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.width_px, b.width_px);
  EXPECT_EQ(a.height_px, b.height_px);
  EXPECT_EQ(a.intrinsics, b.intrinsics);
  EXPECT_EQ(a.distortion, b.distortion);
  EXPECT_EQ(a.rotation_cam_to_ego, b.rotation_cam_to_ego);
  EXPECT_EQ(a.translation_cam_to_ego_m, b.translation_cam_to_ego_m);
}

void expect_same_observation(const Observation& a, const Observation& b, bool privileged) {
  EXPECT_EQ(a.scene_token, b.scene_token);
  EXPECT_EQ(a.timestamp_us, b.timestamp_us);
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(a.ego_history[i].pose.x, b.ego_history[i].pose.x) << i;
    EXPECT_EQ(a.ego_history[i].pose.y, b.ego_history[i].pose.y) << i;
    EXPECT_EQ(a.ego_history[i].pose.heading, b.ego_history[i].pose.heading) << i;
    EXPECT_EQ(a.ego_history[i].vx, b.ego_history[i].vx) << i;
    EXPECT_EQ(a.ego_history[i].vy, b.ego_history[i].vy) << i;
    EXPECT_EQ(a.ego_history[i].ax, b.ego_history[i].ax) << i;
    EXPECT_EQ(a.ego_history[i].ay, b.ego_history[i].ay) << i;
  }
  EXPECT_EQ(a.driving_command, b.driving_command);
  ASSERT_EQ(a.sensors.cameras.size(), b.sensors.cameras.size());
  for (std::size_t i = 0; i < a.sensors.cameras.size(); ++i) {
    const auto& ca = a.sensors.cameras[i];
    const auto& cb = b.sensors.cameras[i];
    EXPECT_EQ(ca.camera, cb.camera) << i;
    EXPECT_EQ(ca.frame, cb.frame) << i;
    EXPECT_EQ(ca.image.width, cb.image.width) << i;
    EXPECT_EQ(ca.image.height, cb.image.height) << i;
    EXPECT_TRUE(ca.image.rgb == cb.image.rgb) << i;
    ASSERT_NE(cb.calibration, nullptr);
    expect_same_calibration(*ca.calibration, *cb.calibration);
  }
  ASSERT_EQ(a.sensors.lidars.size(), b.sensors.lidars.size());
  for (std::size_t i = 0; i < a.sensors.lidars.size(); ++i) {
    EXPECT_EQ(a.sensors.lidars[i].frame, b.sensors.lidars[i].frame);
    EXPECT_EQ(a.sensors.lidars[i].cloud.num_points, b.sensors.lidars[i].cloud.num_points);
    EXPECT_TRUE(a.sensors.lidars[i].cloud.data == b.sensors.lidars[i].cloud.data);
  }
  EXPECT_EQ(a.sensors.bev_semantic, b.sensors.bev_semantic);
  ASSERT_EQ(a.sensors.agents.has_value(), b.sensors.agents.has_value());
  if (a.sensors.agents) {
    EXPECT_EQ(a.sensors.agents->states, b.sensors.agents->states);
    EXPECT_EQ(a.sensors.agents->labels, b.sensors.agents->labels);
    EXPECT_EQ(a.sensors.agents->count, b.sensors.agents->count);
  }
  EXPECT_EQ(a.sensors.transfuser_camera, b.sensors.transfuser_camera);
  EXPECT_EQ(a.sensors.lidar_histogram, b.sensors.lidar_histogram);
  if (!privileged) return;
  ASSERT_EQ(a.objects.size(), b.objects.size());
  for (std::size_t i = 0; i < a.objects.size(); ++i) {
    const ObjectBox& x = a.objects[i];
    const ObjectBox& y = b.objects[i];
    EXPECT_EQ(x.token, y.token);
    EXPECT_EQ(x.type, y.type);
    EXPECT_EQ(x.x, y.x);
    EXPECT_EQ(x.y, y.y);
    EXPECT_EQ(x.heading, y.heading);
    EXPECT_EQ(x.length, y.length);
    EXPECT_EQ(x.width, y.width);
    EXPECT_EQ(x.vx, y.vx);
    EXPECT_EQ(x.vy, y.vy);
  }
  ASSERT_EQ(a.map.has_value(), b.map.has_value());
  if (a.map) {
    EXPECT_EQ(a.map->centerline_xy, b.map->centerline_xy);
    EXPECT_EQ(a.map->centerline_speed_limit_mps, b.map->centerline_speed_limit_mps);
    EXPECT_EQ(a.map->red_light_stop_xy, b.map->red_light_stop_xy);
  }
}

constexpr std::uint32_t kPrivileged = S2SIM_INPUT_PRIVILEGED_OBJECTS | S2SIM_INPUT_PRIVILEGED_MAP;

// ---------------------------------------------------------------------------------------------
// Round trips

TEST(RemoteProtocol, PlanRoundTripsEveryField) {
  const Fixture a = full_observation();
  Fixture b = full_observation();
  b.obs.scene_token = "second";
  b.obs.timestamp_us = -5;
  b.obs.sensors.cameras.clear();
  b.obs.sensors.agents.reset();
  b.obs.objects.clear();
  const Observation* batch[] = {&a.obs, &b.obs};
  const Bytes payload = encode_plan(42, batch, kPrivileged);
  // Every binary array is in the message once, plus a little msgpack around them: two
  // 1920x1080 images and a 64x32 one, then per observation the transfuser camera, the LiDAR
  // histogram, the BEV target, the agent targets, the point cloud and the map.
  const std::size_t binary = 2u * 1920u * 1080u * 3u + 64u * 32u * 3u +
                             2u * (786432u + 262144u + 32768u + 630u + 24000u + 88u);
  EXPECT_GT(payload.size(), binary);
  EXPECT_LT(payload.size(), binary + 4096u);
  EXPECT_EQ(message_type(payload), "plan");

  const PlanRequest request = decode_plan(payload);
  EXPECT_EQ(request.id, 42u);
  ASSERT_EQ(request.observations.size(), 2u);
  expect_same_observation(a.obs, request.observations[0], true);
  expect_same_observation(b.obs, request.observations[1], true);
  // The same calibration at frames 1 and 3 is stored once; pointers go into the request.
  EXPECT_EQ(request.calibrations.size(), 2u);
  EXPECT_EQ(request.observations[0].sensors.cameras[0].calibration,
            request.observations[0].sensors.cameras[1].calibration);
  EXPECT_EQ(request.observations[0].sensors.cameras[2].calibration, &request.calibrations[1]);
  EXPECT_EQ(request.observations[0].sensors.cameras[2].camera, 2);
  EXPECT_EQ(request.observations[0].sensors.cameras[0].frame, 1);
  // The drivable-area query does not cross the wire.
  ASSERT_TRUE(request.observations[0].map.has_value());
  EXPECT_FALSE(request.observations[0].map->in_drivable_area);
}

TEST(RemoteProtocol, PlanOmitsPrivilegedPartsWithoutTheirBits) {
  const Fixture f = full_observation();
  const Observation* batch[] = {&f.obs};
  const PlanRequest none = decode_plan(encode_plan(1, batch, 0));
  EXPECT_TRUE(none.observations[0].objects.empty());
  EXPECT_FALSE(none.observations[0].map.has_value());
  expect_same_observation(f.obs, none.observations[0], false);

  const PlanRequest objects = decode_plan(encode_plan(2, batch, S2SIM_INPUT_PRIVILEGED_OBJECTS));
  EXPECT_EQ(objects.observations[0].objects.size(), 2u);
  EXPECT_FALSE(objects.observations[0].map.has_value());

  const PlanRequest map = decode_plan(encode_plan(3, batch, S2SIM_INPUT_PRIVILEGED_MAP));
  EXPECT_TRUE(map.observations[0].objects.empty());
  ASSERT_TRUE(map.observations[0].map.has_value());
  EXPECT_EQ(map.observations[0].map->red_light_stop_xy, (std::vector<double>{25.0, 0.5}));
}

TEST(RemoteProtocol, PlanMessageLayoutFollowsTheSpec) {
  const Fixture f = full_observation();
  const Observation* batch[] = {&f.obs};
  const Bytes payload = encode_plan(9, batch, kPrivileged);
  const msgpack::object_handle h =
      msgpack::unpack(reinterpret_cast<const char*>(payload.data()), payload.size());
  const auto m = h.get().as<std::map<std::string, msgpack::object>>();
  EXPECT_EQ(m.at("type").as<std::string>(), "plan");
  EXPECT_EQ(m.at("id").as<int>(), 9);
  const auto obs = m.at("observations").as<std::vector<std::map<std::string, msgpack::object>>>();
  ASSERT_EQ(obs.size(), 1u);
  const auto& o = obs[0];
  EXPECT_EQ(o.at("token").as<std::string>(), "a1b2c3d4e5f60718");
  EXPECT_EQ(o.at("timestamp_us").as<std::int64_t>(), 1625000000123456);
  const auto cams = o.at("cameras").as<std::vector<std::map<std::string, msgpack::object>>>();
  ASSERT_EQ(cams.size(), 3u);
  EXPECT_EQ(cams[1].at("name").as<std::string>(), "cam_f0");
  EXPECT_EQ(cams[2].at("name").as<std::string>(), "cam_l1");
  EXPECT_EQ(cams[1].at("rgb").type, msgpack::type::BIN);
  EXPECT_EQ(cams[1].at("rgb").via.bin.size, 1920u * 1080u * 3u);
  const auto c2e = cams[1].at("camera_to_ego").as<std::vector<double>>();
  ASSERT_EQ(c2e.size(), 16u);
  EXPECT_DOUBLE_EQ(c2e[3], 1.64);
  EXPECT_DOUBLE_EQ(c2e[15], 1.0);
  EXPECT_EQ(cams[1].at("intrinsics").as<std::vector<double>>()[2], 960.0);
  const auto targets = o.at("targets").as<std::map<std::string, msgpack::object>>();
  EXPECT_EQ(targets.size(), 6u);
  EXPECT_EQ(targets.at("agent_states").via.bin.size, 30u * 5u * 4u);
  EXPECT_EQ(targets.at("agent_labels").via.bin.size, 30u);
  EXPECT_EQ(targets.at("num_agents").as<int>(), 3);
  float second_x = 0.f;
  std::memcpy(&second_x, targets.at("agent_states").via.bin.ptr + 5 * 4, 4);
  EXPECT_EQ(second_x, 1.5f);
  const auto lidars = o.at("lidars").as<std::vector<std::map<std::string, msgpack::object>>>();
  EXPECT_EQ(lidars[0].at("num_points").as<int>(), 1000);
  EXPECT_EQ(lidars[0].at("points").via.bin.size, 6000u * 4u);
  const auto map = o.at("map").as<std::map<std::string, msgpack::object>>();
  EXPECT_EQ(map.at("centerline_xy").via.bin.size, 6u * 8u);
  const auto objects = o.at("objects").as<std::vector<std::map<std::string, msgpack::object>>>();
  EXPECT_EQ(objects[1].at("type").as<int>(), 1);
  EXPECT_EQ(objects[1].at("vy").as<double>(), 1.2);
  const auto history =
      o.at("ego_history").as<std::vector<std::map<std::string, msgpack::object>>>();
  ASSERT_EQ(history.size(), 4u);
  EXPECT_EQ(history[0].at("pose").as<std::vector<double>>(),
            (std::vector<double>{-7.5, 0.0, -0.0}));
  EXPECT_EQ(o.at("driving_command").as<std::vector<double>>(),
            (std::vector<double>{0.0, 1.0, 0.0, 0.0}));
}

TEST(RemoteProtocol, EncodePlanRefusesInconsistentObservations) {
  Fixture f = full_observation();
  const Observation* batch[] = {&f.obs};
  f.obs.sensors.cameras[0].calibration = nullptr;
  EXPECT_THROW(encode_plan(1, batch, 0), std::invalid_argument);
  f = full_observation();
  f.obs.sensors.cameras[1].image.rgb.pop_back();
  EXPECT_THROW(encode_plan(1, batch, 0), std::invalid_argument);
  f = full_observation();
  f.obs.sensors.lidars[0].cloud.num_points = 999;
  EXPECT_THROW(encode_plan(1, batch, 0), std::invalid_argument);
  f = full_observation();
  f.obs.sensors.bev_semantic->resize(10);
  EXPECT_THROW(encode_plan(1, batch, 0), std::invalid_argument);
  f = full_observation();
  f.obs.sensors.cameras[0].camera = 8;
  EXPECT_THROW(encode_plan(1, batch, 0), std::invalid_argument);
}

TEST(RemoteProtocol, ClientHelloRoundTrips) {
  ClientHello hello;
  hello.client = "s2sim 0.6.0";
  hello.config = {{"checkpoint", "/models/tf.pt"}, {"device", "cuda:0"}};
  const Bytes payload = encode_client_hello(hello);
  EXPECT_EQ(message_type(payload), "hello");
  const ClientHello back = decode_client_hello(payload);
  EXPECT_EQ(back.protocol, 1);
  EXPECT_EQ(back.client, "s2sim 0.6.0");
  EXPECT_EQ(back.config, hello.config);
}

ServerHello full_server_hello() {
  ServerHello hello;
  hello.policy = "transfuser";
  hello.sensors.camera_frames[0] = 0b1000;
  hello.sensors.camera_frames[1] = 0b1001;
  hello.sensors.camera_frames[7] = 0b1111;
  hello.sensors.lidar_frames = 0b1100;
  hello.sensors.bev_semantic = true;
  hello.sensors.agents = true;
  hello.sensors.transfuser_camera = true;
  hello.sensors.lidar_histogram = true;
  hello.inputs = kPrivileged;
  hello.max_batch = 32;
  hello.sampling = {10, 0.25};
  hello.checkpoint_path = "/models/tf.pt";
  hello.checkpoint_sha256 = std::string(64, 'a');
  return hello;
}

TEST(RemoteProtocol, ServerHelloRoundTrips) {
  const ServerHello hello = full_server_hello();
  const ServerHello back = decode_server_hello(encode_server_hello(hello));
  EXPECT_EQ(back.protocol, 1);
  EXPECT_EQ(back.policy, "transfuser");
  EXPECT_EQ(back.sensors, hello.sensors);
  EXPECT_EQ(back.inputs, kPrivileged);
  EXPECT_EQ(back.max_batch, 32);
  EXPECT_EQ(back.sampling.num_poses, 10);
  EXPECT_EQ(back.sampling.interval_s, 0.25);
  EXPECT_EQ(back.checkpoint_path, "/models/tf.pt");
  EXPECT_EQ(back.checkpoint_sha256, std::string(64, 'a'));

  ServerHello plain;
  plain.policy = "cv";
  const ServerHello p = decode_server_hello(encode_server_hello(plain));
  EXPECT_TRUE(p.sensors.empty());
  EXPECT_EQ(p.inputs, 0u);
  EXPECT_EQ(p.max_batch, 1);
  EXPECT_EQ(p.checkpoint_path, "");
  EXPECT_EQ(p.checkpoint_sha256, "");
}

TEST(RemoteProtocol, ReplyRoundTripsWithAuxAndErrors) {
  Reply reply;
  reply.id = 12;
  PlanResult ok;
  ok.plan = Plan{{{1.0, 0.1, 0.01}, {2.0, 0.2, 0.02}}, 0.5};
  ok.aux.bev_semantic = pattern(128u * 256u, 9);
  ok.aux.boxes = {{1, 2, 0.3, 4.5, 1.9}, {-3, 4, -0.1, 0.6, 0.6}};
  PlanResult bad;
  bad.error = "model output NaN";
  PlanResult plain;
  plain.plan = Plan{{{3.0, 0.0, 0.0}}, 0.1};
  reply.results = {ok, bad, plain};
  const std::vector<std::string> tokens = {"s1", "s2", "s3"};
  const Bytes payload = encode_reply(reply);
  EXPECT_EQ(message_type(payload), "reply");
  const Reply back = decode_reply(payload, 12, tokens);
  EXPECT_EQ(back.id, 12u);
  ASSERT_EQ(back.results.size(), 3u);
  ASSERT_TRUE(back.results[0].plan.has_value());
  ASSERT_EQ(back.results[0].plan->poses.size(), 2u);
  EXPECT_EQ(back.results[0].plan->poses[1].x, 2.0);
  EXPECT_EQ(back.results[0].plan->poses[1].y, 0.2);
  EXPECT_EQ(back.results[0].plan->poses[1].heading, 0.02);
  EXPECT_EQ(back.results[0].plan->interval_s, 0.5);
  EXPECT_EQ(back.results[0].aux.bev_semantic, ok.aux.bev_semantic);
  EXPECT_EQ(back.results[0].aux.boxes, ok.aux.boxes);
  EXPECT_EQ(back.results[0].error, "");
  EXPECT_FALSE(back.results[1].plan.has_value());
  EXPECT_EQ(back.results[1].error, "model output NaN");
  ASSERT_TRUE(back.results[2].plan.has_value());
  EXPECT_EQ(back.results[2].plan->interval_s, 0.1);
  EXPECT_TRUE(back.results[2].aux.bev_semantic.empty());
  EXPECT_TRUE(back.results[2].aux.boxes.empty());
}

TEST(RemoteProtocol, ErrorShutdownAndBye) {
  EXPECT_EQ(message_type(encode_shutdown()), "shutdown");
  EXPECT_EQ(message_type(encode_bye()), "bye");
  EXPECT_NO_THROW(decode_bye(encode_bye()));
  EXPECT_EQ(protocol_error([] { decode_bye(encode_shutdown()); }),
            "bye.type: 'shutdown', expected 'bye'");
  EXPECT_EQ(message_type(encode_error("boom", 3)), "error");

  // An error for the request in flight fails each of its observations with the message.
  const std::vector<std::string> tokens = {"s1", "s2"};
  const Reply r = decode_reply(encode_error("CUDA out of memory", 3), 3, tokens);
  ASSERT_EQ(r.results.size(), 2u);
  for (const PlanResult& x : r.results) {
    EXPECT_FALSE(x.plan.has_value());
    EXPECT_EQ(x.error, "CUDA out of memory");
  }
  EXPECT_EQ(protocol_error([&] { decode_reply(encode_error("late", 2), 3, tokens); }),
            "server error for request 2 while waiting for reply 3: late");
  EXPECT_EQ(protocol_error([&] { decode_reply(encode_error("gone"), 3, tokens); }),
            "server error without a request id while waiting for reply 3: gone");

  // A refused hello.
  try {
    decode_server_hello(encode_error("unknown config key 'chekpoint'"));
    FAIL() << "no ServerRefused";
  } catch (const ServerRefused& e) {
    EXPECT_STREQ(e.what(), "unknown config key 'chekpoint'");
    EXPECT_FALSE(e.id.has_value());
  }
}

// ---------------------------------------------------------------------------------------------
// Malformed messages

TEST(RemoteProtocol, GarbageTruncatedAndNonMapMessages) {
  const Bytes garbage = {0xc1, 0x00, 0x13};  // 0xc1 is never used in msgpack
  EXPECT_EQ(protocol_error([&] { decode_reply(garbage, 1, kOneToken); }),
            "reply: not a msgpack map (invalid msgpack at byte 0)");
  Bytes truncated = reply_with(7, 1, [](Writer& w) { good_result(w); });
  truncated.resize(truncated.size() - 5);
  EXPECT_EQ(protocol_error([&] { decode_reply(truncated, 7, kOneToken); }),
            "reply: not a msgpack map (truncated msgpack)");
  Writer list;
  list.array(2).i(1).i(2);
  EXPECT_EQ(protocol_error([&] { decode_reply(list.bytes(), 7, kOneToken); }),
            "reply: not a msgpack map");
  Bytes trailing = encode_bye();
  trailing.push_back(0x01);
  EXPECT_EQ(protocol_error([&] { decode_bye(trailing); }),
            "bye: 1 trailing bytes after the msgpack map");
  EXPECT_EQ(protocol_error([&] { message_type({}); }), "message: empty message");
  Writer no_type;
  no_type.map(1).str("id").i(1);
  EXPECT_EQ(protocol_error([&] { message_type(no_type.bytes()); }), "message.type: missing");
  Writer int_type;
  int_type.map(1).str("type").i(5);
  EXPECT_EQ(protocol_error([&] { decode_reply(int_type.bytes(), 7, kOneToken); }),
            "reply.type: an int, expected a str");
  EXPECT_EQ(protocol_error([&] { decode_reply(encode_bye(), 7, kOneToken); }),
            "reply.type: 'bye', expected 'reply'");
}

TEST(RemoteProtocol, HostileSizesAreRefusedBeforeAllocating) {
  // A list that claims 4 billion entries in a 5-byte header.
  Bytes huge_list = {0x81, 0xa4, 't', 'y', 'p', 'e', 0xdd, 0xff, 0xff, 0xff, 0xff};
  const std::string e = protocol_error([&] { decode_reply(huge_list, 1, kOneToken); });
  EXPECT_NE(e.find("a list of 4294967295 entries exceeds"), std::string::npos) << e;
  // Deep nesting.
  Bytes deep(100, 0x91);  // [[[[...
  deep.push_back(0x01);
  const std::string d = protocol_error([&] { decode_reply(deep, 1, kOneToken); });
  EXPECT_NE(d.find("nested deeper than"), std::string::npos) << d;
  // A bin claiming more bytes than the frame holds is truncated msgpack, and one larger than a
  // reply may hold is refused.
  const Bytes short_bin = {0x81, 0xa4, 't', 'y', 'p', 'e', 0xc6, 0x7f, 0xff, 0xff, 0xff};
  EXPECT_EQ(protocol_error([&] { decode_reply(short_bin, 1, kOneToken); }),
            "reply: not a msgpack map (truncated msgpack)");
  Writer big;
  const std::vector<char> blob((std::size_t{16} << 20) + 1, 'x');
  big.map(1).str("type").bin(blob.data(), blob.size());
  EXPECT_EQ(protocol_error([&] { decode_reply(big.bytes(), 1, kOneToken); }),
            "reply: not a msgpack map (a binary array of 16777217 bytes)");
  Writer long_str;
  const std::string text((std::size_t{1} << 20) + 1, 'x');
  long_str.map(1).str("type").str(text);
  EXPECT_EQ(protocol_error([&] { decode_reply(long_str.bytes(), 1, kOneToken); }),
            "reply: not a msgpack map (a string of 1048577 bytes)");
}

TEST(RemoteProtocol, WrongIdOrResultCountFailsTheWholeReply) {
  const Bytes wrong_id = reply_with(8, 1, [](Writer& w) { good_result(w); });
  EXPECT_EQ(protocol_error([&] { decode_reply(wrong_id, 7, kOneToken); }),
            "reply.id: 8, expected 7");
  const Bytes two = reply_with(7, 2, [](Writer& w) {
    good_result(w);
    good_result(w);
  });
  EXPECT_EQ(protocol_error([&] { decode_reply(two, 7, kOneToken); }),
            "reply.results: 2 results for 1 observations");
  Writer no_results;
  no_results.map(2).str("type").str("reply").str("id").i(7);
  EXPECT_EQ(protocol_error([&] { decode_reply(no_results.bytes(), 7, kOneToken); }),
            "reply.results: missing");
  Writer str_id;
  str_id.map(3).str("type").str("reply").str("id").str("7").str("results").array(0);
  EXPECT_EQ(protocol_error([&] { decode_reply(str_id.bytes(), 7, kOneToken); }),
            "reply.id: a str, expected an int");
}

TEST(RemoteProtocol, EachMalformedResultCostsOnlyItsScene) {
  const std::vector<std::string> tokens = {"good", "bad"};
  const Bytes payload = reply_with(7, 2, [](Writer& w) {
    good_result(w);
    w.map(1).str("interval_s").d(0.5);
  });
  const Reply r = decode_reply(payload, 7, tokens);
  ASSERT_EQ(r.results.size(), 2u);
  ASSERT_TRUE(r.results[0].plan.has_value());
  EXPECT_EQ(r.results[0].plan->poses.size(), 8u);
  EXPECT_EQ(r.results[0].plan->poses[7].x, 8.0);
  EXPECT_FALSE(r.results[1].plan.has_value());
  EXPECT_EQ(r.results[1].error, "reply for scene bad: results[1].poses: missing");
}

TEST(RemoteProtocol, MalformedResultMessagesNameTheField) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(single_result_error([](Writer& w) { w.i(3); }),
            "reply for scene scene_a: results[0]: an int, expected a map");
  EXPECT_EQ(single_result_error(
                [](Writer& w) { w.map(2).str("poses").str("x").str("interval_s").d(0.5); }),
            "reply for scene scene_a: results[0].poses: a str, expected a list of [x, y, heading]");
  EXPECT_EQ(single_result_error([&](Writer& w) {
              w.map(2).str("poses").array(2).pose(1, 0, 0).pose(2, nan, 0);
              w.str("interval_s").d(0.5);
            }),
            "reply for scene scene_a: results[0].poses[1]: non-finite y");
  EXPECT_EQ(single_result_error([&](Writer& w) {
              w.map(2).str("poses").array(1).pose(1, 0, -inf).str("interval_s").d(0.5);
            }),
            "reply for scene scene_a: results[0].poses[0]: non-finite heading");
  EXPECT_EQ(single_result_error([](Writer& w) { good_result(w, 81); }),
            "reply for scene scene_a: results[0].poses: 81 poses, expected 1..80");
  EXPECT_EQ(single_result_error([](Writer& w) { good_result(w, 0); }),
            "reply for scene scene_a: results[0].poses: 0 poses, expected 1..80");
  EXPECT_EQ(single_result_error([](Writer& w) {
              w.map(2).str("poses").array(2).pose(1, 0, 0).array(2).d(2).d(0);
              w.str("interval_s").d(0.5);
            }),
            "reply for scene scene_a: results[0].poses[1]: not 3 numbers");
  EXPECT_EQ(single_result_error([](Writer& w) {
              w.map(2).str("poses").array(1).array(3).d(1).str("0").d(0);
              w.str("interval_s").d(0.5);
            }),
            "reply for scene scene_a: results[0].poses[0]: not 3 numbers");
  EXPECT_EQ(single_result_error([](Writer& w) { w.map(1).str("poses").array(1).pose(1, 0, 0); }),
            "reply for scene scene_a: results[0].interval_s: missing");
  EXPECT_EQ(single_result_error([](Writer& w) {
              w.map(2).str("poses").array(1).pose(1, 0, 0).str("interval_s").d(0.0);
            }),
            "reply for scene scene_a: results[0].interval_s: must be a finite number > 0, got 0");
  EXPECT_EQ(single_result_error([](Writer& w) {
              w.map(2).str("poses").array(1).pose(1, 0, 0).str("interval_s").i(-1);
            }),
            "reply for scene scene_a: results[0].interval_s: must be a finite number > 0, got -1");
  EXPECT_EQ(single_result_error([&](Writer& w) {
              w.map(2).str("poses").array(1).pose(1, 0, 0).str("interval_s").d(inf);
            }),
            "reply for scene scene_a: results[0].interval_s: must be a finite number > 0, got inf");
  EXPECT_EQ(single_result_error([](Writer& w) {
              w.map(2).str("poses").array(1).pose(1, 0, 0).str("interval_s").str("0.5");
            }),
            "reply for scene scene_a: results[0].interval_s: a str, expected a number");
  EXPECT_EQ(single_result_error([](Writer& w) { w.map(1).str("error").i(3); }),
            "reply for scene scene_a: results[0].error: an int, expected a str");
}

TEST(RemoteProtocol, MalformedAuxIsThatResultsError) {
  const std::string bev(128 * 256, '\x01');
  EXPECT_EQ(single_result_error([&](Writer& w) {
              w.map(3).str("poses").array(1).pose(1, 0, 0).str("interval_s").d(0.5);
              w.str("aux").map(1).str("bev_semantic").str(bev);
            }),
            "reply for scene scene_a: results[0].aux.bev_semantic: a str, expected a bin");
  EXPECT_EQ(single_result_error([&](Writer& w) {
              w.map(3).str("poses").array(1).pose(1, 0, 0).str("interval_s").d(0.5);
              w.str("aux").map(1).str("bev_semantic").bin(bev.data(), 128 * 255);
            }),
            "reply for scene scene_a: results[0].aux.bev_semantic: 32640 bytes, expected 32768");
  EXPECT_EQ(single_result_error([&](Writer& w) {
              w.map(3).str("poses").array(1).pose(1, 0, 0).str("interval_s").d(0.5);
              w.str("aux").map(1).str("boxes").array(1).array(4).d(1).d(2).d(3).d(4);
            }),
            "reply for scene scene_a: results[0].aux.boxes[0]: 4 numbers, expected 5");
  EXPECT_EQ(single_result_error([&](Writer& w) {
              w.map(3).str("poses").array(1).pose(1, 0, 0).str("interval_s").d(0.5);
              w.str("aux").i(1);
            }),
            "reply for scene scene_a: results[0].aux: an int, expected a map");
}

TEST(RemoteProtocol, NumbersOfEveryMsgpackKindAreAccepted) {
  const Bytes payload = reply_with(7, 1, [](Writer& w) {
    w.map(2).str("poses").array(2);
    w.array(3).i(3).i(-2).f(0.25f);
    w.array(3).d(1.5).pk.pack_uint8(200);
    w.pk.pack_int8(-1);
    w.str("interval_s").f(0.5f);
  });
  const Reply r = decode_reply(payload, 7, kOneToken);
  ASSERT_TRUE(r.results[0].plan.has_value());
  const auto& p = r.results[0].plan->poses;
  EXPECT_EQ(p[0].x, 3.0);
  EXPECT_EQ(p[0].y, -2.0);
  EXPECT_EQ(p[0].heading, 0.25);
  EXPECT_EQ(p[1].x, 1.5);
  EXPECT_EQ(p[1].y, 200.0);
  EXPECT_EQ(p[1].heading, -1.0);
  EXPECT_EQ(r.results[0].plan->interval_s, 0.5);
}

TEST(RemoteProtocol, ServerHelloValidation) {
  const auto hello = [](const std::function<void(Writer&)>& extra, int protocol = 1,
                        std::uint32_t n_extra = 1) {
    Writer w;
    w.map(6 + n_extra);
    w.str("type").str("hello").str("protocol").i(protocol).str("policy").str("p");
    w.str("sensors").map(0);
    w.str("inputs").array(0).str("max_batch").i(4);
    extra(w);
    return w.bytes();
  };
  const auto sampling = [](Writer& w) {
    w.str("sampling").map(2).str("num_poses").i(8).str("interval_s").d(0.5);
  };
  EXPECT_EQ(decode_server_hello(hello(sampling)).max_batch, 4);
  EXPECT_EQ(protocol_error([&] { decode_server_hello(hello(sampling, 2)); }),
            "server speaks protocol 2; s2sim speaks 1");
  EXPECT_EQ(protocol_error([&] { decode_server_hello(hello([](Writer&) {}, 1, 0)); }),
            "hello.sampling: missing");
  EXPECT_EQ(protocol_error([&] {
              decode_server_hello(hello([](Writer& w) {
                w.str("sampling").map(2).str("num_poses").i(81).str("interval_s").d(0.5);
              }));
            }),
            "hello.sampling.num_poses: 81 is out of range 1..80");
  EXPECT_EQ(protocol_error([&] {
              decode_server_hello(hello([](Writer& w) {
                w.str("sampling").map(2).str("num_poses").i(8).str("interval_s").d(-0.5);
              }));
            }),
            "hello.sampling.interval_s: must be a finite number > 0, got -0.5");

  const auto with_sensors = [&](const std::function<void(Writer&)>& sensors) {
    Writer w;
    w.map(7).str("type").str("hello").str("protocol").i(1).str("policy").str("p");
    w.str("sensors");
    sensors(w);
    w.str("inputs").array(0).str("max_batch").i(4);
    sampling(w);
    return w.bytes();
  };
  const ServerHello ok = decode_server_hello(with_sensors([](Writer& w) {
    w.map(3).str("cameras").map(2).str("cam_f0").array(1).i(3).str("cam_b0").array(2).i(0).i(3);
    w.str("lidar").array(1).i(3).str("targets").array(1).str("agents");
  }));
  EXPECT_EQ(ok.sensors.camera_frames[0], 0b1000);
  EXPECT_EQ(ok.sensors.camera_frames[7], 0b1001);
  EXPECT_EQ(ok.sensors.lidar_frames, 0b1000);
  EXPECT_TRUE(ok.sensors.agents);
  EXPECT_FALSE(ok.sensors.bev_semantic);
  EXPECT_EQ(protocol_error([&] {
              decode_server_hello(with_sensors([](Writer& w) {
                w.map(1).str("cameras").map(1).str("cam_front").array(1).i(3);
              }));
            }),
            "hello.sensors.cameras: unknown camera 'cam_front'");
  EXPECT_EQ(protocol_error([&] {
              decode_server_hello(with_sensors(
                  [](Writer& w) { w.map(1).str("cameras").map(1).str("cam_f0").array(1).i(4); }));
            }),
            "hello.sensors.cameras.cam_f0[0]: 4 is out of range 0..3");
  EXPECT_EQ(protocol_error([&] {
              decode_server_hello(with_sensors(
                  [](Writer& w) { w.map(1).str("targets").array(1).str("occupancy"); }));
            }),
            "hello.sensors.targets: unknown target 'occupancy'");
  EXPECT_EQ(
      protocol_error([&] {
        decode_server_hello(with_sensors([](Writer& w) { w.map(1).str("lidar").array(1).i(-1); }));
      }),
      "hello.sensors.lidar[0]: -1 is out of range 0..3");

  ServerHello base = full_server_hello();
  const auto mutate = [&](const std::function<void(ServerHello&)>& change) {
    ServerHello h = base;
    change(h);
    return encode_server_hello(h);
  };
  EXPECT_EQ(
      protocol_error([&] { decode_server_hello(mutate([](ServerHello& h) { h.max_batch = 0; })); }),
      "hello.max_batch: 0 is out of range 1..1024");
  EXPECT_EQ(protocol_error(
                [&] { decode_server_hello(mutate([](ServerHello& h) { h.max_batch = 1025; })); }),
            "hello.max_batch: 1025 is out of range 1..1024");
  EXPECT_EQ(protocol_error([&] {
              decode_server_hello(mutate([](ServerHello& h) { h.checkpoint_sha256 = "abc"; }));
            }),
            "hello.checkpoint.sha256: 'abc' is not 64 hex digits");
  EXPECT_EQ(protocol_error([&] {
              decode_server_hello(
                  mutate([](ServerHello& h) { h.checkpoint_sha256 = std::string(63, 'a') + "g"; }));
            }),
            "hello.checkpoint.sha256: '" + std::string(63, 'a') + "g' is not 64 hex digits");
  // Upper-case digests are normalised.
  EXPECT_EQ(decode_server_hello(mutate([](ServerHello& h) {
              h.checkpoint_sha256 = std::string(64, 'F');
            })).checkpoint_sha256,
            std::string(64, 'f'));

  Writer unknown_input;
  unknown_input.map(7).str("type").str("hello").str("protocol").i(1).str("policy").str("p");
  unknown_input.str("sensors").map(0).str("inputs").array(1).str("drivable_area");
  unknown_input.str("max_batch").i(1);
  sampling(unknown_input);
  EXPECT_EQ(protocol_error([&] { decode_server_hello(unknown_input.bytes()); }),
            "hello.inputs: unknown input 'drivable_area'");
  EXPECT_EQ(protocol_error([&] { decode_server_hello(encode_bye()); }),
            "hello.type: 'bye', expected 'hello'");
}

TEST(RemoteProtocol, DecodePlanValidatesObservations) {
  Fixture f = full_observation();
  f.obs.sensors.cameras.resize(1);
  f.obs.sensors.cameras[0].image.width = 4;
  f.obs.sensors.cameras[0].image.height = 2;
  f.obs.sensors.cameras[0].image.rgb.assign(24, 7);
  f.obs.sensors.transfuser_camera.reset();
  const Observation* batch[] = {&f.obs};
  const Bytes good = encode_plan(5, batch, kPrivileged);
  ASSERT_NO_THROW(decode_plan(good));

  // Re-encode the observation through msgpack objects with one field changed.
  const auto with_change =
      [&](const std::function<void(msgpack::object_handle&, msgpack::zone&)>& change) {
        msgpack::object_handle h =
            msgpack::unpack(reinterpret_cast<const char*>(good.data()), good.size());
        msgpack::zone zone;
        change(h, zone);
        msgpack::sbuffer out;
        msgpack::pack(out, h.get());
        const auto* p = reinterpret_cast<const std::uint8_t*>(out.data());
        return Bytes(p, p + out.size());
      };
  const auto field = [](msgpack::object& map, std::string_view key) -> msgpack::object& {
    for (std::uint32_t i = 0; i < map.via.map.size; ++i) {
      auto& kv = map.via.map.ptr[i];
      if (std::string_view(kv.key.via.str.ptr, kv.key.via.str.size) == key) return kv.val;
    }
    throw std::runtime_error("no key " + std::string(key));
  };
  const auto observation = [&](msgpack::object_handle& h) -> msgpack::object& {
    msgpack::object& root = const_cast<msgpack::object&>(h.get());
    return field(root, "observations").via.array.ptr[0];
  };
  const auto camera = [&](msgpack::object_handle& h) -> msgpack::object& {
    return field(observation(h), "cameras").via.array.ptr[0];
  };

  EXPECT_EQ(protocol_error([&] {
              decode_plan(with_change([&](auto& h, auto& z) {
                field(camera(h), "name") = msgpack::object(std::string_view("cam_x"), z);
              }));
            }),
            "plan.observations[0].cameras[0].name: unknown camera 'cam_x'");
  EXPECT_EQ(protocol_error([&] {
              decode_plan(
                  with_change([&](auto& h, auto&) { field(camera(h), "rgb").via.bin.size = 23; }));
            }),
            "plan.observations[0].cameras[0].rgb: 23 bytes, expected 24");
  EXPECT_EQ(protocol_error([&] {
              decode_plan(with_change([&](auto& h, auto& z) {
                field(camera(h), "rgb") = msgpack::object(std::string_view("abc"), z);
              }));
            }),
            "plan.observations[0].cameras[0].rgb: a str, expected a bin");
  EXPECT_EQ(protocol_error([&] {
              decode_plan(with_change(
                  [&](auto& h, auto&) { field(camera(h), "frame") = msgpack::object(4); }));
            }),
            "plan.observations[0].cameras[0].frame: 4 is out of range 0..3");
  EXPECT_EQ(protocol_error([&] {
              decode_plan(with_change(
                  [&](auto& h, auto&) { field(camera(h), "intrinsics").via.array.size = 8; }));
            }),
            "plan.observations[0].cameras[0].intrinsics: 8 numbers, expected 9");
  EXPECT_EQ(protocol_error([&] {
              decode_plan(with_change([&](auto& h, auto&) {
                field(observation(h), "ego_history").via.array.size = 3;
              }));
            }),
            "plan.observations[0].ego_history: 3 entries, expected 4");
  EXPECT_EQ(protocol_error([&] {
              decode_plan(with_change([&](auto& h, auto&) {
                msgpack::object& lidar = field(observation(h), "lidars").via.array.ptr[0];
                field(lidar, "num_points") = msgpack::object(1001);
              }));
            }),
            "plan.observations[0].lidars[0].points: 24000 bytes, expected 24024");
  EXPECT_EQ(protocol_error([&] {
              decode_plan(with_change([&](auto& h, auto&) {
                field(field(observation(h), "targets"), "agent_labels").via.bin.size = 29;
              }));
            }),
            "plan.observations[0].targets.agent_labels: 29 bytes, expected 30");
  EXPECT_EQ(protocol_error([&] {
              decode_plan(with_change([&](auto& h, auto&) {
                field(field(observation(h), "map"), "centerline_speed_limit_mps").via.bin.size = 16;
              }));
            }),
            "plan.observations[0].map.centerline_speed_limit_mps: 16 bytes, expected 24");
  EXPECT_EQ(protocol_error([&] {
              decode_plan(with_change(
                  [&](auto& h, auto&) { field(observation(h), "token") = msgpack::object(3); }));
            }),
            "plan.observations[0].token: an int, expected a str");
  EXPECT_EQ(protocol_error([&] {
              decode_plan(with_change([&](auto& h, auto&) {
                msgpack::object& root = const_cast<msgpack::object&>(h.get());
                field(root, "observations").via.array.size = 0;
              }));
            }),
            "plan.observations: 0 observations, expected 1..1024");
  EXPECT_EQ(protocol_error([&] { decode_plan(encode_shutdown()); }),
            "plan.type: 'shutdown', expected 'plan'");
}

TEST(RemoteProtocol, ClientHelloValidation) {
  Writer w;
  w.map(4).str("type").str("hello").str("protocol").i(1).str("client").str("x");
  w.str("config").map(1).str("checkpoint").i(3);
  EXPECT_EQ(protocol_error([&] { decode_client_hello(w.bytes()); }),
            "hello.config.checkpoint: an int, expected a str");
  Writer v2;
  v2.map(4).str("type").str("hello").str("protocol").i(2).str("client").str("x");
  v2.str("config").map(0);
  EXPECT_EQ(decode_client_hello(v2.bytes()).protocol, 2);  // the server decides what to answer
}

TEST(RemoteProtocol, UnknownKeysAreIgnored) {
  // A newer server may send more: extra keys at every level are skipped.
  const Bytes payload = [] {
    Writer w;
    w.map(4).str("type").str("reply").str("id").i(7).str("trace").map(1).str("gpu_ms").d(3.5);
    w.str("results").array(1);
    w.map(4).str("poses").array(1).pose(1, 2, 0.5).str("interval_s").d(0.5);
    w.str("confidence").d(0.9).str("aux").map(2).str("boxes").array(0).str("occupancy").bin("x", 1);
    return w.bytes();
  }();
  const Reply r = decode_reply(payload, 7, kOneToken);
  ASSERT_TRUE(r.results[0].plan.has_value());
  EXPECT_EQ(r.results[0].plan->poses[0].y, 2.0);
  EXPECT_TRUE(r.results[0].aux.boxes.empty());

  Writer hello;
  hello.map(8).str("type").str("hello").str("protocol").i(1).str("policy").str("p");
  hello.str("sensors").map(1).str("radar").array(1).i(3);
  hello.str("inputs").array(0).str("max_batch").i(2);
  hello.str("sampling").map(3).str("num_poses").i(8).str("interval_s").i(1).str("horizon_s").d(8);
  hello.str("gpu").str("A100");
  const ServerHello h = decode_server_hello(hello.bytes());
  EXPECT_EQ(h.max_batch, 2);
  EXPECT_EQ(h.sampling.interval_s, 1.0);
  EXPECT_TRUE(h.sensors.empty());
}

TEST(RemoteProtocol, ErrorMessagesMustCarryAMessage) {
  Writer no_message;
  no_message.map(2).str("type").str("error").str("id").i(7);
  EXPECT_EQ(protocol_error([&] { decode_reply(no_message.bytes(), 7, kOneToken); }),
            "reply.message: missing");
  EXPECT_EQ(protocol_error([&] { decode_server_hello(no_message.bytes()); }),
            "hello.message: missing");
  // A refused hello with an id still says so.
  try {
    decode_server_hello(encode_error("busy", 0));
    FAIL() << "no ServerRefused";
  } catch (const ServerRefused& e) {
    EXPECT_STREQ(e.what(), "busy");
    ASSERT_TRUE(e.id.has_value());
    EXPECT_EQ(*e.id, 0u);
  }
  // A result without a plan or a reason is still sent as an error.
  Reply reply;
  reply.id = 7;
  reply.results.resize(1);
  const Reply back = decode_reply(encode_reply(reply), 7, kOneToken);
  EXPECT_FALSE(back.results[0].plan.has_value());
  EXPECT_EQ(back.results[0].error, "no plan");
}

TEST(RemoteProtocol, ClientHelloNeedsItsFields) {
  Writer no_client;
  no_client.map(3).str("type").str("hello").str("protocol").i(1).str("config").map(0);
  EXPECT_EQ(protocol_error([&] { decode_client_hello(no_client.bytes()); }),
            "hello.client: missing");
  Writer list_config;
  list_config.map(4).str("type").str("hello").str("protocol").i(1).str("client").str("x");
  list_config.str("config").array(0);
  EXPECT_EQ(protocol_error([&] { decode_client_hello(list_config.bytes()); }),
            "hello.config: a list, expected a map");
  EXPECT_EQ(protocol_error([&] { decode_client_hello(encode_shutdown()); }),
            "hello.type: 'shutdown', expected 'hello'");
}

// Random corruption of valid messages: every decoder either succeeds or throws ProtocolError /
// ServerRefused; nothing else escapes, nothing crashes (run under ASan/UBSan too).
TEST(RemoteProtocol, CorruptedMessagesNeverEscapeAsOtherErrors) {
  Fixture f = full_observation();
  for (auto& cam : f.obs.sensors.cameras) {
    cam.image.width = 4;
    cam.image.height = 2;
    cam.image.rgb.assign(24, 1);
  }
  f.obs.sensors.transfuser_camera.reset();
  f.obs.sensors.lidar_histogram.reset();
  f.obs.sensors.bev_semantic.reset();
  f.obs.sensors.lidars[0].cloud.num_points = 3;
  f.obs.sensors.lidars[0].cloud.data.resize(18);
  const Observation* batch[] = {&f.obs};
  Reply reply;
  reply.id = 7;
  PlanResult ok;
  ok.plan = Plan{{{1, 2, 3}, {4, 5, 6}}, 0.5};
  ok.aux.boxes = {{1, 2, 3, 4, 5}};
  reply.results = {ok};
  const std::vector<Bytes> seeds = {encode_plan(3, batch, kPrivileged), encode_reply(reply),
                                    encode_server_hello(full_server_hello()), encode_error("x", 7)};
  std::uint32_t x = 2024;
  const auto next = [&] {
    x = x * 1664525u + 1013904223u;
    return x >> 8;
  };
  int decoded = 0, refused = 0;
  for (int round = 0; round < 3000; ++round) {
    Bytes m = seeds[static_cast<std::size_t>(round) % seeds.size()];
    const int edits = 1 + static_cast<int>(next() % 4);
    for (int e = 0; e < edits; ++e) {
      const std::size_t at = next() % m.size();
      switch (next() % 3) {
        case 0:
          m[at] = static_cast<std::uint8_t>(next());
          break;
        case 1:
          m.resize(std::max<std::size_t>(at, 1));
          break;
        default:
          m.insert(m.begin() + static_cast<std::ptrdiff_t>(at), static_cast<std::uint8_t>(next()));
      }
    }
    const std::function<void()> decoders[] = {
        [&] { decode_plan(m); },         [&] { decode_reply(m, 7, kOneToken); },
        [&] { decode_server_hello(m); }, [&] { decode_client_hello(m); },
        [&] { message_type(m); },        [&] { decode_bye(m); }};
    for (const auto& decode : decoders) {
      try {
        decode();
        ++decoded;
      } catch (const ProtocolError&) {
        ++refused;
      } catch (const ServerRefused&) {
        ++refused;
      }
    }
  }
  EXPECT_GT(decoded, 0);
  EXPECT_GT(refused, 0);
}

}  // namespace
}  // namespace s2sim::policy::remote
