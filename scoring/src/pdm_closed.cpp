#include "s2sim/scoring/pdm_closed.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "s2sim/scoring/pdm_corridor.h"
#include "s2sim/scoring/pdm_path.h"
#include "s2sim/scoring/pdm_scorer.h"
#include "s2sim/scoring/polygon_predicates.h"
#include "s2sim/sim/lqr_tracker.h"
#include "s2sim/sim/rollout.h"
#include "s2sim/sim/vehicle_parameters.h"

namespace s2sim::scoring {
namespace {

constexpr int kProposalSteps = 40;    // proposal sampling: 4 s at 0.1 s
constexpr int kTrajectorySteps = 50;  // trajectory sampling: 5 s
constexpr double kDtS = 0.1;
constexpr int kLeaderUpdateRate = 2;  // leading agents are searched on even steps only
constexpr int kSampleRes = 2;         // forecast maps every 0.2 s
constexpr int kNumFrames = kTrajectorySteps / kSampleRes + 1;  // samples 0, 2, .., 50
constexpr std::size_t kMaxVehicles = 50, kMaxPedestrians = 25, kMaxBicycles = 10, kMaxStatic = 50;

// One object of the planning forecast (PDMObservation.update via PDMObjectManager).
struct ForecastObject {
  DetectedObject object;
  double dx_mps = 0.0, dy_mps = 0.0;  // constant-velocity displacement per second
  Quad corners{};                     // at t0
  double distance_to_ego = 0.0;
};

struct Forecast {
  std::shared_ptr<const OccupancyMaps> occupancy;  // kNumFrames maps, one track per object
  std::vector<RedLight> red_lights;                // static over the horizon
  std::vector<std::uint32_t> collided_tracks;      // touching the ego at t0
  std::vector<std::uint8_t> collided_red_lights;   // ego fully inside the connector
};

Forecast make_forecast(const PdmClosedInputs& in, const PdmClosedParameters& params,
                       const sim::EgoFootprint& ego) {
  std::vector<ForecastObject> statics, vehicles, pedestrians, bicycles;
  for (const DetectedObject& o : in.objects) {
    const double dist = std::hypot(ego.center.x - o.center.x, ego.center.y - o.center.y);
    if (dist > params.map_radius_m) continue;
    ForecastObject f;
    f.object = o;
    f.corners = sim::OrientedBox{o.center, o.length_m, o.width_m}.corners();
    const double cdx = o.center.x - ego.center.x, cdy = o.center.y - ego.center.y;
    f.distance_to_ego = std::pow(cdx * cdx + cdy * cdy, 0.5);
    if (is_agent(o.type)) {
      // Extrapolate along the box heading, flipped when the velocity points backwards.
      const double velocity_angle = std::atan2(o.vy_mps, o.vx_mps);
      const bool forward =
          std::abs(sim::normalize_angle(o.center.heading - velocity_angle)) < std::numbers::pi / 2;
      const double heading =
          forward ? o.center.heading : sim::normalize_angle(o.center.heading + std::numbers::pi);
      const double speed = std::hypot(o.vx_mps, o.vy_mps);
      f.dx_mps = std::cos(heading) * speed;
      f.dy_mps = std::sin(heading) * speed;
      (o.type == ObjectType::kVehicle      ? vehicles
       : o.type == ObjectType::kPedestrian ? pedestrians
                                           : bicycles)
          .push_back(f);
    } else {
      statics.push_back(f);
    }
  }
  const auto nearest = [](std::vector<ForecastObject>& v, std::size_t k) {
    std::stable_sort(v.begin(), v.end(), [](const ForecastObject& a, const ForecastObject& b) {
      return a.distance_to_ego < b.distance_to_ego;
    });
    if (v.size() > k) v.resize(k);
  };
  nearest(statics, kMaxStatic);
  nearest(vehicles, kMaxVehicles);
  nearest(pedestrians, kMaxPedestrians);
  nearest(bicycles, kMaxBicycles);

  // Map order as NAVSIM concatenates it: static objects, then agents by type, then red lights.
  std::vector<const ForecastObject*> order;
  for (const auto* group : {&statics, &vehicles, &pedestrians, &bicycles}) {
    for (const ForecastObject& f : *group) order.push_back(&f);
  }
  std::vector<TrackAttributes> tracks;
  std::vector<std::vector<ObjectPolygon>> frames(kNumFrames);
  for (std::size_t i = 0; i < order.size(); ++i) {
    const DetectedObject& o = order[i]->object;
    tracks.push_back(make_track(o.token, o.type, o.center.heading, o.vx_mps, o.vy_mps));
  }
  for (int f = 0; f < kNumFrames; ++f) {
    const double dt = static_cast<double>(f * kSampleRes) * kDtS;
    for (std::size_t i = 0; i < order.size(); ++i) {
      ObjectPolygon p;
      p.track = static_cast<std::uint32_t>(i);
      p.corners = translated(order[i]->corners, dt * order[i]->dx_mps, dt * order[i]->dy_mps);
      frames[static_cast<std::size_t>(f)].push_back(p);
    }
  }
  Forecast fc;
  for (const ObjectPolygon& p : frames[0]) {
    if (quads_intersect(p.corners, ego.corners)) fc.collided_tracks.push_back(p.track);
  }
  fc.occupancy = std::make_shared<OccupancyMaps>(std::move(tracks), std::move(frames),
                                                 Point2{in.ego.x, in.ego.y});
  for (const std::string& id : in.red_light_connector_ids) {
    const auto object = in.map->find_object(id, maps::MapLayer::kLaneConnector);
    if (!object) {
      throw std::invalid_argument("plan_pdm_closed: red light '" + id +
                                  "' is not a lane connector of the map");
    }
    fc.red_lights.push_back({id, *object});
    // A red light only counts as "already collided" when the ego is fully inside it.
    bool within = false;
    for (const std::uint32_t part : in.map->object_polygons(*object)) {
      within = within || polygon_contains_quad(in.map->polygon(part), ego.corners);
    }
    fc.collided_red_lights.push_back(within ? 1 : 0);
  }
  return fc;
}

// Unrolls IDM proposals along one path (PDMGenerator), one state per 0.1 s.
class PathUnroller {
 public:
  PathUnroller(const PdmPath& path, const Forecast& forecast, const DrivableMap& map,
               const sim::VehicleParameters& vehicle, double corridor_length_m,
               double start_progress)
      : path_(path),
        forecast_(forecast),
        map_(map),
        vehicle_(vehicle),
        corridor_(path.substring(start_progress, start_progress + corridor_length_m),
                  vehicle.width / 2.0) {
    for (const std::uint32_t t : forecast.collided_tracks) collided_.push_back(t);
  }

