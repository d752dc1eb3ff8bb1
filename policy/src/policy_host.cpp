// An in-process policy served over the remote-policy protocol (`s2sim policy-host`, --isolate).

#include "s2sim/policy/policy_host.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>
#include <map>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include <s2sim/policy/observation_builder.h>
#include <s2sim/policy/plugin_abi.h>
#include <s2sim/policy/remote_protocol.h>
#include <s2sim/sensors/camera_rig.h>
#include <s2sim/sensors/learning_targets.h>
#include <s2sim/sim/input_error.h>

namespace s2sim::policy {
namespace {

constexpr std::uint32_t kV1SensorBits =
    S2SIM_INPUT_FRONT_CAMERA | S2SIM_INPUT_ALL_CAMERAS | S2SIM_INPUT_LIDAR_BEV;
constexpr std::uint32_t kPrivilegedBits =
    S2SIM_INPUT_PRIVILEGED_OBJECTS | S2SIM_INPUT_PRIVILEGED_MAP;

// What the ABI v1 sensor bits ask for, without a rig: S2SIM_INPUT_ALL_CAMERAS is all eight NAVSIM
// cameras (the run refuses a rig that lacks one).
sensors::SensorRequest v1_request(std::uint32_t inputs) {
  sensors::SensorRequest r;
  if (inputs & S2SIM_INPUT_FRONT_CAMERA) r.camera_frames[0] = sensors::kCurrentFrameMask;
  if (inputs & S2SIM_INPUT_ALL_CAMERAS) r.camera_frames.fill(sensors::kCurrentFrameMask);
  if (inputs & S2SIM_INPUT_LIDAR_BEV) r.lidar_histogram = true;
  return r;
}

sensors::SensorRequest hello_sensors(const PolicyInfo& info) {
  sensors::SensorRequest r = info.sensors;
  const sensors::SensorRequest v1 = v1_request(info.inputs);
  for (std::size_t i = 0; i < r.camera_frames.size(); ++i) {
    r.camera_frames[i] = static_cast<std::uint8_t>(r.camera_frames[i] | v1.camera_frames[i]);
  }
  r.lidar_histogram = r.lidar_histogram || v1.lidar_histogram;
  return r;
}

remote::PlanResult plan_one(Policy& policy, const Observation& obs) {
  remote::PlanResult result;
  try {
    result.plan = policy.plan(obs);
  } catch (const PolicyError& e) {
    result.error = e.what();
  } catch (const std::exception& e) {
    result.error = std::string("policy threw an exception: ") + e.what();
  } catch (...) {
    result.error = "policy threw a non-standard exception";
  }
  if (result.plan) {
    // A plan the protocol cannot carry is that observation's error, not a malformed reply.
    const Plan& p = *result.plan;
    std::string why;
    if (p.poses.empty() || p.poses.size() > static_cast<std::size_t>(remote::kMaxPoses)) {
      why = "policy returned " + std::to_string(p.poses.size()) +
            " poses (the protocol carries 1.." + std::to_string(remote::kMaxPoses) + ")";
    } else if (!(p.interval_s > 0) || !std::isfinite(p.interval_s)) {
      why = "policy returned interval_s " + std::to_string(p.interval_s);
    } else {
      for (std::size_t i = 0; i < p.poses.size() && why.empty(); ++i) {
        const sim::Pose2& q = p.poses[i];
        if (!std::isfinite(q.x) || !std::isfinite(q.y) || !std::isfinite(q.heading)) {
          why = "policy returned a non-finite value in pose " + std::to_string(i);
        }
      }
    }
    if (!why.empty()) {
      result.plan.reset();
      result.error = why;
    }
  }
  return result;
}

std::string config_text(const std::map<std::string, std::string>& config) {
  std::string s;
  for (const auto& [k, v] : config) s += (s.empty() ? "" : ", ") + k + "=" + v;
  return s.empty() ? "(none)" : s;
}

// One conversation. 0 after shutdown / bye, 1 when the client vanished or broke the protocol.
int serve_connection(Policy& policy, remote::FrameSocket& socket, const PolicyHostOptions& o) {
  const PolicyInfo& info = policy.info();
  constexpr double kForever = -1.0;
  constexpr double kSendTimeout = 60.0;
  try {
    const remote::ClientHello client =
        remote::decode_client_hello(socket.receive_frame(remote::kMaxRequestFrameBytes, kForever));
    if (client.protocol != remote::kProtocolVersion) {
      socket.send_frame(
          remote::encode_error("s2sim policy-host speaks protocol version " +
                               std::to_string(remote::kProtocolVersion) +
                               ", the client speaks version " + std::to_string(client.protocol)),
          kSendTimeout);
      return 1;
    }
    if (!client.config.empty() && client.config != o.config) {
      socket.send_frame(remote::encode_error("s2sim policy-host serves '" + info.name +
                                             "' with the config it "
                                             "was started with (" +
                                             config_text(o.config) + "); the client asks for " +
                                             config_text(client.config)),
                        kSendTimeout);
      return 1;
    }
    remote::ServerHello hello;
    hello.policy = info.name;
    hello.sensors = hello_sensors(info);
    hello.inputs = info.inputs & kPrivilegedBits;
    hello.max_batch = std::clamp(o.max_batch, 1, remote::kMaxBatch);
    hello.sampling = o.sampling;
    socket.send_frame(remote::encode_server_hello(hello), kSendTimeout);

    while (true) {
      const std::vector<std::uint8_t> frame =
          socket.receive_frame(remote::kMaxRequestFrameBytes, kForever);
      const std::string type = remote::message_type(frame);
      if (type == "shutdown") {
        socket.send_frame(remote::encode_bye(), kSendTimeout);
        return 0;
      }
      if (type != "plan") {
        throw remote::ProtocolError("unexpected message type '" + type + "'");
      }
      remote::PlanRequest request = remote::decode_plan(frame);
      for (Observation& obs : request.observations) {
        if (info.inputs & kV1SensorBits) {
          append_v1_images(obs, v1_request(info.inputs));  // as build_observation makes them
        }
      }
      remote::Reply reply;
      reply.id = request.id;
      reply.results.resize(request.observations.size());
      if (info.thread_safe && request.observations.size() > 1) {
        std::vector<std::thread> threads;
        threads.reserve(request.observations.size());
        for (std::size_t i = 0; i < request.observations.size(); ++i) {
          threads.emplace_back(
              [&, i] { reply.results[i] = plan_one(policy, request.observations[i]); });
        }
        for (std::thread& t : threads) t.join();
      } else {
        for (std::size_t i = 0; i < request.observations.size(); ++i) {
          reply.results[i] = plan_one(policy, request.observations[i]);
        }
      }
      socket.send_frame(remote::encode_reply(reply), kSendTimeout);
    }
  } catch (const remote::ProtocolError& e) {
    std::fprintf(stderr, "s2sim policy-host: protocol error from the client: %s\n", e.what());
    try {
      socket.send_frame(remote::encode_error(std::string("protocol error: ") + e.what()), 5.0);
    } catch (const std::exception&) {
    }
    return 1;
  } catch (const remote::ConnectionError& e) {
    std::fprintf(stderr, "s2sim policy-host: the client went away: %s\n", e.what());
    return 1;
  }
}

}  // namespace

std::string unservable_reason(const PolicyInfo& info) {
  const bool builtin = info.source == "builtin";
  if (builtin && (info.name == "human" || info.name == "pdm_closed")) {
    return "the built-in '" + info.name +
           "' reads the scene's ground truth directly and cannot be served over the protocol "
           "(or isolated)";
  }
  if (const std::string why = unsupported_inputs(info.inputs); !why.empty()) {
    return "policy '" + info.name + "' " + why;
  }
  if (info.inputs & S2SIM_INPUT_BEV_SEMANTIC_MAP) {
    return "policy '" + info.name +
           "' asks for the BEV semantic map input (S2SIM_INPUT_BEV_SEMANTIC_MAP), which the "
           "protocol does not carry (ask for the bev_semantic target instead)";
  }
  if (!builtin && (info.inputs & S2SIM_INPUT_PRIVILEGED_MAP)) {
    return "policy '" + info.name +
           "' asks for the privileged map, whose drivable-area query the protocol does not "
           "carry; it cannot be served over the protocol (or isolated)";
  }
  return "";
}

int serve_policy(Policy& policy, const remote::Address& address, const PolicyHostOptions& o) {
  if (const std::string why = unservable_reason(policy.info()); !why.empty()) {
    throw InputError(why);
  }
  remote::FrameListener listener;
  try {
    listener = remote::FrameListener::bind(address, o.allow_non_loopback);
  } catch (const std::invalid_argument& e) {
    throw InputError(std::string("--address: ") + e.what() +
                     (o.allow_non_loopback ? "" : " (pass --allow-remote to listen on it)"));
  } catch (const remote::ConnectionError& e) {
    throw InputError("cannot listen on " + address.text() + ": " + e.what());
  }
  if (o.on_listening) o.on_listening(listener.address());
  while (true) {
    remote::FrameSocket socket;
    try {
      socket = listener.accept(-1.0);
    } catch (const remote::ConnectionError& e) {
      std::fprintf(stderr, "s2sim policy-host: accept failed: %s\n", e.what());
      if (o.once) return 1;
      continue;
    }
    const int rc = serve_connection(policy, socket, o);
    if (o.once) return rc;
  }
}

}  // namespace s2sim::policy
