#include "s2sim/scenarios/scene_codec.h"

#include <cmath>
#include <limits>
#include <numbers>
#include <set>

#include <s2sim/maps/map_name.h>
#include <s2sim/sim/content_hash.h>
#include <s2sim/sim/input_error.h>

#include "grid_stream.h"
#include "sample_channels.h"

namespace s2sim::scenarios {
namespace {

constexpr char kMagic[4] = {'S', '2', 'S', 'N'};

constexpr std::size_t kPresenceBytes = (kNumSamples + 7) / 8;
constexpr std::uint64_t kMaxCount = 1u << 20;
constexpr std::uint64_t kMaxStringBytes = 1u << 16;

constexpr GridWording kWording = {.data = "scene data", .bad_channel = "bad channel token"};

// The scene format's own checks on top of the shared stream: counts bounded by the bytes left,
// fixed-size sample bitmaps without padding bits.
class Reader : public GridReader {
 public:
  Reader(std::string_view bytes, const std::string& context)
      : GridReader(bytes, context, kWording) {}
  std::uint64_t count(const char* what) {
    const std::uint64_t n = varint();
    // Every element takes at least one byte: a count beyond the bytes left is damage, and it
    // must fail before a resize allocates it (a 3 KB row asked for 120 MB of tracks).
    if (n > kMaxCount || n > bytes_left()) {
      fail(std::string("implausible ") + what + " count " + std::to_string(n));
    }
    return n;
  }
  std::string string() {
    const std::uint64_t n = varint();
    if (n > kMaxStringBytes || n > bytes_left()) fail("string length out of range");
    return chars(n);
  }
  std::vector<std::string> strings() {
    std::vector<std::string> list(count("string list"));
    for (auto& s : list) s = string();
    return list;
  }
  std::array<bool, kNumSamples> bits() {
    std::array<bool, kNumSamples> flags{};
    for (std::size_t b = 0; b < kPresenceBytes; ++b) {
      const std::uint8_t v = byte();
      for (std::size_t k = 0; k < 8; ++k) {
        const bool set = (v >> k) & 1u;
        if (8 * b + k < kNumSamples) {
          flags[8 * b + k] = set;
        } else if (set) {
          fail("padding bit set in a sample bitmap");
        }
      }
    }
    return flags;
  }
};

void write_vehicle(GridWriter& w, const VehicleAtT0& v) {
  w.string(v.track_token);
  w.string(v.sumo_type);
  w.string(v.lane_id);
  w.raw_double(v.lane_position_m);
  w.raw_double(v.speed_mps);
  w.strings(v.remaining_route);
  w.byte(v.parking ? (v.parking->parked_at_t0 ? 2 : 1) : 0);
  if (v.parking) {
    w.string(v.parking->lane_id);
    w.raw_double(v.parking->end_position_m);
    w.string(v.parking->parking_area_id);
  }
}

VehicleAtT0 read_vehicle(Reader& r, std::uint64_t version) {
  VehicleAtT0 v;
  v.track_token = r.string();
  v.sumo_type = r.string();
  v.lane_id = r.string();
  v.lane_position_m = r.raw_double();
  v.speed_mps = r.raw_double();
  v.remaining_route = r.strings();
  if (version >= 2) {
    const std::uint8_t parking = r.byte();
    if (parking > 2) r.fail("bad parking flag");
    if (parking > 0) {
      ParkingStop p;
      p.lane_id = r.string();
      p.end_position_m = r.raw_double();
      p.parking_area_id = r.string();
      p.parked_at_t0 = parking == 2;
      v.parking = std::move(p);
    }
  }
  return v;
}

void write_pedestrian(GridWriter& w, const PedestrianAtT0& p) {
  w.string(p.track_token);
  w.string(p.sumo_type);
  w.string(p.edge_id);
  w.raw_double(p.edge_position_m);
  w.raw_double(p.speed_mps);
  w.strings(p.remaining_walk);
}

PedestrianAtT0 read_pedestrian(Reader& r) {
  PedestrianAtT0 p;
  p.track_token = r.string();
  p.sumo_type = r.string();
  p.edge_id = r.string();
  p.edge_position_m = r.raw_double();
  p.speed_mps = r.raw_double();
  p.remaining_walk = r.strings();
  return p;
}

double quantise(double v, double scale) {
  return static_cast<double>(std::llround(v * scale)) / scale;
}

double quantise_heading(double h) {
  // Keep the rounded heading inside [-pi, pi]: rounding pi up would leave the interval.
  std::int64_t q = std::llround(h * kHeadingScale);
  if (static_cast<double>(q) / kHeadingScale > std::numbers::pi) --q;
  if (static_cast<double>(q) / kHeadingScale < -std::numbers::pi) ++q;
  return static_cast<double>(q) / kHeadingScale;
}

}  // namespace

std::string encode_scene(const Scene& scene) {
  GridWriter w;
  for (const char c : kMagic) w.byte(static_cast<std::uint8_t>(c));
  w.varint(kSceneCodecVersion);
  w.string(scene.token);
  w.string(scene.log_name);
  w.string(scene.map_name);
  w.string(scene.ego_vehicle_id);
  w.signed_varint(scene.t0_us);
  w.byte(static_cast<std::uint8_t>(scene.driving_command));
  write_ego_samples(w, scene.ego);
  w.varint(scene.objects.size());
  for (const ObjectTrack& track : scene.objects) {
    w.string(track.token);
    w.byte(static_cast<std::uint8_t>(track.type));
    w.raw_double(track.length);
    w.raw_double(track.width);
    w.raw_double(track.height);
    std::array<bool, kNumSamples> present{};
    for (std::size_t i = 0; i < kNumSamples; ++i) present[i] = track.samples[i].present;
    w.bits(present);
    write_object_samples(w, track.samples);
  }
  w.varint(scene.traffic_lights.size());
  for (const TrafficLightTrack& tl : scene.traffic_lights) {
    w.string(tl.lane_connector_id);
    w.bits(tl.red);
  }
  w.strings(scene.route_roadblock_ids);
  write_vehicle(w, scene.ego_at_t0);
  w.varint(scene.vehicles_at_t0.size());
  for (const VehicleAtT0& v : scene.vehicles_at_t0) write_vehicle(w, v);
  w.varint(scene.pedestrians_at_t0.size());
  for (const PedestrianAtT0& p : scene.pedestrians_at_t0) write_pedestrian(w, p);
  return w.take();
}

Scene decode_scene(std::string_view bytes, const std::string& context) {
  Reader r(bytes, context);
  for (const char c : kMagic) {
    if (r.byte() != static_cast<std::uint8_t>(c)) r.fail("not an s2sim scene (bad magic)");
  }
  const std::uint64_t version = r.varint();
  if (version < 1 || version > kSceneCodecVersion) {
    throw InputError(context + ": scene encoding version " + std::to_string(version) +
                     " is not supported (this s2sim reads versions 1 to " +
                     std::to_string(kSceneCodecVersion) + ")");
  }
  Scene scene;
  scene.token = r.string();
  scene.log_name = r.string();
  scene.map_name = r.string();
  // Checked here, not only on import: a store edited by hand must not make a name a path.
  if (!maps::is_valid_map_name(scene.map_name)) {
    const bool named = context.find(scene.token) != std::string::npos;
    throw InputError((named ? context : context + ": scene " + scene.token) + ": map_name: \"" +
                     scene.map_name + "\" is not a map name (" + maps::kMapNameRule + ")");
  }
  scene.ego_vehicle_id = r.string();
  scene.t0_us = r.signed_varint();
  if (scene.t0_us < 0 || scene.t0_us > kMaxT0_us) r.fail("t0_us out of range");
  const std::uint8_t command = r.byte();
  if (command > static_cast<std::uint8_t>(DrivingCommand::kUnknown)) r.fail("bad driving command");
  scene.driving_command = static_cast<DrivingCommand>(command);
  read_ego_samples(r, scene.ego);
  scene.objects.resize(r.count("object"));
  for (ObjectTrack& track : scene.objects) {
    track.token = r.string();
    const std::uint8_t type = r.byte();
    if (type >= static_cast<std::uint8_t>(ObjectType::kNumTypes)) r.fail("bad object type");
    track.type = static_cast<ObjectType>(type);
    track.length = r.raw_double();
    track.width = r.raw_double();
    track.height = r.raw_double();
    const auto present = r.bits();
    for (std::size_t i = 0; i < kNumSamples; ++i) track.samples[i].present = present[i];
    read_object_samples(r, track.samples);
  }
  scene.traffic_lights.resize(r.count("traffic light"));
  for (TrafficLightTrack& tl : scene.traffic_lights) {
    tl.lane_connector_id = r.string();
    tl.red = r.bits();
  }
  scene.route_roadblock_ids = r.strings();
  scene.ego_at_t0 = read_vehicle(r, version);
  scene.vehicles_at_t0.resize(r.count("vehicle"));
  for (VehicleAtT0& v : scene.vehicles_at_t0) v = read_vehicle(r, version);
  if (version >= 2) {
    scene.pedestrians_at_t0.resize(r.count("pedestrian"));
    for (PedestrianAtT0& p : scene.pedestrians_at_t0) p = read_pedestrian(r);
  }
  if (!r.at_end()) r.fail("trailing bytes");
  return scene;
}

std::string scene_content_hash(const Scene& scene) {
  return sim::sha256_hex(encode_scene(scene));
}

double quantise_position(double v) {
  return quantise(v, kPositionScale);
}

double quantise_heading_angle(double heading_rad) {
  return quantise_heading(heading_rad);
}

double quantise_rate(double v) {
  return quantise(v, kRateScale);
}

void quantise_for_storage(Scene& scene) {
  for (EgoSample& e : scene.ego) {
    e.x = quantise(e.x, kPositionScale);
    e.y = quantise(e.y, kPositionScale);
    e.heading = quantise_heading(e.heading);
    e.vx = quantise(e.vx, kRateScale);
    e.vy = quantise(e.vy, kRateScale);
    e.ax = quantise(e.ax, kRateScale);
    e.ay = quantise(e.ay, kRateScale);
  }
  for (ObjectTrack& track : scene.objects) {
    for (ObjectSample& s : track.samples) {
      if (!s.present) {
        s = ObjectSample{};
        continue;
      }
      s.x = quantise(s.x, kPositionScale);
      s.y = quantise(s.y, kPositionScale);
      s.heading = quantise_heading(s.heading);
      s.vx = quantise(s.vx, kRateScale);
      s.vy = quantise(s.vy, kRateScale);
    }
  }
  const auto vehicle = [](VehicleAtT0& v) {
    v.lane_position_m = quantise(v.lane_position_m, kPositionScale);
    v.speed_mps = quantise(v.speed_mps, kRateScale);
    if (v.parking) v.parking->end_position_m = quantise(v.parking->end_position_m, kPositionScale);
  };
  vehicle(scene.ego_at_t0);
  for (VehicleAtT0& v : scene.vehicles_at_t0) vehicle(v);
  for (PedestrianAtT0& p : scene.pedestrians_at_t0) {
    p.edge_position_m = quantise(p.edge_position_m, kPositionScale);
    p.speed_mps = quantise(p.speed_mps, kRateScale);
  }
}

void validate_scene(const Scene& scene, const std::string& context) {
  const std::string where = context + " (scene " + scene.token + ")";
  const auto fail = [&](const std::string& field, const std::string& what) {
    throw InputError(where + ": " + field + ": " + what);
  };
  const auto finite = [&](double v, const std::string& field) {
    if (!std::isfinite(v)) fail(field, "not a finite number");
  };
  if (!is_valid_token(scene.token)) {
    throw InputError(context + ": token: \"" + scene.token +
                     "\" is not 16 lowercase hex characters");
  }
  if (scene.log_name.empty()) fail("log_name", "empty");
  if (!maps::is_valid_map_name(scene.map_name)) {
    fail("map_name", "\"" + scene.map_name + "\" is not a map name (" + maps::kMapNameRule + ")");
  }
  if (scene.t0_us < 0 || scene.t0_us > kMaxT0_us) {
    fail("t0_us",
         std::to_string(scene.t0_us) + " is out of range (0 to " + std::to_string(kMaxT0_us) + ")");
  }
  if (scene.route_roadblock_ids.empty()) fail("route_roadblock_ids", "empty route");
  for (std::size_t i = 0; i < kNumSamples; ++i) {
    const EgoSample& e = scene.ego[i];
    const std::string p = "ego[" + std::to_string(i) + "].";
    finite(e.x, p + "x");
    finite(e.y, p + "y");
    finite(e.heading, p + "heading");
    finite(e.vx, p + "vx");
    finite(e.vy, p + "vy");
    finite(e.ax, p + "ax");
    finite(e.ay, p + "ay");
  }
  std::set<std::string_view> tokens;
  for (std::size_t t = 0; t < scene.objects.size(); ++t) {
    const ObjectTrack& track = scene.objects[t];
    const std::string p = "objects[" + std::to_string(t) + "]";
    if (track.token.empty()) fail(p + ".token", "empty");
    if (!tokens.insert(track.token).second) fail(p + ".token", "duplicate \"" + track.token + "\"");
    if (!(track.length > 0.0) || !std::isfinite(track.length)) fail(p + ".length", "not > 0");
    if (!(track.width > 0.0) || !std::isfinite(track.width)) fail(p + ".width", "not > 0");
    if (!(track.height >= 0.0) || !std::isfinite(track.height)) fail(p + ".height", "not >= 0");
    bool any = false;
    for (std::size_t i = 0; i < kNumSamples; ++i) {
      const ObjectSample& s = track.samples[i];
      if (!s.present) continue;
      any = true;
      const std::string q = p + ".samples[" + std::to_string(i) + "].";
      finite(s.x, q + "x");
      finite(s.y, q + "y");
      finite(s.heading, q + "heading");
      finite(s.vx, q + "vx");
      finite(s.vy, q + "vy");
    }
    if (!any) fail(p, "present at no sample");
  }
  for (std::size_t t = 0; t < scene.traffic_lights.size(); ++t) {
    if (scene.traffic_lights[t].lane_connector_id.empty()) {
      fail("traffic_lights[" + std::to_string(t) + "].lane_connector_id", "empty");
    }
  }
  const auto vehicle = [&](const VehicleAtT0& v, const std::string& p) {
    finite(v.lane_position_m, p + ".lane_position_m");
    finite(v.speed_mps, p + ".speed_mps");
    if (v.parking) {
      finite(v.parking->end_position_m, p + ".parking.end_position_m");
      if (v.parking->lane_id.empty()) fail(p + ".parking.lane_id", "empty");
    }
  };
  vehicle(scene.ego_at_t0, "ego_at_t0");
  for (std::size_t i = 0; i < scene.vehicles_at_t0.size(); ++i) {
    vehicle(scene.vehicles_at_t0[i], "vehicles_at_t0[" + std::to_string(i) + "]");
  }
  for (std::size_t i = 0; i < scene.pedestrians_at_t0.size(); ++i) {
    const PedestrianAtT0& ped = scene.pedestrians_at_t0[i];
    const std::string p = "pedestrians_at_t0[" + std::to_string(i) + "]";
    finite(ped.edge_position_m, p + ".edge_position_m");
    finite(ped.speed_mps, p + ".speed_mps");
    if (ped.edge_id.empty()) fail(p + ".edge_id", "empty");
  }
}

}  // namespace s2sim::scenarios