  // Leading agents of every proposal in `batch` at step `t` (an update step), in order, with the
  // shared row NAVSIM reuses across the batch.
  void update_leaders(std::span<std::vector<IdmState>*> idm,
                      std::span<std::vector<sim::Pose2>*> poses,
                      std::span<std::vector<LeadingAgent>*> leaders, int t) {
    const int frame = t / kSampleRes;
    // Objects in the corridor at this step, with their progress along the path.
    struct Candidate {
      bool red_light;
      std::uint32_t index;
      double progress;
    };
    std::vector<Candidate> candidates;
    const auto objects = forecast_.occupancy->objects(frame);
    for (std::uint32_t i = 0; i < objects.size(); ++i) {
      if (!corridor_.intersects(objects[i].corners)) continue;
      if (std::find(collided_.begin(), collided_.end(), objects[i].track) != collided_.end())
        continue;
      candidates.push_back({false, i, path_.project(quad_centroid(objects[i].corners))});
    }
    for (std::uint32_t i = 0; i < forecast_.red_lights.size(); ++i) {
      if (forecast_.collided_red_lights[i]) continue;
      const auto parts = red_light_parts(i);
      bool hit = false;
      for (const maps::MapPolygon* part : parts) hit = hit || corridor_.intersects(*part);
      if (!hit) continue;
      candidates.push_back({true, i, path_.project(parts_centroid(parts))});
    }
    LeadingAgent row;  // NAVSIM's leading_agent_array: one row for the whole batch
    for (std::size_t b = 0; b < idm.size(); ++b) {
      const double ego_progress = (*idm[b])[static_cast<std::size_t>(t - 1)].progress_m;
      const sim::Pose2& pose = (*poses[b])[static_cast<std::size_t>(t - 1)];
      double best = std::numeric_limits<double>::infinity();
      const Candidate* nearest = nullptr;
      Quad ego{};
      Bounds ego_bounds{};
      bool have_ego = false;
      for (const Candidate& c : candidates) {
        if (!(c.progress > ego_progress)) continue;
        if (!have_ego) {
          ego = sim::ego_footprint(pose, vehicle_).corners;
          ego_bounds = bounds_of(ego);
          have_ego = true;
        }
        // The boxes' gap bounds the polygons' distance from below: a farther candidate cannot
        // become the (first) nearest one.
        double d = std::numeric_limits<double>::infinity();
        if (c.red_light) {
          for (const maps::MapPolygon* part : red_light_parts(c.index)) {
            if (bounds_gap(ego_bounds, bounds_of(part->ring)) * (1.0 - 1e-12) >= std::min(best, d))
              continue;
            d = std::min(d, polygon_quad_distance(*part, ego));
          }
        } else {
          const Quad& box = objects[c.index].corners;
          if (bounds_gap(ego_bounds, bounds_of(box)) * (1.0 - 1e-12) >= best) continue;
          d = ring_distance(ego, box);
        }
        if (d < best) {
          best = d;
          nearest = &c;
        }
      }
      if (nearest) {
        row.progress_m = ego_progress + best;
        if (!nearest->red_light) {
          const TrackAttributes& track = forecast_.occupancy->track(objects[nearest->index].track);
          row.velocity_mps =
              is_agent(track.type)
                  ? std::cos(sim::normalize_angle(track.heading_rad - pose.heading)) *
                        std::hypot(track.vx_mps, track.vy_mps)
                  : 0.0;
        }
      } else {
        row.progress_m = path_.length();
        row.length_rear_m = vehicle_.length() / 2.0;
      }
      (*leaders[b])[static_cast<std::size_t>(t)] = row;
    }
  }

