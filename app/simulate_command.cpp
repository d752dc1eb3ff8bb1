// `s2sim simulate`: NAVSIM's ego rollout (interpolation, LQR tracking, kinematic bicycle) and
// comfort flags for one or more cases in a JSON file. Format: docs/formats.md, "simulate JSON".

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include <s2sim/scoring/comfort.h>
#include <s2sim/sim/atomic_file.h>
#include <s2sim/sim/input_error.h>
#include <s2sim/sim/json_input.h>
#include <s2sim/sim/rollout.h>
#include <s2sim/sim/trajectory_interpolation.h>

#include "commands.h"
#include "standard_output.h"

namespace s2sim::app {
namespace {

using nlohmann::json;
namespace ji = json_input;

// Limits that keep NAVSIM's float-second time arithmetic exact to the microsecond: knot times
// t0 + k * interval must stay strictly increasing after truncation to whole microseconds.
constexpr double kMinIntervalS = 1e-3;
constexpr double kMaxIntervalS = 60.0;
constexpr std::int64_t kMaxTimestampUs = std::int64_t{1} << 52;

constexpr std::array<std::string_view, 5> kCaseFields = {"name", "initial", "poses", "interval",
                                                         "reference_global_0p1s"};
constexpr std::array<std::string_view, 8> kInitialFields = {"x",  "y",  "heading", "vx",
                                                            "vy", "ax", "ay",      "timestamp_us"};

struct SimulateCase {
  std::string label;  // "case" or "[i]", for messages about the case as a whole
  std::optional<std::string> name;
  sim::EgoState initial;
  std::vector<sim::Pose2> reference;  // 41 global poses at 0.1 s
};

std::string join(const std::string& path, std::string_view key) {
  return path.empty() ? std::string(key) : path + "." + std::string(key);
}

template <std::size_t N>
void reject_unknown_fields(const json& object, const std::array<std::string_view, N>& known,
                           const std::string& path) {
  for (const auto& [key, value] : object.items()) {
    if (std::find(known.begin(), known.end(), key) != known.end()) continue;
    std::string expected;
    for (std::string_view k : known) expected += (expected.empty() ? "" : ", ") + std::string(k);
    throw InputError(join(path, key) + ": unknown field (expected one of: " + expected + ")");
  }
}

std::int64_t parse_timestamp(const json& t, const std::string& path) {
  constexpr auto kMax = static_cast<std::uint64_t>(kMaxTimestampUs);
  if (t.is_number_unsigned() && t.get<std::uint64_t>() <= kMax) {
    return static_cast<std::int64_t>(t.get<std::uint64_t>());
  }
  if (t.is_number_integer() && !t.is_number_unsigned() && t.get<std::int64_t>() >= 0 &&
      t.get<std::int64_t>() <= kMaxTimestampUs) {
    return t.get<std::int64_t>();
  }
  throw InputError(path + ": expected an integer number of microseconds in [0, 2^52], got " +
                   t.dump());
}

sim::EgoState parse_initial(const json& initial, const std::string& ip, std::int64_t& t0_us) {
  if (!initial.is_object())
    throw InputError(ip + ": expected an object, got " + initial.type_name());
  reject_unknown_fields(initial, kInitialFields, ip);
  const auto number = [&](std::string_view key) {
    return ji::finite_number(ji::field(initial, key, ip), join(ip, key));
  };
  sim::EgoState s;
  s.x = number("x");
  s.y = number("y");
  s.heading = number("heading");
  s.vx = number("vx");
  s.vy = number("vy");
  s.ax = number("ax");
  s.ay = number("ay");
  t0_us = ji::has_field(initial, "timestamp_us")
              ? parse_timestamp(initial["timestamp_us"], join(ip, "timestamp_us"))
              : 0;
  return s;
}

bool all_finite(const sim::Pose2& p) {
  return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.heading);
}

SimulateCase parse_case(const json& j, const std::string& path) {
  SimulateCase c;
  c.label = path.empty() ? "case" : path;
  if (!j.is_object()) throw InputError(c.label + ": expected an object, got " + j.type_name());
  reject_unknown_fields(j, kCaseFields, path);
  if (ji::has_field(j, "name")) c.name = ji::string_value(j["name"], join(path, "name"));

  std::int64_t t0_us = 0;
  c.initial = parse_initial(ji::field(j, "initial", path), join(path, "initial"), t0_us);

  const bool has_poses = ji::has_field(j, "poses");
  const bool has_reference = ji::has_field(j, "reference_global_0p1s");
  if (has_poses == has_reference) {
    throw InputError(c.label +
                     ": give exactly one of \"poses\" (with \"interval\") or "
                     "\"reference_global_0p1s\"");
  }
  const sim::Pose2 initial_pose{c.initial.x, c.initial.y, c.initial.heading};
  if (has_poses) {
    const auto poses = ji::pose_list(j["poses"], join(path, "poses"));
    if (poses.empty()) throw InputError(join(path, "poses") + ": needs at least one pose");
    const std::string interval_path = join(path, "interval");
    const double interval = ji::finite_number(ji::field(j, "interval", path), interval_path);
    if (interval < kMinIntervalS || interval > kMaxIntervalS) {
      throw InputError(interval_path + ": must be between 0.001 and 60 seconds, got " +
                       json(interval).dump());
    }
    c.reference = sim::interpolate_relative_trajectory(initial_pose, poses, interval, t0_us);
  } else {
    if (ji::has_field(j, "interval")) {
      throw InputError(join(path, "interval") +
                       ": only applies to \"poses\"; \"reference_global_0p1s\" is at 0.1 s");
    }
    const std::string ref_path = join(path, "reference_global_0p1s");
    c.reference = ji::pose_list(j["reference_global_0p1s"], ref_path);
    if (c.reference.size() != sim::kNavsimNumSamples) {
      throw InputError(ref_path + ": expected " + std::to_string(sim::kNavsimNumSamples) +
                       " poses, got " + std::to_string(c.reference.size()));
    }
  }
  if (!std::all_of(c.reference.begin(), c.reference.end(), all_finite)) {
    throw InputError(c.label + ": the poses overflow to non-finite global coordinates");
  }
  return c;
}

constexpr std::array<std::string_view, sim::kStateSize> kStateColumns = {"x",
                                                                         "y",
                                                                         "heading",
                                                                         "vx",
                                                                         "vy",
                                                                         "ax",
                                                                         "ay",
                                                                         "steering_angle",
                                                                         "steering_rate",
                                                                         "angular_velocity",
                                                                         "angular_acceleration"};

json flags_json(const scoring::ComfortFlags& flags) {
  json out = json::array();
  for (bool f : flags) out.push_back(f ? 1 : 0);
  return out;
}

// One case's result as JSON text: small members on one line each, one state per line, so a
// 41-state result reads as a table instead of 500 lines of single numbers.
std::string run_case(const SimulateCase& c) {
  const sim::StateBatch batch =
      sim::simulate_proposals(c.initial, c.reference, sim::kNavsimNumSamples);
  const auto states = batch.proposal(0);
  std::string rows;
  for (std::size_t k = 0; k < states.size(); ++k) {
    const auto row = states[k].as_array();
    if (!std::all_of(row.begin(), row.end(), [](double v) { return std::isfinite(v); })) {
      throw InputError(c.label + ": the rollout diverged (non-finite state at step " +
                       std::to_string(k) + "); check the initial velocity and the poses");
    }
    rows.append(k == 0 ? "\n  " : ",\n  ").append(json(row).dump());
  }
  json checks = json::array();
  for (int i = 0; i < scoring::kNumComfortChecks; ++i) {
    checks.push_back(scoring::comfort_check_name(static_cast<scoring::ComfortCheck>(i)));
  }
  std::string text = "{\n";
  if (c.name) text.append(" \"name\": ").append(json(*c.name).dump()).append(",\n");
  text.append(" \"columns\": ").append(json(kStateColumns).dump()).append(",\n");
  text.append(" \"states\": [").append(rows).append("\n ],\n");
  text.append(" \"comfort\": {\n  \"checks\": ").append(checks.dump());
  text.append(",\n  \"navsim-v1\": ").append(flags_json(scoring::comfort_navsim_v1(states)).dump());
  text.append(",\n  \"navsim-v2\": ").append(flags_json(scoring::comfort_navsim_v2(states)).dump());
  text.append("\n }\n}");
  return text;
}

void run_simulate(const std::string& input_path, const std::string& output_path) {
  sim::refuse_output_over_input("--output", output_path, "--input", input_path);
  const json input = ji::parse_file(input_path);
  // Everything is parsed and simulated before anything is written, so a bad case leaves no
  // output file behind.
  std::string text;
  try {
    if (input.is_array()) {
      if (input.empty()) throw InputError("the file holds an empty array: no cases");
      std::vector<SimulateCase> cases;
      for (std::size_t i = 0; i < input.size(); ++i) {
        cases.push_back(parse_case(input[i], "[" + std::to_string(i) + "]"));
      }
      text = "[\n";
      for (std::size_t i = 0; i < cases.size(); ++i) {
        text.append(i == 0 ? "" : ",\n").append(run_case(cases[i]));
      }
      text.append("\n]\n");
    } else {
      text = run_case(parse_case(input, "")) + "\n";
    }
  } catch (const InputError& e) {
    throw InputError(input_path + ": " + e.what());
  }
  if (output_path.empty()) {
    write_standard_output(text);
  } else {
    sim::write_file_atomically(output_path, text);
  }
}

}  // namespace

void add_simulate_command(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "simulate", "Roll out trajectories with NAVSIM's LQR tracker and bicycle model");
  auto input = std::make_shared<std::string>();
  auto output = std::make_shared<std::string>();
  cmd->add_option("--input,-i", *input, "Case file (one JSON object or an array of them)")
      ->required();
  cmd->add_option("--output,-o", *output, "Where to write the result (default: stdout)");
  cmd->callback([input, output] { run_simulate(*input, *output); });
}

}  // namespace s2sim::app
