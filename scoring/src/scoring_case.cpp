#include "s2sim/scoring/scoring_case.h"

#include <cmath>
#include <unordered_set>

#include "s2sim/sim/input_error.h"
#include "s2sim/sim/json_input.h"

namespace s2sim::scoring {
namespace {

namespace ji = json_input;
using nlohmann::json;

constexpr int kNumFrames = 51;
constexpr int kNumRedLightSteps = 41;
constexpr int kNumReferencePoses = 41;

std::string at(const std::string& path, std::size_t i) {
  return path + "[" + std::to_string(i) + "]";
}

double number(const json& object, const char* key, const std::string& path) {
  return ji::finite_number(ji::field(object, key, path), path + "." + key);
}

sim::Point2 point(const json& value, const std::string& path) {
  const auto v = ji::finite_numbers(value, path, 2);
  return {v[0], v[1]};
}

std::vector<sim::Point2> points(const json& value, const std::string& path, std::size_t min_count) {
  ji::array_value(value, path);
  if (value.size() < min_count) {
    throw InputError(path + ": needs at least " + std::to_string(min_count) + " points, got " +
                     std::to_string(value.size()));
  }
  std::vector<sim::Point2> out;
  out.reserve(value.size());
  for (std::size_t i = 0; i < value.size(); ++i) out.push_back(point(value[i], at(path, i)));
  return out;
}

sim::EgoState ego_state(const json& object, const std::string& path) {
  sim::EgoState s;
  s.x = number(object, "x", path);
  s.y = number(object, "y", path);
  s.heading = number(object, "heading", path);
  s.vx = number(object, "vx", path);
  s.vy = number(object, "vy", path);
  s.ax = number(object, "ax", path);
  s.ay = number(object, "ay", path);
  return s;
}

RelativeTrajectory trajectory(const json& object, const std::string& path) {
  RelativeTrajectory t;
  t.interval_s = number(object, "interval", path);
  if (!(t.interval_s > 0.0)) throw InputError(path + ".interval: must be positive");
  const std::string poses_path = path + ".poses";
  t.poses = ji::pose_list(ji::field(object, "poses", path), poses_path);
  if (t.poses.empty()) throw InputError(poses_path + ": needs at least 1 pose");
  return t;
}

DetectedObject box(const json& object, const std::string& path) {
  DetectedObject o;
  o.token = ji::string_value(ji::field(object, "token", path), path + ".token");
  if (o.token.empty()) throw InputError(path + ".token: empty");
  const std::string type = ji::string_value(ji::field(object, "type", path), path + ".type");
  const std::optional<ObjectType> parsed = parse_object_type(type);
  if (!parsed) {
    throw InputError(path + ".type: unknown object type '" + type +
                     "' (vehicle, pedestrian, bicycle, traffic_cone, barrier, czone_sign, "
                     "generic_object)");
  }
  o.type = *parsed;
  o.center = {number(object, "x", path), number(object, "y", path),
              number(object, "heading", path)};
  o.length_m = number(object, "length", path);
  o.width_m = number(object, "width", path);
  if (!(o.length_m > 0.0)) throw InputError(path + ".length: must be positive");
  if (!(o.width_m > 0.0)) throw InputError(path + ".width: must be positive");
  o.vx_mps = number(object, "vx", path);
  o.vy_mps = number(object, "vy", path);
  return o;
}

void read_map(const json& doc, ScoringContext& c) {
  const json& polygons =
      ji::array_value(ji::field(ji::field(doc, "map", ""), "polygons", "map"), "map.polygons");
  // Map objects are keyed by (layer, id), as nuPlan's map tables are: ids are unique only within
  // a layer (SUMO names an edge and the junction that splits it alike, e.g. `a0_a1.-40`). Polygons
  // with the same layer and id are the parts of one object.
  for (std::size_t i = 0; i < polygons.size(); ++i) {
    const std::string path = at("map.polygons", i);
    maps::MapPolygon p;
    p.id = ji::string_value(ji::field(polygons[i], "id", path), path + ".id");
    const std::string type = ji::string_value(ji::field(polygons[i], "type", path), path + ".type");
    // The five layers of NAVSIM's PDMDrivableMap; the map model knows more.
    const bool allowed =
        maps::parse_layer_name(type, p.layer) &&
        (p.layer == maps::MapLayer::kRoadblock || p.layer == maps::MapLayer::kLane ||
         p.layer == maps::MapLayer::kLaneConnector || p.layer == maps::MapLayer::kIntersection ||
         p.layer == maps::MapLayer::kCarparkArea);
    if (!allowed) {
      throw InputError(path + ".type: unknown polygon type '" + type +
                       "' (roadblock, lane, lane_connector, intersection, carpark_area)");
    }
    p.ring = points(ji::field(polygons[i], "points", path), path + ".points", 3);
    if (ji::has_field(polygons[i], "holes")) {
      const json& holes = ji::array_value(polygons[i]["holes"], path + ".holes");
      for (std::size_t h = 0; h < holes.size(); ++h) {
        p.holes.push_back(points(holes[h], at(path + ".holes", h), 3));
      }
    }
    c.map_polygons.push_back(std::move(p));
  }
}

void read_objects(const json& doc, ScoringContext& c) {
  const json& frames = ji::array_value(ji::field(doc, "objects", ""), "objects");
  if (frames.size() != kNumFrames) {
    throw InputError("objects: expected " + std::to_string(kNumFrames) +
                     " frames (t = 0 .. 5 s at 0.1 s), got " + std::to_string(frames.size()));
  }
  c.objects.resize(kNumFrames);
  for (std::size_t k = 0; k < frames.size(); ++k) {
    const std::string path = at("objects", k);
    const json& t_index = ji::field(frames[k], "t_index", path);
    if (!t_index.is_number_integer() ||
        t_index.get<std::int64_t>() != static_cast<std::int64_t>(k)) {
      throw InputError(path + ".t_index: expected " + std::to_string(k));
    }
    const json& boxes = ji::array_value(ji::field(frames[k], "boxes", path), path + ".boxes");
    std::unordered_set<std::string> tokens;
    for (std::size_t b = 0; b < boxes.size(); ++b) {
      DetectedObject o = box(boxes[b], at(path + ".boxes", b));
      if (!tokens.insert(o.token).second) {
        throw InputError(at(path + ".boxes", b) + ".token: '" + o.token +
                         "' appears twice in this frame");
      }
      c.objects[k].push_back(std::move(o));
    }
  }
}

void read_red_lights(const json& doc, ScoringContext& c) {
  const json& lights = ji::array_value(ji::field(doc, "red_lights", ""), "red_lights");
  std::unordered_set<std::string> connectors;
  for (const maps::MapPolygon& p : c.map_polygons) {
    if (p.layer == maps::MapLayer::kLaneConnector) connectors.insert(p.id);
  }
  c.red_lights.assign(kNumRedLightSteps, {});
  std::vector<bool> seen(kNumRedLightSteps, false);
  for (std::size_t i = 0; i < lights.size(); ++i) {
    const std::string path = at("red_lights", i);
    const json& t_index = ji::field(lights[i], "t_index", path);
    if (!t_index.is_number_integer() || t_index.get<std::int64_t>() < 0 ||
        t_index.get<std::int64_t>() >= kNumRedLightSteps) {
      throw InputError(path + ".t_index: expected an integer in 0 .. 40");
    }
    const auto k = static_cast<std::size_t>(t_index.get<std::int64_t>());
    if (seen[k]) throw InputError(path + ".t_index: step " + std::to_string(k) + " listed twice");
    seen[k] = true;
    const json& ids = ji::array_value(ji::field(lights[i], "lane_connector_ids", path),
                                      path + ".lane_connector_ids");
    for (std::size_t j = 0; j < ids.size(); ++j) {
      const std::string id_path = at(path + ".lane_connector_ids", j);
      std::string id = ji::string_value(ids[j], id_path);
      if (!connectors.contains(id)) {
        throw InputError(id_path + ": '" + id + "' is not a lane_connector polygon of the map");
      }
      c.red_lights[k].push_back(std::move(id));
    }
  }
}

ScoringCase parse(const json& doc) {
  ScoringCase sc;
  const std::string format = ji::string_value(ji::field(doc, "format", ""), "format");
  if (format != kScoringCaseFormat) {
    throw InputError("format: expected \"" + std::string(kScoringCaseFormat) + "\", got \"" +
                     format + "\"");
  }
  ScoringContext& c = sc.context;
  c.token = ji::string_value(ji::field(doc, "token", ""), "token");
  if (ji::has_field(doc, "name")) sc.name = ji::string_value(doc["name"], "name");

  const json& initial = ji::field(doc, "ego_initial", "");
  c.ego = ego_state(initial, "ego_initial");
  const json& ts = ji::field(initial, "timestamp_us", "ego_initial");
  if (!ts.is_number_integer() || ts.get<std::int64_t>() < 0) {
    throw InputError("ego_initial.timestamp_us: expected a non-negative integer");
  }
  c.timestamp_us = ts.get<std::int64_t>();

  const json& history = ji::array_value(ji::field(doc, "ego_history", ""), "ego_history");
  if (history.empty()) throw InputError("ego_history: needs at least 1 state");
  for (std::size_t i = 0; i < history.size(); ++i) {
    const std::string path = at("ego_history", i);
    const double t = number(history[i], "t", path);
    LoggedEgoState h{c.timestamp_us + std::llround(t * 1e6), ego_state(history[i], path)};
    if (!c.ego_history.empty() && h.timestamp_us <= c.ego_history.back().timestamp_us) {
      throw InputError(path + ".t: times must increase");
    }
    c.ego_history.push_back(h);
  }
  if (c.ego_history.back().timestamp_us != c.timestamp_us) {
    throw InputError(at("ego_history", history.size() - 1) + ".t: the last state must be at t = 0");
  }

  read_map(doc, c);
  const json& route = ji::array_value(ji::field(doc, "route_lane_ids", ""), "route_lane_ids");
  for (std::size_t i = 0; i < route.size(); ++i) {
    c.route_lane_ids.push_back(ji::string_value(route[i], at("route_lane_ids", i)));
  }
  c.centerline = points(ji::field(doc, "centerline", ""), "centerline", 2);
  read_objects(doc, c);
  read_red_lights(doc, c);

  c.pdm_closed_trajectory =
      ji::pose_list(ji::field(doc, "pdm_closed_trajectory", ""), "pdm_closed_trajectory");
  if (c.pdm_closed_trajectory.size() != kNumReferencePoses) {
    throw InputError("pdm_closed_trajectory: expected 41 poses (t0 .. t0 + 4 s at 0.1 s), got " +
                     std::to_string(c.pdm_closed_trajectory.size()));
  }
  sc.trajectory = trajectory(ji::field(doc, "trajectory", ""), "trajectory");
  c.human_trajectory = trajectory(ji::field(doc, "human_trajectory", ""), "human_trajectory");

  if (ji::has_field(doc, "expected")) {
    sc.expected = doc["expected"];
    if (!sc.expected.is_object()) throw InputError("expected: expected an object");
  }
  if (ji::has_field(doc, "fragile")) {
    if (!doc["fragile"].is_boolean()) throw InputError("fragile: expected true or false");
    sc.fragile = doc["fragile"].get<bool>();
  }
  if (ji::has_field(doc, "prepared_for")) {
    const std::string v = ji::string_value(doc["prepared_for"], "prepared_for");
    if (v == "navsim-v1") {
      sc.prepared_for = ScorerVersion::kNavsimV1;
    } else if (v == "navsim-v2") {
      sc.prepared_for = ScorerVersion::kNavsimV2;
    } else {
      throw InputError("prepared_for: expected \"navsim-v1\" or \"navsim-v2\", got \"" + v + "\"");
    }
  }
  if (ji::has_field(doc, "sensitive_metrics")) {
    const json& s = ji::array_value(doc["sensitive_metrics"], "sensitive_metrics");
    for (std::size_t i = 0; i < s.size(); ++i) {
      sc.sensitive_metrics.push_back(ji::string_value(s[i], at("sensitive_metrics", i)));
    }
  }
  return sc;
}

json pose_json(const sim::Pose2& p) {
  return json::array({p.x, p.y, p.heading});
}

json trajectory_json(const RelativeTrajectory& t) {
  json poses = json::array();
  for (const sim::Pose2& p : t.poses) poses.push_back(pose_json(p));
  return {{"interval", t.interval_s}, {"poses", poses}};
}

json state_json(const sim::EgoState& s) {
  return {{"x", s.x},   {"y", s.y},  {"heading", s.heading}, {"vx", s.vx}, {"vy", s.vy},
          {"ax", s.ax}, {"ay", s.ay}};
}

}  // namespace

ScoringCase parse_scoring_case(const json& document, const std::string& source) {
  try {
    ScoringCase sc = parse(document);
    sc.file = source;
    return sc;
  } catch (const InputError& e) {
    throw InputError(source + ": " + e.what());
  }
}

ScoringCase read_scoring_case(const std::string& file) {
  return parse_scoring_case(ji::parse_file(file), file);
}

json scoring_case_json(const ScoringContext& c, const RelativeTrajectory& trajectory,
                       const std::string& name, std::optional<ScorerVersion> prepared_for) {
  json doc;
  doc["format"] = kScoringCaseFormat;
  doc["token"] = c.token;
  if (!name.empty()) doc["name"] = name;
  if (prepared_for) {
    doc["prepared_for"] = *prepared_for == ScorerVersion::kNavsimV2 ? "navsim-v2" : "navsim-v1";
  }
  json initial = state_json(c.ego);
  initial["timestamp_us"] = c.timestamp_us;
  doc["ego_initial"] = initial;
  json history = json::array();
  for (const LoggedEgoState& h : c.ego_history) {
    json s = state_json(h.state);
    s["t"] = static_cast<double>(h.timestamp_us - c.timestamp_us) / 1e6;
    history.push_back(s);
  }
  doc["ego_history"] = history;
  json polygons = json::array();
  for (const maps::MapPolygon& p : c.map_polygons) {
    json pts = json::array();
    for (const sim::Point2& q : p.ring) pts.push_back(json::array({q.x, q.y}));
    json polygon = {
        {"id", p.id}, {"type", std::string(maps::layer_name(p.layer))}, {"points", pts}};
    if (!p.holes.empty()) {
      json holes = json::array();
      for (const auto& hole : p.holes) {
        json h = json::array();
        for (const sim::Point2& q : hole) h.push_back(json::array({q.x, q.y}));
        holes.push_back(h);
      }
      polygon["holes"] = holes;
    }
    polygons.push_back(polygon);
  }
  doc["map"] = {{"polygons", polygons}};
  doc["route_lane_ids"] = c.route_lane_ids;
  json centerline = json::array();
  for (const sim::Point2& q : c.centerline) centerline.push_back(json::array({q.x, q.y}));
  doc["centerline"] = centerline;
  json frames = json::array();
  for (std::size_t k = 0; k < c.objects.size(); ++k) {
    json boxes = json::array();
    for (const DetectedObject& o : c.objects[k]) {
      boxes.push_back({{"token", o.token},
                       {"type", std::string(object_type_name(o.type))},
                       {"x", o.center.x},
                       {"y", o.center.y},
                       {"heading", o.center.heading},
                       {"length", o.length_m},
                       {"width", o.width_m},
                       {"vx", o.vx_mps},
                       {"vy", o.vy_mps}});
    }
    frames.push_back({{"t_index", k}, {"boxes", boxes}});
  }
  doc["objects"] = frames;
  json lights = json::array();
  for (std::size_t k = 0; k < c.red_lights.size(); ++k) {
    if (!c.red_lights[k].empty())
      lights.push_back({{"t_index", k}, {"lane_connector_ids", c.red_lights[k]}});
  }
  doc["red_lights"] = lights;
  json reference = json::array();
  for (std::size_t k = 0; k < c.pdm_closed_trajectory.size() && k < kNumReferencePoses; ++k) {
    reference.push_back(pose_json(c.pdm_closed_trajectory[k]));
  }
  doc["pdm_closed_trajectory"] = reference;
  doc["trajectory"] = trajectory_json(trajectory);
  doc["human_trajectory"] = trajectory_json(c.human_trajectory);
  return doc;
}

}  // namespace s2sim::scoring