 private:
  std::vector<const maps::MapPolygon*> red_light_parts(std::uint32_t light) const {
    std::vector<const maps::MapPolygon*> parts;
    for (const std::uint32_t p : map_.object_polygons(forecast_.red_lights[light].object)) {
      parts.push_back(&map_.polygon(p));
    }
    return parts;
  }

  const PdmPath& path_;
  const Forecast& forecast_;
  const DrivableMap& map_;
  sim::VehicleParameters vehicle_;
  PdmCorridor corridor_;
  std::vector<std::uint32_t> collided_;
};

struct Proposal {
  int lateral = 0;
  IdmPolicy policy;
  std::vector<IdmState> idm;
  std::vector<LeadingAgent> leaders;
  std::vector<sim::Pose2> poses;
};

}  // namespace

IdmState idm_step(const IdmState& state, const LeadingAgent& leader, const IdmPolicy& policy,
                  double dt_s) {
  constexpr double kAccelerationExponent = 10.0;
  const double v = state.velocity_mps;
  const double s_star = policy.min_gap_m + v * policy.headway_time_s +
                        (v * (v - leader.velocity_mps)) /
                            (2 * std::sqrt(policy.accel_max_mps2 * policy.decel_max_mps2));
  const double s_alpha =
      std::max(leader.progress_m - state.progress_m - leader.length_rear_m, policy.min_gap_m);
  const double ratio = s_star / s_alpha;
  double v_dot =
      policy.accel_max_mps2 *
      (1 - std::pow(v / policy.target_velocity_mps, kAccelerationExponent) - ratio * ratio);
  v_dot = std::clamp(v_dot, -policy.decel_max_mps2, policy.accel_max_mps2);
  return {state.progress_m + dt_s * v, v + dt_s * v_dot};
}

PdmClosedPlan plan_pdm_closed(const PdmClosedInputs& in, const PdmClosedParameters& params) {
  if (in.centerline.size() < 2)
    throw std::invalid_argument("plan_pdm_closed: centreline needs 2 poses");
  if (!in.map) throw std::invalid_argument("plan_pdm_closed: no drivable map");
  const sim::VehicleParameters vehicle = sim::pacifica_parameters();
  const sim::EgoFootprint ego = sim::ego_footprint({in.ego.x, in.ego.y, in.ego.heading}, vehicle);
  const Forecast forecast = make_forecast(in, params, ego);

  // Paths: centreline first, then the lateral offsets.
  std::vector<PdmPath> paths;
  paths.emplace_back(in.centerline);
  for (double offset : params.lateral_offsets_m)
    paths.emplace_back(parallel_path(in.centerline, offset));

  const double speed_limit =
      in.speed_limit_mps ? *in.speed_limit_mps : params.fallback_target_velocity_mps;
  double max_target = 0.0;
  std::vector<IdmPolicy> policies;
  for (double fraction : params.speed_limit_fractions) {
    IdmPolicy p;
    p.target_velocity_mps = fraction * speed_limit;
    p.min_gap_m = params.min_gap_to_lead_agent_m;
    p.headway_time_s = params.headway_time_s;
    p.accel_max_mps2 = params.accel_max_mps2;
    p.decel_max_mps2 = params.decel_max_mps2;
    max_target = std::max(max_target, p.target_velocity_mps);
    policies.push_back(p);
  }
  const double corridor_length = std::abs(max_target) * kTrajectorySteps * kDtS;

  std::vector<Proposal> proposals;
  std::vector<PathUnroller> unrollers;
  unrollers.reserve(paths.size());
  for (std::size_t l = 0; l < paths.size(); ++l) {
    const double start = paths[l].project({in.ego.x, in.ego.y});
    unrollers.emplace_back(paths[l], forecast, *in.map, vehicle, corridor_length, start);
    for (const IdmPolicy& policy : policies) {
      Proposal p;
      p.lateral = static_cast<int>(l);
      p.policy = policy;
      p.idm.resize(kTrajectorySteps + 1);
      p.leaders.resize(kTrajectorySteps + 1);
      p.poses.resize(kTrajectorySteps + 1);
      p.idm[0] = {start, in.ego.vx};
      p.poses[0] = paths[l].interpolate(start);
      proposals.push_back(std::move(p));
    }
  }

  // Unrolls steps [first, last] for the proposals of one path, NAVSIM's per-path batch.
  const auto unroll = [&](std::vector<Proposal*> batch, int first, int last) {
    PathUnroller& unroller = unrollers[static_cast<std::size_t>(batch.front()->lateral)];
    const PdmPath& path = paths[static_cast<std::size_t>(batch.front()->lateral)];
    std::vector<std::vector<IdmState>*> idm;
    std::vector<std::vector<sim::Pose2>*> poses;
    std::vector<std::vector<LeadingAgent>*> leaders;
    for (Proposal* p : batch) {
      idm.push_back(&p->idm);
      poses.push_back(&p->poses);
      leaders.push_back(&p->leaders);
    }
    for (int t = first; t <= last; ++t) {
      const auto k = static_cast<std::size_t>(t);
      if (t % kLeaderUpdateRate == 0) {
        unroller.update_leaders(idm, poses, leaders, t);
      } else {
        for (Proposal* p : batch) p->leaders[k] = p->leaders[k - 1];  // step 1 copies the zero row
      }
      for (Proposal* p : batch) {
        p->idm[k] = idm_step(p->idm[k - 1], p->leaders[k], p->policy, kDtS);
        p->poses[k] = path.interpolate(p->idm[k].progress_m);
      }
    }
  };
  for (std::size_t l = 0; l < paths.size(); ++l) {
    std::vector<Proposal*> batch;
    for (Proposal& p : proposals) {
      if (p.lateral == static_cast<int>(l)) batch.push_back(&p);
    }
    unroll(batch, 1, kProposalSteps);
  }

  // Simulate and score the 4 s proposals against the forecast.
  const int num_states = kProposalSteps + 1;
  sim::StateBatch simulated{static_cast<int>(proposals.size()), num_states,
                            std::vector<sim::EgoState>(proposals.size() * num_states)};
  sim::LqrTracker tracker(num_states);
  for (std::size_t p = 0; p < proposals.size(); ++p) {
    sim::simulate_proposal(
        tracker, in.ego, std::span<const sim::Pose2>(proposals[p].poses).first(num_states),
        std::span<sim::EgoState>(simulated.states).subspan(p * num_states, num_states));
  }
  ScoringScene scene;
  scene.version = in.version;
  scene.map = in.map;
  scene.centerline = std::make_shared<Centerline>(paths[0].line());
  scene.vehicle = vehicle;
  const int num_steps = kTrajectorySteps + 2;  // _global_to_local_idcs covers 0 .. 51
  scene.observation.occupancy = forecast.occupancy;
  scene.observation.frame_of_step.resize(num_steps);
  scene.observation.red_lights.assign(num_steps, forecast.red_lights);
  for (int k = 0; k < num_steps; ++k) scene.observation.frame_of_step[k] = k / kSampleRes;
  scene.observation.initially_ignored_tracks = forecast.collided_tracks;

  PdmClosedPlan plan;
  plan.proposal_scores = score_proposals(scene, simulated);
  for (std::size_t p = 1; p < plan.proposal_scores.size(); ++p) {
    if (plan.proposal_scores[p].score > plan.proposal_scores[plan.chosen_proposal].score) {
      plan.chosen_proposal = static_cast<int>(p);
    }
  }
  Proposal& chosen = proposals[static_cast<std::size_t>(plan.chosen_proposal)];
  unroll({&chosen}, kProposalSteps + 1, kTrajectorySteps);
  plan.trajectory = chosen.poses;
  return plan;
}

RelativeTrajectory plan_as_submission(const PdmClosedPlan& plan, const sim::EgoState& ego,
                                      int num_poses, double interval_s) {
  const double steps = interval_s / kDtS;
  const auto step = static_cast<int>(std::lround(steps));
  if (step < 1 || std::abs(steps - step) > 1e-9 ||
      step * num_poses >= static_cast<int>(plan.trajectory.size())) {
    throw std::invalid_argument("plan_as_submission: the plan has no pose every " +
                                std::to_string(interval_s) + " s for " + std::to_string(num_poses) +
                                " poses");
  }
  RelativeTrajectory out;
  out.interval_s = interval_s;
  const sim::Pose2 origin{ego.x, ego.y, ego.heading};
  for (int i = 1; i <= num_poses; ++i) {
    out.poses.push_back(
        sim::relative_to(origin, plan.trajectory[static_cast<std::size_t>(i * step)]));
  }
  return out;
}

}  // namespace s2sim::scoring
