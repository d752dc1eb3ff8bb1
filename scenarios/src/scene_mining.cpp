#include "s2sim/scenarios/scene_mining.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <unordered_map>

#include <s2sim/scenarios/driving_command.h>
#include <s2sim/scenarios/scene_codec.h>
#include <s2sim/scenarios/sumo_conversion.h>
#include <s2sim/sim/content_hash.h>
#include <s2sim/sim/input_error.h>
#include <s2sim/sim/vehicle_parameters.h>

namespace s2sim::scenarios {
namespace {

namespace conv = sumo_conversion;

constexpr int kSamplesBefore = kCurrentSample;                   // 15
constexpr int kSamplesAfter = kNumSamples - 1 - kCurrentSample;  // 50
constexpr int kHumanHorizonSamples = 40;                         // 4 s

double heading_at(const RecordedActor& a, int step) {
  return conv::heading_from_compass_deg(a.at(step).angle_deg);
}

// Central difference of the heading, one-sided where the track ends.
double yaw_rate_at(const RecordedActor& a, int step) {
  const int before = a.present_at(step - 1) ? step - 1 : step;
  const int after = a.present_at(step + 1) ? step + 1 : step;
  if (before == after) return 0.0;
  return sim::normalize_angle(heading_at(a, after) - heading_at(a, before)) /
         ((after - before) * kStepLength_s);
}

// The logged ego at `step`: rear axle, heading, ego-frame dynamics (unquantised).
EgoSample logged_ego_sample(const RecordedActor& ego, int step) {
  const ActorSample& s = ego.at(step);
  const double heading = heading_at(ego, step);
  const sim::Pose2 rear = conv::rear_axle_from_front_bumper({s.x, s.y}, heading);
  const auto d = conv::ego_frame_dynamics(s.speed_mps, s.acceleration_mps2, yaw_rate_at(ego, step));
  return {rear.x, rear.y, heading, d.vx, d.vy, d.ax, d.ay};
}

// A red signal for SUMO state characters r/R (red) and u (red-yellow: still stop).
bool is_red(char state) {
  return state == 'r' || state == 'R' || state == 'u';
}

// A signalised lane connector of the map (its id is the scorer's) and its light in the log.
struct SignalLink {
  std::uint32_t lane;
  std::size_t light;
  int link_index;
};

std::vector<SignalLink> signal_links(const RecordedLog& log, const maps::Map& map) {
  std::vector<SignalLink> links;
  for (std::uint32_t l = 0; l < map.lanes().size(); ++l) {
    const maps::Lane& lane = map.lanes()[l];
    if (!lane.is_connector || lane.traffic_light.empty() || lane.link_index < 0) continue;
    const auto tl =
        std::find_if(log.traffic_lights.begin(), log.traffic_lights.end(),
                     [&](const RecordedTrafficLight& t) { return t.id == lane.traffic_light; });
    if (tl == log.traffic_lights.end()) continue;
    links.push_back(
        {l, static_cast<std::size_t>(tl - log.traffic_lights.begin()), lane.link_index});
  }
  return links;
}

// Whether link `link` is red at `step` (false outside the recorded steps).
bool red_at(const RecordedLog& log, const SignalLink& link, int step) {
  const auto& states = log.traffic_lights[link.light].states;
  if (step < 1 || step > static_cast<int>(states.size())) return false;
  const std::string& state = states[static_cast<std::size_t>(step - 1)];
  return static_cast<std::size_t>(link.link_index) < state.size() &&
         is_red(state[static_cast<std::size_t>(link.link_index)]);
}

struct EgoFrame {
  double x, y, c, s, half;
  bool contains(double px, double py) const {
    const double dx = px - x, dy = py - y;
    return std::fabs(c * dx + s * dy) <= half && std::fabs(-s * dx + c * dy) <= half;
  }
};

const std::string& lane_name(const RecordedLog& log, std::int32_t lane) {
  static const std::string none;
  return lane >= 0 && static_cast<std::size_t>(lane) < log.lane_names.size()
             ? log.lane_names[static_cast<std::size_t>(lane)]
             : none;
}

std::vector<std::string> route_from(const RecordedActor& a, std::int32_t index) {
  const auto start = static_cast<std::size_t>(
      std::clamp<std::int32_t>(index, 0, static_cast<std::int32_t>(a.route.size())));
  return {a.route.begin() + static_cast<std::ptrdiff_t>(start), a.route.end()};
}

VehicleAtT0 vehicle_at(const RecordedLog& log, const RecordedActor& a, int step,
                       const std::string& token) {
  const ActorSample& s = a.at(step);
  VehicleAtT0 v{token,
                a.sumo_type,
                lane_name(log, s.lane),
                s.lane_position_m,
                s.speed_mps,
                route_from(a, s.route_index),
                std::nullopt};
  if (a.parking_stop) {
    v.parking = ParkingStop{a.parking_stop->lane, a.parking_stop->end_position_m,
                            a.parking_stop->parking_area, s.parked};
  }
  return v;
}

// Per sample of a person's track, the index into its walk of the first edge still ahead: its
// current edge, or on a crossing or walking area (not in the walk's edge list) the edge after the
// last walk edge it was on.
std::vector<std::size_t> walk_progress(const RecordedLog& log, const RecordedActor& a) {
  std::vector<std::size_t> out(a.samples.size(), 0);
  std::size_t last = a.route.size();  // the last walk edge seen; none yet
  for (std::size_t k = 0; k < a.samples.size(); ++k) {
    const std::string& edge = lane_name(log, a.samples[k].lane);
    const std::size_t from = last == a.route.size() ? 0 : last;
    const auto it =
        std::find(a.route.begin() + static_cast<std::ptrdiff_t>(from), a.route.end(), edge);
    if (it != a.route.end()) {
      last = static_cast<std::size_t>(it - a.route.begin());
      out[k] = last;
    } else {
      out[k] = last == a.route.size() ? 0 : last + 1;
    }
  }
  return out;
}

PedestrianAtT0 pedestrian_at(const RecordedLog& log, const RecordedActor& a,
                             const std::vector<std::size_t>& progress, int step) {
  const ActorSample& s = a.at(step);
  PedestrianAtT0 p{a.id, a.sumo_type, lane_name(log, s.lane), s.lane_position_m, s.speed_mps, {}};
  const std::size_t from =
      std::min(progress[static_cast<std::size_t>(step - a.first_step)], a.route.size());
  p.remaining_walk.assign(a.route.begin() + static_cast<std::ptrdiff_t>(from), a.route.end());
  return p;
}

}  // namespace

MiningCounts& MiningCounts::operator+=(const MiningCounts& o) {
  candidates += o.candidates;
  kept += o.kept;
  not_moving += o.not_moving;
  incident += o.incident;
  off_drivable += o.off_drivable;
  hits_static += o.hits_static;
  return *this;
}

std::string scene_token(const std::string& log_name, const std::string& ego_id,
                        std::int64_t t0_us) {
  return sim::sha256_hex(log_name + "|" + ego_id + "|" + std::to_string(t0_us)).substr(0, 16);
}

bool boxes_overlap(const sim::OrientedBox& a, const sim::OrientedBox& b) {
  const auto ca = a.corners();
  const auto cb = b.corners();
  for (const sim::OrientedBox* box : {&a, &b}) {
    const double h = box->center.heading;
    for (const auto& [ax, ay] :
         {std::pair{std::cos(h), std::sin(h)}, std::pair{-std::sin(h), std::cos(h)}}) {
      double amin = 1e300, amax = -1e300, bmin = 1e300, bmax = -1e300;
      for (const auto& p : ca) {
        const double d = p.x * ax + p.y * ay;
        amin = std::min(amin, d);
        amax = std::max(amax, d);
      }
      for (const auto& p : cb) {
        const double d = p.x * ax + p.y * ay;
        bmin = std::min(bmin, d);
        bmax = std::max(bmax, d);
      }
      if (amax < bmin || bmax < amin) return false;
    }
  }
  return true;
}

bool footprints_in_drivable_area(const maps::Map& map,
                                 std::span<const sim::Pose2> rear_axle_poses) {
  const sim::VehicleParameters pacifica = sim::pacifica_parameters();
  for (const sim::Pose2& pose : rear_axle_poses) {
    for (const sim::Point2& corner : sim::ego_footprint(pose, pacifica).corners) {
      if (!map.in_drivable_area(corner)) return false;
    }
  }
  return true;
}

namespace {

int spacing_steps(const MiningSettings& settings) {
  return std::max(
      5, 5 * static_cast<int>(std::lround(settings.scene_spacing_s / (5 * kStepLength_s))));
}

}  // namespace

std::int64_t burst_start_us(std::int64_t t0_us, const MiningSettings& settings) {
  const std::int64_t spacing_us = spacing_steps(settings) * kSampleInterval_us;
  return (t0_us / spacing_us) * spacing_us;
}

std::vector<Scene> mine_scenes(const RecordedLog& log, const maps::Map& map,
                               const MiningSettings& settings, MiningCounts* counts) {
  MiningCounts local;
  std::vector<Scene> scenes;
  const int spacing = spacing_steps(settings);
  const int burst = std::clamp(settings.burst_scenes, 1, spacing / 5);
  const sim::VehicleParameters pacifica = sim::pacifica_parameters();

  const std::vector<SignalLink> links = signal_links(log, map);

  std::unordered_map<const RecordedActor*, std::vector<std::size_t>> walks;
  // Box centres and headings of every actor at every step, computed once per log: each scene
  // tests every actor against its square.
  std::vector<std::vector<sim::Pose2>> box_centres(log.actors.size());
  for (std::size_t a = 0; a < log.actors.size(); ++a) {
    const RecordedActor& actor = log.actors[a];
    box_centres[a].reserve(actor.samples.size());
    for (std::size_t k = 0; k < actor.samples.size(); ++k) {
      const ActorSample& s = actor.samples[k];
      box_centres[a].push_back(conv::box_centre_from_front_bumper(
          {s.x, s.y}, conv::heading_from_compass_deg(s.angle_deg), actor.length_m));
    }
  }

  // Candidate egos in id order, so scenes come out in a deterministic order.
  std::vector<const RecordedActor*> egos;
  for (const RecordedActor& a : log.actors) {
    if (a.kind == ActorKind::kVehicle && is_pacifica_type(a.sumo_type)) egos.push_back(&a);
  }
  std::sort(egos.begin(), egos.end(),
            [](const RecordedActor* a, const RecordedActor* b) { return a->id < b->id; });

  for (const RecordedActor* ego : egos) {
    const int first = std::max(ego->first_step + kSamplesBefore,
                               static_cast<int>(std::lround(settings.warmup_s / kStepLength_s)));
    const int last = ego->first_step + static_cast<int>(ego->samples.size()) - 1 - kSamplesAfter;
    std::vector<int> t0s;
    for (int start = (first / spacing) * spacing; start <= last; start += spacing) {
      for (int k = 0; k < burst; ++k) {
        const int t0 = start + 5 * k;
        if (t0 >= first && t0 <= last) t0s.push_back(t0);
      }
    }
    for (const int t0 : t0s) {
      ++local.candidates;
      const int s0 = t0 - kSamplesBefore;
      const int s_end = t0 + kSamplesAfter;
      if (std::any_of(ego->incident_steps.begin(), ego->incident_steps.end(),
                      [&](int s) { return s >= s0 && s <= s_end; })) {
        ++local.incident;
        continue;
      }
      Scene scene;
      scene.log_name = log.log_name;
      scene.map_name = log.map_name;
      scene.ego_vehicle_id = ego->id;
      scene.t0_us = std::int64_t{t0} * kSampleInterval_us;
      scene.token = scene_token(log.log_name, ego->id, scene.t0_us);
      double travel = 0.0;
      for (int i = 0; i < kNumSamples; ++i) {
        const EgoSample e = logged_ego_sample(*ego, s0 + i);
        scene.ego[static_cast<std::size_t>(i)] = e;
        const sim::Point2 rear{e.x, e.y};
        if (i > 0) {
          const EgoSample& p = scene.ego[static_cast<std::size_t>(i - 1)];
          travel += std::hypot(rear.x - p.x, rear.y - p.y);
        }
      }
      if (travel < settings.min_ego_travel_m) {
        ++local.not_moving;
        continue;
      }
      std::vector<sim::Pose2> human;
      for (int i = kCurrentSample; i <= kCurrentSample + kHumanHorizonSamples; ++i) {
        human.push_back(ego_pose(scene, i));
      }
      if (!footprints_in_drivable_area(map, human)) {
        ++local.off_drivable;
        continue;
      }
      bool hits = false;
      for (const StaticObstacle& o : log.static_obstacles) {
        const sim::OrientedBox box{o.centre, o.length_m, o.width_m};
        for (const sim::Pose2& pose : human) {
          if (boxes_overlap(sim::ego_box(pose, pacifica), box)) hits = true;
        }
      }
      if (hits) {
        ++local.hits_static;
        continue;
      }

      const EgoSample& e0 = scene.ego[kCurrentSample];
      const EgoFrame square{e0.x, e0.y, std::cos(e0.heading), std::sin(e0.heading),
                            settings.square_half_size_m};
      for (const RecordedActor& other : log.actors) {
        if (&other == ego) continue;
        const int a_first = std::max(s0, other.first_step);
        const int a_last =
            std::min(s_end, other.first_step + static_cast<int>(other.samples.size()) - 1);
        if (a_first > a_last) continue;
        const std::vector<sim::Pose2>& centres =
            box_centres[static_cast<std::size_t>(&other - log.actors.data())];
        const auto centre_at = [&](int step) -> const sim::Pose2& {
          return centres[static_cast<std::size_t>(step - other.first_step)];
        };
        // In the square at t0 or at any later sample of the window.
        bool inside = false;
        for (int step = std::max(a_first, t0); step <= a_last && !inside; ++step) {
          inside = square.contains(centre_at(step).x, centre_at(step).y);
        }
        if (!inside) continue;
        ObjectTrack track;
        track.token = other.id;
        track.type = other.object_type;
        track.length = other.length_m;
        track.width = other.width_m;
        track.height = other.height_m;
        for (int step = a_first; step <= a_last; ++step) {
          const sim::Pose2& c = centre_at(step);
          const sim::Point2 v = conv::global_velocity(other.at(step).speed_mps, c.heading);
          track.samples[static_cast<std::size_t>(step - s0)] = {true,      c.x, c.y,
                                                                c.heading, v.x, v.y};
        }
        scene.objects.push_back(std::move(track));
        if (other.kind == ActorKind::kVehicle && other.present_at(t0)) {
          scene.vehicles_at_t0.push_back(vehicle_at(log, other, t0, other.id));
        }
        if (other.kind == ActorKind::kPerson && other.present_at(t0)) {
          auto [it, fresh] = walks.try_emplace(&other);
          if (fresh) it->second = walk_progress(log, other);
          scene.pedestrians_at_t0.push_back(pedestrian_at(log, other, it->second, t0));
        }
      }
      for (const StaticObstacle& o : log.static_obstacles) {
        if (!square.contains(o.centre.x, o.centre.y)) continue;
        ObjectTrack track;
        track.token = o.id;
        track.type = o.type;
        track.length = o.length_m;
        track.width = o.width_m;
        track.height = o.height_m;
        for (auto& s : track.samples) s = {true, o.centre.x, o.centre.y, o.centre.heading, 0, 0};
        scene.objects.push_back(std::move(track));
      }
      for (const SignalLink& link : links) {
        const maps::Lane& via = map.lanes()[link.lane];
        if (std::none_of(via.centreline.begin(), via.centreline.end(),
                         [&](const sim::Point2& p) { return square.contains(p.x, p.y); })) {
          continue;
        }
        TrafficLightTrack tl{via.id, {}};
        for (int i = 0; i < kNumSamples; ++i)
          tl.red[static_cast<std::size_t>(i)] = red_at(log, link, s0 + i);
        scene.traffic_lights.push_back(std::move(tl));
      }

      const ActorSample& first_sample = ego->at(s0);
      const std::vector<std::string> route = route_from(*ego, first_sample.route_index);
      scene.route_roadblock_ids = roadblocks_with_connectors(map, route);
      scene.ego_at_t0 = vehicle_at(log, *ego, t0, "ego");
      double distance_4s = 0.0;
      for (int i = kCurrentSample + 1; i <= kCurrentSample + kHumanHorizonSamples; ++i) {
        const EgoSample& a = scene.ego[static_cast<std::size_t>(i - 1)];
        const EgoSample& b = scene.ego[static_cast<std::size_t>(i)];
        distance_4s += std::hypot(b.x - a.x, b.y - a.y);
      }
      const double lookahead = command_lookahead_m(distance_4s);
      const auto events =
          route_events_ahead(map, scene.ego_at_t0.lane_id, scene.ego_at_t0.lane_position_m,
                             scene.ego_at_t0.remaining_route, lookahead + 1.0);
      scene.driving_command = driving_command_from_events(events, lookahead);
      if (scene.route_roadblock_ids.empty()) scene.route_roadblock_ids = route;
      quantise_for_storage(scene);
      scenes.push_back(std::move(scene));
      ++local.kept;
    }
  }
  if (counts) *counts += local;
  return scenes;
}

EpisodeLog cut_episode_log(const RecordedLog& log, const maps::Map& map,
                           const MiningSettings& settings, const std::string& ego_id,
                           std::int64_t t0_us, double horizon_s) {
  const auto ego_it = std::find_if(
      log.actors.begin(), log.actors.end(),
      [&](const RecordedActor& a) { return a.kind == ActorKind::kVehicle && a.id == ego_id; });
  const int t0 = static_cast<int>(t0_us / kSampleInterval_us);
  const int s0 = t0 - kSamplesBefore;
  if (ego_it == log.actors.end() || !ego_it->present_at(s0) ||
      !ego_it->present_at(t0 + kSamplesAfter)) {
    throw InputError(log.log_name + ": vehicle " + ego_id +
                     " is not in the log for the whole window of a scene at t0_us " +
                     std::to_string(t0_us));
  }
  const RecordedActor& ego = *ego_it;
  const int wanted_last = t0 + static_cast<int>(std::lround(horizon_s / kStepLength_s));
  const int s_last =
      std::max(t0 + kSamplesAfter,
               std::min(wanted_last, ego.first_step + static_cast<int>(ego.samples.size()) - 1));
  const int num_samples = s_last - s0 + 1;

  EpisodeLog episode;
  episode.scene_token = scene_token(log.log_name, ego.id, t0_us);
  std::vector<EgoFrame> squares;
  for (int step = s0; step <= s_last; ++step) {
    EgoSample e = logged_ego_sample(ego, step);
    squares.push_back(
        {e.x, e.y, std::cos(e.heading), std::sin(e.heading), settings.square_half_size_m});
    e = {quantise_position(e.x), quantise_position(e.y), quantise_heading_angle(e.heading),
         quantise_rate(e.vx),    quantise_rate(e.vy),    quantise_rate(e.ax),
         quantise_rate(e.ay)};
    episode.ego.push_back(e);
  }
  const EgoFrame& scene_square = squares[kCurrentSample];
  const auto in_any_square = [&](double x, double y) {
    return std::any_of(squares.begin(), squares.end(),
                       [&](const EgoFrame& f) { return f.contains(x, y); });
  };

  for (const RecordedActor& other : log.actors) {
    if (&other == &ego) continue;
    const int a_first = std::max(s0, other.first_step);
    const int a_last =
        std::min(s_last, other.first_step + static_cast<int>(other.samples.size()) - 1);
    if (a_first > a_last) continue;
    std::vector<sim::Pose2> centres;
    for (int step = a_first; step <= a_last; ++step) {
      const ActorSample& s = other.at(step);
      centres.push_back(conv::box_centre_from_front_bumper(
          {s.x, s.y}, conv::heading_from_compass_deg(s.angle_deg), other.length_m));
    }
    const auto centre_at = [&](int step) -> const sim::Pose2& {
      return centres[static_cast<std::size_t>(step - a_first)];
    };
    // The scene's rule (the t0 square, t0..+5 s) or the square around the ego of the sample.
    bool inside = false;
    for (int step = std::max(a_first, t0); step <= std::min(a_last, t0 + kSamplesAfter) && !inside;
         ++step) {
      inside = scene_square.contains(centre_at(step).x, centre_at(step).y);
    }
    for (int step = a_first; step <= a_last && !inside; ++step) {
      inside = squares[static_cast<std::size_t>(step - s0)].contains(centre_at(step).x,
                                                                     centre_at(step).y);
    }
    if (!inside) continue;
    EpisodeObjectTrack track{
        other.id,       other.object_type,
        other.length_m, other.width_m,
        other.height_m, std::vector<ObjectSample>(static_cast<std::size_t>(num_samples))};
    for (int step = a_first; step <= a_last; ++step) {
      const sim::Pose2& c = centre_at(step);
      const sim::Point2 v = conv::global_velocity(other.at(step).speed_mps, c.heading);
      track.samples[static_cast<std::size_t>(step - s0)] = {true,
                                                            quantise_position(c.x),
                                                            quantise_position(c.y),
                                                            quantise_heading_angle(c.heading),
                                                            quantise_rate(v.x),
                                                            quantise_rate(v.y)};
    }
    episode.objects.push_back(std::move(track));
  }
  for (const StaticObstacle& o : log.static_obstacles) {
    if (!scene_square.contains(o.centre.x, o.centre.y) && !in_any_square(o.centre.x, o.centre.y)) {
      continue;
    }
    const ObjectSample at_rest{true,
                               quantise_position(o.centre.x),
                               quantise_position(o.centre.y),
                               quantise_heading_angle(o.centre.heading),
                               0,
                               0};
    episode.objects.push_back(
        {o.id, o.type, o.length_m, o.width_m, o.height_m,
         std::vector<ObjectSample>(static_cast<std::size_t>(num_samples), at_rest)});
  }
  for (const SignalLink& link : signal_links(log, map)) {
    const maps::Lane& via = map.lanes()[link.lane];
    if (std::none_of(via.centreline.begin(), via.centreline.end(),
                     [&](const sim::Point2& p) { return in_any_square(p.x, p.y); })) {
      continue;
    }
    EpisodeTrafficLightTrack tl{via.id, {}};
    for (int step = s0; step <= s_last; ++step) tl.red.push_back(red_at(log, link, step) ? 1 : 0);
    episode.traffic_lights.push_back(std::move(tl));
  }
  return episode;
}

void check_episode_matches_scene(const EpisodeLog& episode, const Scene& scene,
                                 const std::string& context) {
  const auto fail = [&](const std::string& what) {
    throw InputError(context + ": scene " + scene.token +
                     ": the re-simulated log differs from the stored scene (" + what +
                     "): the store was not generated by this s2sim and SUMO from its split");
  };
  if (episode.num_samples() < kNumSamples) fail("fewer than 66 samples");
  for (int i = 0; i < kNumSamples; ++i) {
    if (!(episode.ego[static_cast<std::size_t>(i)] == scene.ego[static_cast<std::size_t>(i)])) {
      fail("ego at sample " + std::to_string(i));
    }
  }
  for (const ObjectTrack& track : scene.objects) {
    const auto it =
        std::find_if(episode.objects.begin(), episode.objects.end(),
                     [&](const EpisodeObjectTrack& t) { return t.token == track.token; });
    if (it == episode.objects.end()) fail("object " + track.token + " is missing");
    if (it->type != track.type || it->length != track.length || it->width != track.width ||
        it->height != track.height) {
      fail("object " + track.token + ": type or size");
    }
    for (int i = 0; i < kNumSamples; ++i) {
      if (!(it->samples[static_cast<std::size_t>(i)] ==
            track.samples[static_cast<std::size_t>(i)])) {
        fail("object " + track.token + " at sample " + std::to_string(i));
      }
    }
  }
  for (const TrafficLightTrack& track : scene.traffic_lights) {
    const auto it = std::find_if(episode.traffic_lights.begin(), episode.traffic_lights.end(),
                                 [&](const EpisodeTrafficLightTrack& t) {
                                   return t.lane_connector_id == track.lane_connector_id;
                                 });
    if (it == episode.traffic_lights.end())
      fail("traffic light " + track.lane_connector_id + " is missing");
    for (int i = 0; i < kNumSamples; ++i) {
      if ((it->red[static_cast<std::size_t>(i)] != 0) != track.red[static_cast<std::size_t>(i)]) {
        fail("traffic light " + track.lane_connector_id + " at sample " + std::to_string(i));
      }
    }
  }
}

}  // namespace s2sim::scenarios
