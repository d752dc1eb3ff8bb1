#include "s2sim/scenarios/demand.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <optional>
#include <set>
#include <sstream>

#include <s2sim/maps/centreline.h>

namespace s2sim::scenarios {
namespace {

// SplitMix64: tiny, and unlike std::uniform_*_distribution it gives the same numbers with every
// standard library.
class Random {
 public:
  explicit Random(std::uint64_t seed)
      : state_(seed * 0x9e3779b97f4a7c15ull + 0x632be59bd9b4e019ull) {}
  std::uint64_t next() {
    std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
  }
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  std::size_t index(std::size_t n) { return static_cast<std::size_t>(next() % n); }
  bool chance(double p) { return uniform() < p; }

 private:
  std::uint64_t state_;
};

std::string fixed(double v, int digits = 2) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", digits, v);
  return buffer;
}

struct DriverVariant {
  const char* suffix;
  double probability;
  const char* imperfect;  // background traffic: SUMO's default Krauss model with dawdling
  const char* smooth;     // Pacificas (the egos): IDM, continuous acceleration
};
// Drivers differ in dawdling (sigma, Krauss only), headway (tau), speed-limit compliance
// (speedFactor) and lane-change eagerness. Pacificas, any of which can be a scene's "human", drive
// SUMO's IDM car-following model like the professional drivers of NAVSIM's logs: Krauss dawdles
// anew at every 0.1 s step and switches between full throttle and braking, which gave the logged
// human a jerk far above NAVSIM's comfort bounds in about 30 % of scenes (docs/results.md).
constexpr DriverVariant kDrivers[] = {
    {"calm", 0.3,
     "sigma=\"0.2\" speedFactor=\"normc(0.92,0.05,0.75,1.05)\" lcSpeedGain=\"0.5\" "
     "lcCooperative=\"1.0\"",
     "carFollowModel=\"IDM\" tau=\"1.3\" speedFactor=\"normc(0.92,0.05,0.75,1.05)\" "
     "lcSpeedGain=\"0.5\" lcCooperative=\"1.0\""},
    {"normal", 0.5, "sigma=\"0.5\" speedFactor=\"normc(1.0,0.08,0.8,1.2)\" lcSpeedGain=\"1.0\"",
     "carFollowModel=\"IDM\" speedFactor=\"normc(1.0,0.08,0.8,1.2)\" lcSpeedGain=\"1.0\""},
    {"aggressive", 0.2,
     "sigma=\"0.7\" speedFactor=\"normc(1.12,0.08,0.95,1.35)\" lcSpeedGain=\"2.0\" "
     "lcAssertive=\"1.5\" minGap=\"1.5\" tau=\"0.8\"",
     "carFollowModel=\"IDM\" speedFactor=\"normc(1.12,0.08,0.95,1.35)\" lcSpeedGain=\"2.0\" "
     "lcAssertive=\"1.5\" minGap=\"1.5\" tau=\"0.8\""},
};

// Lateral motion under SUMO's sublane model (traffic_run.h): at most 1 m/s sideways (SUMO's
// default; a 3.2 m lane change takes about 4 s, as human lane changes do), never while standing
// (SUMO's default lets a stopped vehicle slide sideways at full lateral speed) and at most a
// quarter of the forward speed, so the direction of motion stays within 14 degrees of the lane.
constexpr const char* kLateralMotion =
    "maxSpeedLat=\"1.0\" lcMaxSpeedLatStanding=\"0\" lcMaxSpeedLatFactor=\"0.25\"";
// Pacificas accelerate and brake within NAVSIM's comfort bounds (+2.4 / -4.05 m/s^2): SUMO's
// passenger defaults (accel 2.6, decel 4.5) were the human's most common comfort failure once
// lane changes were smooth.
constexpr const char* kPacificaLongitudinal = "accel=\"2.0\" decel=\"3.5\"";

const char* pick_driver(Random& rng) {
  const double u = rng.uniform();
  double acc = 0.0;
  for (const auto& d : kDrivers) {
    acc += d.probability;
    if (u < acc) return d.suffix;
  }
  return kDrivers[1].suffix;
}

constexpr double kFocusRadius_m = 450.0;
constexpr double kFocusLaneKm = 40.0;

struct Entry {
  double depart = 0.0;
  std::string xml;
};

}  // namespace

