#include "s2sim/scenarios/scene_json.h"

#include <fstream>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include <s2sim/scenarios/scene_codec.h>
#include <s2sim/sim/input_error.h>
#include <s2sim/sim/json_input.h>

namespace s2sim::scenarios {
namespace {

using nlohmann::json;
namespace ji = json_input;

constexpr const char* kFormat = "s2sim.scene";
// Version 2 added "parking" (vehicles) and "pedestrians_at_t0"; version 1 files still read.
constexpr int kFormatVersion = 2;

std::string number(double v) {
  return json(v).dump();
}

std::string json_quoted(std::string_view s) {
  return json(std::string(s)).dump();
}

std::string string_list(const std::vector<std::string>& list) {
  std::string out = "[";
  for (std::size_t i = 0; i < list.size(); ++i) {
    if (i) out += ", ";
    out += json_quoted(list[i]);
  }
  return out + "]";
}

std::string vehicle_json(const VehicleAtT0& v) {
  return "{\"track_token\": " + json_quoted(v.track_token) +
         ", \"sumo_type\": " + json_quoted(v.sumo_type) +
         ", \"lane_id\": " + json_quoted(v.lane_id) +
         ", \"lane_position_m\": " + number(v.lane_position_m) +
         ", \"speed_mps\": " + number(v.speed_mps) +
         ", \"remaining_route\": " + string_list(v.remaining_route) +
         (v.parking
              ? ", \"parking\": {\"lane_id\": " + json_quoted(v.parking->lane_id) +
                    ", \"end_position_m\": " + number(v.parking->end_position_m) +
                    ", \"parking_area_id\": " + json_quoted(v.parking->parking_area_id) +
                    ", \"parked_at_t0\": " + (v.parking->parked_at_t0 ? "true" : "false") + "}"
              : std::string()) +
         "}";
}

std::string pedestrian_json(const PedestrianAtT0& p) {
  return "{\"track_token\": " + json_quoted(p.track_token) +
         ", \"sumo_type\": " + json_quoted(p.sumo_type) +
         ", \"edge_id\": " + json_quoted(p.edge_id) +
         ", \"edge_position_m\": " + number(p.edge_position_m) +
         ", \"speed_mps\": " + number(p.speed_mps) +
         ", \"remaining_walk\": " + string_list(p.remaining_walk) + "}";
}

void check_keys(const json& object, std::initializer_list<std::string_view> allowed,
                const std::string& context, const std::string& path) {
  for (const auto& item : object.items()) {
    bool known = false;
    for (const auto key : allowed) known = known || key == item.key();
    if (!known) {
      throw InputError(context + ": " + (path.empty() ? "" : path + ".") + item.key() +
                       ": unknown field");
    }
  }
}

std::vector<std::string> read_strings(const json& value, const std::string& path) {
  const json& arr = ji::array_value(value, path);
  std::vector<std::string> out;
  out.reserve(arr.size());
  for (std::size_t i = 0; i < arr.size(); ++i) {
    out.push_back(ji::string_value(arr[i], path + "[" + std::to_string(i) + "]"));
  }
  return out;
}

VehicleAtT0 read_vehicle(const json& j, const std::string& context, const std::string& path) {
  check_keys(j,
             {"track_token", "sumo_type", "lane_id", "lane_position_m", "speed_mps",
              "remaining_route", "parking"},
             context, path);
  VehicleAtT0 v;
  v.track_token = ji::string_value(ji::field(j, "track_token", path), path + ".track_token");
  v.sumo_type = ji::string_value(ji::field(j, "sumo_type", path), path + ".sumo_type");
  v.lane_id = ji::string_value(ji::field(j, "lane_id", path), path + ".lane_id");
  v.lane_position_m =
      ji::finite_number(ji::field(j, "lane_position_m", path), path + ".lane_position_m");
  v.speed_mps = ji::finite_number(ji::field(j, "speed_mps", path), path + ".speed_mps");
  v.remaining_route =
      read_strings(ji::field(j, "remaining_route", path), path + ".remaining_route");
  if (j.contains("parking")) {
    const json& p = j["parking"];
    const std::string pp = path + ".parking";
    if (!p.is_object()) throw InputError(context + ": " + pp + ": expected an object");
    check_keys(p, {"lane_id", "end_position_m", "parking_area_id", "parked_at_t0"}, context, pp);
    ParkingStop stop;
    stop.lane_id = ji::string_value(ji::field(p, "lane_id", pp), pp + ".lane_id");
    stop.end_position_m =
        ji::finite_number(ji::field(p, "end_position_m", pp), pp + ".end_position_m");
    stop.parking_area_id =
        ji::string_value(ji::field(p, "parking_area_id", pp), pp + ".parking_area_id");
    const json& parked = ji::field(p, "parked_at_t0", pp);
    if (!parked.is_boolean()) {
      throw InputError(context + ": " + pp + ".parked_at_t0: expected true or false");
    }
    stop.parked_at_t0 = parked.get<bool>();
    v.parking = std::move(stop);
  }
  return v;
}

PedestrianAtT0 read_pedestrian(const json& j, const std::string& context, const std::string& path) {
  check_keys(
      j, {"track_token", "sumo_type", "edge_id", "edge_position_m", "speed_mps", "remaining_walk"},
      context, path);
  PedestrianAtT0 p;
  p.track_token = ji::string_value(ji::field(j, "track_token", path), path + ".track_token");
  p.sumo_type = ji::string_value(ji::field(j, "sumo_type", path), path + ".sumo_type");
  p.edge_id = ji::string_value(ji::field(j, "edge_id", path), path + ".edge_id");
  p.edge_position_m =
      ji::finite_number(ji::field(j, "edge_position_m", path), path + ".edge_position_m");
  p.speed_mps = ji::finite_number(ji::field(j, "speed_mps", path), path + ".speed_mps");
  p.remaining_walk = read_strings(ji::field(j, "remaining_walk", path), path + ".remaining_walk");
  return p;
}

Scene parse_scene(const json& j, const std::string& context) {
  if (!j.is_object()) throw InputError(context + ": expected a JSON object (one scene)");
  check_keys(j,
             {"format", "version", "token", "log_name", "map_name", "ego_vehicle_id", "t0_us",
              "driving_command", "route_roadblock_ids", "ego", "objects", "traffic_lights",
              "ego_at_t0", "vehicles_at_t0", "pedestrians_at_t0"},
             context, "");
  if (ji::string_value(ji::field(j, "format", ""), "format") != kFormat) {
    throw InputError(context + ": format: expected \"" + kFormat + "\"");
  }
  const json& version = ji::field(j, "version", "");
  if (!version.is_number_integer() || version.get<std::int64_t>() < 1 ||
      version.get<std::int64_t>() > kFormatVersion) {
    throw InputError(context + ": version: expected 1 to " + std::to_string(kFormatVersion) +
                     ", got " + version.dump());
  }
  const std::int64_t format_version = version.get<std::int64_t>();
  Scene s;
  s.token = ji::string_value(ji::field(j, "token", ""), "token");
  s.log_name = ji::string_value(ji::field(j, "log_name", ""), "log_name");
  s.map_name = ji::string_value(ji::field(j, "map_name", ""), "map_name");
  s.ego_vehicle_id = ji::string_value(ji::field(j, "ego_vehicle_id", ""), "ego_vehicle_id");
  const json& t0 = ji::field(j, "t0_us", "");
  if (!t0.is_number_integer()) throw InputError(context + ": t0_us: expected an integer");
  // get<int64_t> would wrap 2^63 to INT64_MIN and 2^64-1 to -1: range-check the JSON value.
  if ((t0.is_number_unsigned() && t0.get<std::uint64_t>() > std::uint64_t(kMaxT0_us)) ||
      (!t0.is_number_unsigned() && t0.get<std::int64_t>() < 0)) {
    throw InputError(context + " (scene " + s.token + "): t0_us: " + t0.dump() +
                     " is out of range (0 to " + std::to_string(kMaxT0_us) + ")");
  }
  s.t0_us = t0.get<std::int64_t>();
  const std::string command =
      ji::string_value(ji::field(j, "driving_command", ""), "driving_command");
  const auto parsed_command = parse_driving_command(command);
  if (!parsed_command) {
    throw InputError(context + ": driving_command: \"" + command +
                     "\" is not one of left, straight, right, unknown");
  }
  s.driving_command = *parsed_command;
  s.route_roadblock_ids =
      read_strings(ji::field(j, "route_roadblock_ids", ""), "route_roadblock_ids");

  const json& ego = ji::array_value(ji::field(j, "ego", ""), "ego");
  if (ego.size() != kNumSamples) {
    throw InputError(context + ": ego: expected " + std::to_string(kNumSamples) + " samples, got " +
                     std::to_string(ego.size()));
  }
  for (std::size_t i = 0; i < kNumSamples; ++i) {
    const auto v = ji::finite_numbers(ego[i], "ego[" + std::to_string(i) + "]", 7);
    s.ego[i] = {v[0], v[1], v[2], v[3], v[4], v[5], v[6]};
  }

  const json& objects = ji::array_value(ji::field(j, "objects", ""), "objects");
  s.objects.resize(objects.size());
  for (std::size_t t = 0; t < objects.size(); ++t) {
    const std::string p = "objects[" + std::to_string(t) + "]";
    const json& o = objects[t];
    if (!o.is_object()) throw InputError(context + ": " + p + ": expected an object");
    check_keys(o, {"token", "type", "length", "width", "height", "samples"}, context, p);
    ObjectTrack& track = s.objects[t];
    track.token = ji::string_value(ji::field(o, "token", p), p + ".token");
    const std::string type = ji::string_value(ji::field(o, "type", p), p + ".type");
    const auto parsed_type = parse_object_type(type);
    if (!parsed_type) {
      throw InputError(context + ": " + p + ".type: \"" + type + "\" is not an object type");
    }
    track.type = *parsed_type;
    track.length = ji::finite_number(ji::field(o, "length", p), p + ".length");
    track.width = ji::finite_number(ji::field(o, "width", p), p + ".width");
    track.height = ji::finite_number(ji::field(o, "height", p), p + ".height");
    const json& samples = ji::array_value(ji::field(o, "samples", p), p + ".samples");
    if (samples.size() != kNumSamples) {
      throw InputError(context + ": " + p + ".samples: expected " + std::to_string(kNumSamples) +
                       " entries (null where absent), got " + std::to_string(samples.size()));
    }
    for (std::size_t i = 0; i < kNumSamples; ++i) {
      if (samples[i].is_null()) continue;
      const auto v = ji::finite_numbers(samples[i], p + ".samples[" + std::to_string(i) + "]", 5);
      track.samples[i] = {true, v[0], v[1], v[2], v[3], v[4]};
    }
  }

  const json& lights = ji::array_value(ji::field(j, "traffic_lights", ""), "traffic_lights");
  s.traffic_lights.resize(lights.size());
  for (std::size_t t = 0; t < lights.size(); ++t) {
    const std::string p = "traffic_lights[" + std::to_string(t) + "]";
    const json& l = lights[t];
    if (!l.is_object()) throw InputError(context + ": " + p + ": expected an object");
    check_keys(l, {"lane_connector_id", "red"}, context, p);
    s.traffic_lights[t].lane_connector_id =
        ji::string_value(ji::field(l, "lane_connector_id", p), p + ".lane_connector_id");
    const std::string red = ji::string_value(ji::field(l, "red", p), p + ".red");
    if (red.size() != kNumSamples || red.find_first_not_of("R-") != std::string::npos) {
      throw InputError(context + ": " + p + ".red: expected " + std::to_string(kNumSamples) +
                       " characters 'R' (red) or '-' (not red)");
    }
    for (std::size_t i = 0; i < kNumSamples; ++i) s.traffic_lights[t].red[i] = red[i] == 'R';
  }

  s.ego_at_t0 = read_vehicle(ji::field(j, "ego_at_t0", ""), context, "ego_at_t0");
  const json& vehicles = ji::array_value(ji::field(j, "vehicles_at_t0", ""), "vehicles_at_t0");
  for (std::size_t i = 0; i < vehicles.size(); ++i) {
    s.vehicles_at_t0.push_back(
        read_vehicle(vehicles[i], context, "vehicles_at_t0[" + std::to_string(i) + "]"));
  }
  if (format_version >= 2) {
    const json& peds = ji::array_value(ji::field(j, "pedestrians_at_t0", ""), "pedestrians_at_t0");
    for (std::size_t i = 0; i < peds.size(); ++i) {
      s.pedestrians_at_t0.push_back(
          read_pedestrian(peds[i], context, "pedestrians_at_t0[" + std::to_string(i) + "]"));
    }
  } else if (j.contains("pedestrians_at_t0")) {
    throw InputError(context + ": pedestrians_at_t0: not part of version 1 (use version 2)");
  }
  validate_scene(s, context);
  return s;
}

}  // namespace

std::string scene_to_json_text(const Scene& s) {
  std::ostringstream out;
  out << "{\n";
  out << "  \"format\": " << json_quoted(kFormat) << ",\n";
  out << "  \"version\": " << kFormatVersion << ",\n";
  out << "  \"token\": " << json_quoted(s.token) << ",\n";
  out << "  \"log_name\": " << json_quoted(s.log_name) << ",\n";
  out << "  \"map_name\": " << json_quoted(s.map_name) << ",\n";
  out << "  \"ego_vehicle_id\": " << json_quoted(s.ego_vehicle_id) << ",\n";
  out << "  \"t0_us\": " << s.t0_us << ",\n";
  out << "  \"driving_command\": " << json_quoted(driving_command_name(s.driving_command)) << ",\n";
  out << "  \"route_roadblock_ids\": " << string_list(s.route_roadblock_ids) << ",\n";
  out << "  \"ego\": [\n";
  for (std::size_t i = 0; i < kNumSamples; ++i) {
    const EgoSample& e = s.ego[i];
    out << "    [" << number(e.x) << ", " << number(e.y) << ", " << number(e.heading) << ", "
        << number(e.vx) << ", " << number(e.vy) << ", " << number(e.ax) << ", " << number(e.ay)
        << "]" << (i + 1 < kNumSamples ? "," : "") << "\n";
  }
  out << "  ],\n";
  out << "  \"objects\": [";
  for (std::size_t t = 0; t < s.objects.size(); ++t) {
    const ObjectTrack& track = s.objects[t];
    out << (t ? ",\n" : "\n") << "    {\"token\": " << json_quoted(track.token)
        << ", \"type\": " << json_quoted(object_type_name(track.type))
        << ", \"length\": " << number(track.length) << ", \"width\": " << number(track.width)
        << ", \"height\": " << number(track.height) << ",\n     \"samples\": [";
    for (std::size_t i = 0; i < kNumSamples; ++i) {
      const ObjectSample& o = track.samples[i];
      out << (i ? ", " : "");
      if (!o.present) {
        out << "null";
      } else {
        out << "[" << number(o.x) << ", " << number(o.y) << ", " << number(o.heading) << ", "
            << number(o.vx) << ", " << number(o.vy) << "]";
      }
    }
    out << "]}";
  }
  out << (s.objects.empty() ? "],\n" : "\n  ],\n");
  out << "  \"traffic_lights\": [";
  for (std::size_t t = 0; t < s.traffic_lights.size(); ++t) {
    std::string red(kNumSamples, '-');
    for (std::size_t i = 0; i < kNumSamples; ++i) {
      if (s.traffic_lights[t].red[i]) red[i] = 'R';
    }
    out << (t ? ",\n" : "\n")
        << "    {\"lane_connector_id\": " << json_quoted(s.traffic_lights[t].lane_connector_id)
        << ", \"red\": " << json_quoted(red) << "}";
  }
  out << (s.traffic_lights.empty() ? "],\n" : "\n  ],\n");
  out << "  \"ego_at_t0\": " << vehicle_json(s.ego_at_t0) << ",\n";
  out << "  \"vehicles_at_t0\": [";
  for (std::size_t i = 0; i < s.vehicles_at_t0.size(); ++i) {
    out << (i ? ",\n" : "\n") << "    " << vehicle_json(s.vehicles_at_t0[i]);
  }
  out << (s.vehicles_at_t0.empty() ? "],\n" : "\n  ],\n");
  out << "  \"pedestrians_at_t0\": [";
  for (std::size_t i = 0; i < s.pedestrians_at_t0.size(); ++i) {
    out << (i ? ",\n" : "\n") << "    " << pedestrian_json(s.pedestrians_at_t0[i]);
  }
  out << (s.pedestrians_at_t0.empty() ? "]\n" : "\n  ]\n");
  out << "}\n";
  return out.str();
}

Scene scene_from_json_text(std::string_view text, const std::string& context) {
  json j;
  try {
    j = json::parse(text.begin(), text.end());
  } catch (const json::exception& e) {
    // parse_error, and out_of_range for a number beyond double range ("1e400").
    throw InputError(context + ": invalid JSON: " + e.what());
  }
  try {
    return parse_scene(j, context);
  } catch (const InputError& e) {
    const std::string what = e.what();
    // json_input's messages name only the field path: prefix the file once.
    if (what.rfind(context, 0) == 0) throw;
    throw InputError(context + ": " + what);
  }
}

Scene read_scene_json_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open the file");
  std::ostringstream buffer;
  buffer << in.rdbuf();
  return scene_from_json_text(buffer.str(), path);
}

}  // namespace s2sim::scenarios
