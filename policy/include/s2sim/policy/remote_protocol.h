#pragma once

// The remote-policy protocol, version 1 (docs/protocol.md): msgpack messages between s2sim (the
// client) and a policy server. Encoders produce one frame's payload (the msgpack map, without the
// 4-byte length); decoders validate everything and throw ProtocolError naming the field.

#include <array>
#include <cstdint>
#include <deque>
#include <map>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include <s2sim/policy/observation.h>
#include <s2sim/policy/plan_validation.h>
#include <s2sim/sensors/camera_rig.h>
#include <s2sim/sensors/sensor_suite.h>

namespace s2sim::policy::remote {

inline constexpr int kProtocolVersion = 1;
inline constexpr std::size_t kMaxReplyFrameBytes = std::size_t{64} << 20;
inline constexpr std::size_t kMaxRequestFrameBytes = std::size_t{1} << 30;
inline constexpr int kMaxPoses = 80;
inline constexpr int kMaxBatch = 1024;

// A message that breaks the protocol (bad msgpack, a missing or mistyped field, a wrong length).
// The message names the message type and the field, e.g. "reply.results[2].poses[1]: not 3
// numbers".
class ProtocolError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The server answered with an `error` message; what() is the server's message.
class ServerRefused : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
  std::optional<std::uint64_t> id;
};

struct ClientHello {
  int protocol = kProtocolVersion;
  std::string client;
  std::map<std::string, std::string> config;
};

struct ServerHello {
  int protocol = kProtocolVersion;
  std::string policy;
  sensors::SensorRequest sensors;
  std::uint32_t inputs =
      0;  // S2SIM_INPUT_PRIVILEGED_OBJECTS / S2SIM_INPUT_PRIVILEGED_MAP bits only
  int max_batch = 1;
  TrajectorySampling sampling;
  std::string checkpoint_path;    // "" when the server names none
  std::string checkpoint_sha256;  // "" or 64 lowercase hex digits
};

// Optional auxiliary outputs of one result (for replays).
using AuxOutputs = PlanAux;

// One observation's answer: a plan, or the reason there is none.
struct PlanResult {
  std::optional<Plan> plan;
  std::string error;  // set when !plan: the server's message or what was wrong with the result
  AuxOutputs aux;
};

struct Reply {
  std::uint64_t id = 0;
  std::vector<PlanResult> results;
};

// A decoded `plan` request (the server side, e.g. `s2sim policy-host`): the observations own
// their data; camera calibrations live in `calibrations` (RenderedCamera::calibration points
// into it). Observation::map has no drivable-area query.
struct PlanRequest {
  std::uint64_t id = 0;
  std::vector<Observation> observations;
  std::deque<sensors::CameraCalibration> calibrations;
};

// Client -> server.
std::vector<std::uint8_t> encode_client_hello(const ClientHello& hello);
// `inputs`: which privileged parts to include (the server hello's bits).
std::vector<std::uint8_t> encode_plan(std::uint64_t id, std::span<const Observation* const> batch,
                                      std::uint32_t inputs);
std::vector<std::uint8_t> encode_shutdown();

// Server -> client.
std::vector<std::uint8_t> encode_server_hello(const ServerHello& hello);
std::vector<std::uint8_t> encode_reply(const Reply& reply);
std::vector<std::uint8_t> encode_error(const std::string& message,
                                       std::optional<std::uint64_t> id = std::nullopt);
std::vector<std::uint8_t> encode_bye();

// The "type" of a message, or throws ProtocolError.
std::string message_type(std::span<const std::uint8_t> payload);

// Server side.
ClientHello decode_client_hello(std::span<const std::uint8_t> payload);
PlanRequest decode_plan(std::span<const std::uint8_t> payload);

// Client side. A server `error` throws ServerRefused; anything malformed throws ProtocolError.
ServerHello decode_server_hello(std::span<const std::uint8_t> payload);
// Checks id and the number of results against the request; a malformed single result becomes
// that result's error naming `tokens[i]` and the field (never an exception), so one bad answer
// costs one scene.
Reply decode_reply(std::span<const std::uint8_t> payload, std::uint64_t expected_id,
                   std::span<const std::string> tokens);
// Reads a `bye` (or throws ProtocolError).
void decode_bye(std::span<const std::uint8_t> payload);

}  // namespace s2sim::policy::remote