const std::vector<VehicleTypeSpec>& vehicle_type_catalogue() {
  static const std::vector<VehicleTypeSpec> catalogue = {
      {"pacifica", "passenger", ObjectType::kVehicle, 5.176, 2.297, 1.777},
      {"car_small", "passenger", ObjectType::kVehicle, 3.8, 1.7, 1.45},
      {"car_mid", "passenger", ObjectType::kVehicle, 4.6, 1.85, 1.5},
      {"car_large", "passenger", ObjectType::kVehicle, 5.0, 2.0, 1.8},
      {"van", "delivery", ObjectType::kVehicle, 5.6, 2.1, 2.5},
      {"truck", "truck", ObjectType::kVehicle, 9.5, 2.5, 3.4},
      {"bus", "bus", ObjectType::kVehicle, 12.0, 2.55, 3.1},
      {"bicycle", "bicycle", ObjectType::kBicycle, 1.8, 0.65, 1.7},
      {"pedestrian", "pedestrian", ObjectType::kPedestrian, 0.5, 0.6, 1.75},
  };
  return catalogue;
}

const VehicleTypeSpec* find_vehicle_type(const std::string& sumo_type_id) {
  const std::string base = sumo_type_id.substr(0, sumo_type_id.find('.'));
  for (const auto& spec : vehicle_type_catalogue()) {
    if (spec.id == base) return &spec;
  }
  return nullptr;
}

bool is_pacifica_type(const std::string& sumo_type_id) {
  return sumo_type_id == "pacifica" || sumo_type_id.rfind("pacifica.", 0) == 0;
}

sim::Pose2 lane_pose_at(const maps::Lane& lane, double s_m, double lateral_m) {
  const maps::Centreline centreline(lane.centreline);
  const sim::Pose2 p = centreline.pose_at(s_m);
  return {p.x - lateral_m * std::sin(p.heading), p.y + lateral_m * std::cos(p.heading), p.heading};
}

Demand generate_demand(const maps::Map& map, const DemandSettings& settings, std::uint64_t seed,
                       double duration_s) {
  Random rng(seed);
  Demand demand;
  const auto& lanes = map.lanes();
  const auto& roadblocks = map.roadblocks();
  const auto start_of = [&](const maps::Roadblock& rb) {
    return lanes[rb.lanes.front()].centreline.front();
  };

  // Normal roadblocks with a lane that admits passenger cars: trip ends, and where parked
  // vehicles and obstacles go.
  std::vector<std::size_t> all_car_edges;
  for (std::size_t r = 0; r < roadblocks.size(); ++r) {
    const maps::Roadblock& rb = roadblocks[r];
    if (rb.is_connector || rb.lanes.empty()) continue;
    if (std::any_of(rb.lanes.begin(), rb.lanes.end(),
                    [&](std::uint32_t l) { return lanes[l].allows_passenger; })) {
      all_car_edges.push_back(r);
    }
  }

  // A large network gets a focus area per log: trips start and end within kFocusRadius_m of a
  // random point, so traffic is as dense as on a small map and different logs cover different
  // districts (a NAVSIM log, too, is one drive through one part of a city). Large = more lane
  // length than the density cap fills; long thin maps (a highway) are not large.
  double network_lane_km = 0.0;
  for (const std::size_t r : all_car_edges) {
    for (const std::uint32_t l : roadblocks[r].lanes) {
      if (lanes[l].allows_passenger) network_lane_km += lanes[l].length_m / 1000.0;
    }
  }
  std::optional<sim::Point2> focus;
  if (network_lane_km > kFocusLaneKm && !all_car_edges.empty()) {
    focus = start_of(roadblocks[all_car_edges[rng.index(all_car_edges.size())]]);
  }
  const auto in_focus = [&](const sim::Point2& p) {
    return !focus || std::hypot(p.x - focus->x, p.y - focus->y) <= kFocusRadius_m;
  };

  // Candidate roadblocks per mode.
  std::vector<std::size_t> car_edges, bike_edges;
  double lane_km = 0.0;
  for (const std::size_t r : all_car_edges) {
    const maps::Roadblock& rb = roadblocks[r];
    if (!in_focus(start_of(rb))) continue;
    bool bike = false;
    for (const std::uint32_t l : rb.lanes) {
      bike = bike || lanes[l].allows_bicycle;
      if (lanes[l].allows_passenger) lane_km += lanes[l].length_m / 1000.0;
    }
    car_edges.push_back(r);
    if (bike) bike_edges.push_back(r);
  }
  // Pedestrians walk on sidewalks: walkway objects that are sidewalk lanes ("<edge>_<index>").
  struct WalkEdge {
    std::string id;
    sim::Point2 start;
  };
  std::vector<WalkEdge> walk_edges;
  {
    std::set<std::string> seen;
    for (const maps::AreaObject& w : map.walkways()) {
      const auto cut = w.id.rfind('_');
      if (w.id.starts_with(':') || cut == std::string::npos || w.polygons.empty()) continue;
      const sim::Point2 p = map.polygons()[w.polygons.front()].ring.front();
      if (!in_focus(p)) continue;
      std::string edge = w.id.substr(0, cut);
      if (seen.insert(edge).second) walk_edges.push_back({std::move(edge), p});
    }
  }
  if (walk_edges.empty()) {
    for (const std::size_t r : car_edges) walk_edges.push_back({roadblocks[r].id, {}});
  }

  std::ostringstream types;
  for (const VehicleTypeSpec& spec : vehicle_type_catalogue()) {
    if (spec.object_type == ObjectType::kPedestrian) {
      types << "  <vType id=\"" << spec.id << "\" vClass=\"pedestrian\" length=\""
            << fixed(spec.length_m, 3) << "\" width=\"" << fixed(spec.width_m, 3) << "\" height=\""
            << fixed(spec.height_m, 3) << "\" speedFactor=\"normc(1.0,0.15,0.6,1.5)\"/>\n";
      continue;
    }
    for (const auto& driver : kDrivers) {
      types << "  <vType id=\"" << spec.id << "." << driver.suffix << "\" vClass=\"" << spec.vclass
            << "\" length=\"" << fixed(spec.length_m, 3) << "\" width=\"" << fixed(spec.width_m, 3)
            << "\" height=\"" << fixed(spec.height_m, 3) << "\" "
            << (is_pacifica_type(spec.id) ? driver.smooth : driver.imperfect) << " "
            << kLateralMotion << (is_pacifica_type(spec.id) ? " " : "")
            << (is_pacifica_type(spec.id) ? kPacificaLongitudinal : "") << "/>\n";
    }
  }

  std::vector<Entry> entries;
  const double last_departure = std::max(1.0, duration_s - 20.0);
  const auto depart_time = [&] { return std::round(rng.uniform(0.0, last_departure) * 10) / 10; };
  // Trips between roadblocks far enough apart that most vehicles drive several blocks.
  const auto pick_trip = [&](const std::vector<std::size_t>& edges, std::size_t& from,
                             std::size_t& to) {
    from = edges[rng.index(edges.size())];
    to = from;
    for (int attempt = 0; attempt < 8 && (to == from || attempt < 2); ++attempt) {
      to = edges[rng.index(edges.size())];
      const sim::Point2 a = start_of(roadblocks[from]);
      const sim::Point2 c = start_of(roadblocks[to]);
      if (to != from && std::hypot(a.x - c.x, a.y - c.y) > 150.0) break;
    }
    return to != from;
  };

  if (car_edges.size() >= 2) {
    const double per_hour = settings.vehicles_per_hour > 0.0 ? settings.vehicles_per_hour
                                                             : std::min(7200.0, 300.0 * lane_km);
    const int count = static_cast<int>(std::lround(per_hour * duration_s / 3600.0));
    // Shares of the non-Pacifica motor vehicles.
    constexpr std::pair<const char*, double> kMix[] = {{"car_small", 0.25}, {"car_mid", 0.35},
                                                       {"car_large", 0.2},  {"van", 0.1},
                                                       {"truck", 0.06},     {"bus", 0.04}};
    for (int i = 0; i < count; ++i) {
      std::size_t from = 0, to = 0;
      if (!pick_trip(car_edges, from, to)) continue;
      std::string type = "pacifica";
      if (!rng.chance(settings.pacifica_share)) {
        double u = rng.uniform(), acc = 0.0;
        for (const auto& [name, share] : kMix) {
          acc += share;
          type = name;
          if (u < acc) break;
        }
      }
      const double depart = depart_time();
      const std::string prefix = type == "pacifica" ? "ego" : "veh";
      entries.push_back({depart, "  <trip id=\"" + prefix + "." + std::to_string(i) + "\" type=\"" +
                                     type + "." + pick_driver(rng) + "\" depart=\"" +
                                     fixed(depart, 1) + "\" from=\"" + roadblocks[from].id +
                                     "\" to=\"" + roadblocks[to].id +
                                     "\" departLane=\"best\" departSpeed=\"max\"/>\n"});
    }
  }
  if (bike_edges.size() >= 2) {
    const int count =
        static_cast<int>(std::lround(settings.bicycles_per_hour * duration_s / 3600.0));
    for (int i = 0; i < count; ++i) {
      std::size_t from = 0, to = 0;
      if (!pick_trip(bike_edges, from, to)) continue;
      const double depart = depart_time();
      entries.push_back({depart, "  <trip id=\"bike." + std::to_string(i) + "\" type=\"bicycle." +
                                     pick_driver(rng) + "\" depart=\"" + fixed(depart, 1) +
                                     "\" from=\"" + roadblocks[from].id + "\" to=\"" +
                                     roadblocks[to].id + "\"/>\n"});
    }
  }
  if (walk_edges.size() >= 2) {
    const int count =
        static_cast<int>(std::lround(settings.pedestrians_per_hour * duration_s / 3600.0));
    for (int i = 0; i < count; ++i) {
      const WalkEdge& from = walk_edges[rng.index(walk_edges.size())];
      const WalkEdge& to = walk_edges[rng.index(walk_edges.size())];
      if (&from == &to) continue;
      demand.walks.push_back({"ped." + std::to_string(i), depart_time(), from.id, to.id});
    }
  }

  // Lanes for parking and obstacles: the rightmost car lane of a long enough roadblock.
  std::vector<std::uint32_t> long_car_lanes;
  for (const std::size_t r : car_edges) {
    for (const std::uint32_t l : roadblocks[r].lanes) {
      if (lanes[l].allows_passenger && lanes[l].length_m >= 60.0) {
        long_car_lanes.push_back(l);
        break;
      }
    }
  }
  std::set<std::uint32_t> used_roadblocks;

  // Parked vehicles stay parked for the whole log: in a car park of the map (a SUMO parking
  // area; they start in it) while one has room, else at the roadside (they drive a few metres
  // and stop off the lane).
  std::vector<int> room;
  for (const maps::AreaObject& c : map.carparks()) room.push_back(c.lane >= 0 ? c.capacity : 0);
  for (int i = 0; i < settings.parked_vehicles; ++i) {
    const char* type = i % 3 == 0 ? "van" : (i % 3 == 1 ? "car_mid" : "car_small");
    const std::string head = "  <vehicle id=\"parked." + std::to_string(i) + "\" type=\"" + type +
                             ".calm\" depart=\"0.0\" ";
    std::vector<std::size_t> open;
    for (std::size_t c = 0; c < room.size(); ++c) {
      if (room[c] > 0) open.push_back(c);
    }
    if (!open.empty()) {
      const std::size_t c = open[rng.index(open.size())];
      --room[c];
      const maps::AreaObject& carpark = map.carparks()[c];
      const maps::Lane& lane = lanes[static_cast<std::size_t>(carpark.lane)];
      entries.push_back({0.0, head + "departPos=\"stop\" departLane=\"" +
                                  std::to_string(lane.sumo_index) + "\"><route edges=\"" +
                                  roadblocks[lane.roadblock].id + "\"/><stop parkingArea=\"" +
                                  carpark.id + "\" duration=\"1000000\"/></vehicle>\n"});
      continue;
    }
    if (long_car_lanes.empty()) break;
    const maps::Lane& lane = lanes[long_car_lanes[rng.index(long_car_lanes.size())]];
    const double pos = std::round(rng.uniform(20.0, lane.length_m - 20.0) * 10) / 10;
    entries.push_back({0.0, head + "departPos=\"" + fixed(pos - 8.0, 1) + "\" departLane=\"" +
                                std::to_string(lane.sumo_index) + "\"><route edges=\"" +
                                roadblocks[lane.roadblock].id + "\"/><stop lane=\"" + lane.id +
                                "\" endPos=\"" + fixed(pos, 1) +
                                "\" parking=\"true\" duration=\"1000000\"/></vehicle>\n"});
  }
  // SUMO needs the parking areas' definitions when a vehicle parks in one.
  for (std::size_t c = 0; c < room.size(); ++c) {
    const maps::AreaObject& carpark = map.carparks()[c];
    if (carpark.lane >= 0 && room[c] < carpark.capacity) {
      demand.additional_files = map.data().additional_files;
      break;
    }
  }

  // The roadblocks a lane leads to (through its connectors).
  const auto downstream = [&](std::uint32_t lane) {
    std::set<std::uint32_t> out;
    std::vector<std::uint32_t> stack(lanes[lane].successors.begin(), lanes[lane].successors.end());
    for (int guard = 0; !stack.empty() && guard < 256; ++guard) {
      const std::uint32_t l = stack.back();
      stack.pop_back();
      if (!lanes[l].is_connector) {
        out.insert(lanes[l].roadblock);
      } else {
        stack.insert(stack.end(), lanes[l].successors.begin(), lanes[l].successors.end());
      }
    }
    return out;
  };

  // Construction zones: close one lane of a multi-lane roadblock whose other lanes reach every
  // roadblock the closed lane reaches, mark it with a barrier, a sign and a line of cones.
  int closed = 0;
  for (int attempt = 0; attempt < 50 && closed < settings.closed_lanes && !car_edges.empty();
       ++attempt) {
    const maps::Roadblock& rb = roadblocks[car_edges[rng.index(car_edges.size())]];
    std::vector<std::uint32_t> car_lanes;
    for (const std::uint32_t l : rb.lanes) {
      if (lanes[l].allows_passenger) car_lanes.push_back(l);
    }
    if (car_lanes.size() < 2 || used_roadblocks.count(lanes[car_lanes[0]].roadblock)) continue;
    const std::uint32_t victim = car_lanes[rng.index(car_lanes.size())];
    const double len = lanes[victim].length_m;
    if (len < 60.0) continue;
    std::set<std::uint32_t> reach_victim, reach_others;
    for (const std::uint32_t l : car_lanes) {
      const std::set<std::uint32_t> reach = downstream(l);
      (l == victim ? reach_victim : reach_others).insert(reach.begin(), reach.end());
    }
    if (!std::includes(reach_others.begin(), reach_others.end(), reach_victim.begin(),
                       reach_victim.end())) {
      continue;
    }
    used_roadblocks.insert(lanes[victim].roadblock);
    const maps::Lane& lane = lanes[victim];
    const std::string zone = "static.zone" + std::to_string(closed);
    const double start = std::min(15.0, len / 4);
    const double end = len - std::min(15.0, len / 4);
    sim::Pose2 p = lane_pose_at(lane, start);
    demand.static_obstacles.push_back(
        {zone + ".barrier",
         ObjectType::kBarrier,
         {p.x, p.y, sim::normalize_angle(p.heading + std::numbers::pi / 2)},
         std::min(2.5, lane.width_m - 0.4),
         0.4,
         1.0});
    p = lane_pose_at(lane, std::max(0.0, start - 6.0), -lane.width_m / 2 + 0.3);
    demand.static_obstacles.push_back({zone + ".sign", ObjectType::kCzoneSign, p, 0.3, 0.7, 1.5});
    int cone = 0;
    for (double s = start + 6.0; s < end && cone < 12; s += 8.0, ++cone) {
      demand.static_obstacles.push_back({zone + ".cone" + std::to_string(cone),
                                         ObjectType::kTrafficCone, lane_pose_at(lane, s), 0.4, 0.4,
                                         0.7});
    }
    demand.closed_lanes.push_back(lane.id);
    ++closed;
  }

  // Road-edge objects: on the right edge line of the rightmost car lane, half on the road.
  for (int i = 0; i < settings.roadside_objects && !long_car_lanes.empty(); ++i) {
    const maps::Lane& lane = lanes[long_car_lanes[rng.index(long_car_lanes.size())]];
    if (used_roadblocks.count(lane.roadblock)) continue;
    const double s = rng.uniform(10.0, lane.length_m - 10.0);
    const double u = rng.uniform();
    StaticObstacle o;
    o.id = "static.edge" + std::to_string(i);
    if (u < 0.4) {
      o.type = ObjectType::kTrafficCone;
      o.length_m = o.width_m = 0.4;
      o.height_m = 0.7;
    } else if (u < 0.6) {
      o.type = ObjectType::kBarrier;
      o.length_m = 2.0;
      o.width_m = 0.4;
      o.height_m = 1.0;
    } else if (u < 0.8) {
      o.type = ObjectType::kCzoneSign;
      o.length_m = 0.3;
      o.width_m = 0.7;
      o.height_m = 1.5;
    } else {
      o.type = ObjectType::kGenericObject;
      o.length_m = 1.0;
      o.width_m = 0.8;
      o.height_m = 0.8;
    }
    o.centre = lane_pose_at(lane, s, -lane.width_m / 2.0);
    demand.static_obstacles.push_back(o);
  }

  std::stable_sort(entries.begin(), entries.end(),
                   [](const Entry& a, const Entry& b) { return a.depart < b.depart; });
  std::stable_sort(
      demand.walks.begin(), demand.walks.end(),
      [](const PedestrianWalk& a, const PedestrianWalk& b) { return a.depart_s < b.depart_s; });
  std::ostringstream xml;
  xml << "<routes>\n" << types.str();
  for (const Entry& e : entries) xml << e.xml;
  xml << "</routes>\n";
  demand.routes_xml = xml.str();
  return demand;
}

}  // namespace s2sim::scenarios
