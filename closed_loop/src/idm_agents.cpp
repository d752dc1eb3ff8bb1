// nuPlan's IDM agents on map rails (closed_loop.md 1.5), on s2sim's lane graph. Where s2sim
// differs from nuPlan is listed in docs/closed_loop.md, "IDM agents".
#include <algorithm>
#include <cmath>
#include <limits>
#include <unordered_set>
#include <vector>

#include <s2sim/maps/map.h>
#include <s2sim/scoring/polygon_predicates.h>
#include <s2sim/sim/oriented_box.h>
#include <s2sim/sim/vehicle_parameters.h>

#include "rail_geometry.h"
#include "s2sim/closed_loop/background_agents.h"

namespace s2sim::closed_loop {
namespace {

using scenarios::ObjectType;

constexpr double kStepS = 0.1;
constexpr double kIdmExponent = 4.0;     // hard-coded in nuPlan's idm_policy.py
constexpr double kStopLineDepthM = 0.1;  // SUMO has no stop-line polygons: a thin strip

// Heading change per metre over the whole lane: s2sim's stand-in for nuPlan's curvature of the
// baseline at arc length 0 (SUMO lanes are polylines, not curves with a curvature).
double mean_curvature(const maps::Lane& lane) {
  const auto& c = lane.centreline;
  const double first = std::atan2(c[1].y - c[0].y, c[1].x - c[0].x);
  const std::size_t n = c.size();
  const double last = std::atan2(c[n - 1].y - c[n - 2].y, c[n - 1].x - c[n - 2].x);
  return lane.length_m > 0.0 ? std::abs(sim::normalize_angle(last - first)) / lane.length_m : 0.0;
}

// nuPlan's open_loop_detections_types: everything but vehicles and bicycles.
bool replayed_open_loop(ObjectType type) {
  return type != ObjectType::kVehicle && type != ObjectType::kBicycle;
}

struct IdmAgent {
  std::uint32_t track = 0;
  double length = 0.0, width = 0.0;
  std::vector<std::uint32_t> route;  // lanes and connectors
  Path path;
  double progress_m = 0.0;  // of the box centre along the path
  double velocity_mps = 0.0;
  double target_velocity_mps = 0.0;
  Shape footprint;  // what the occupancy map holds for it

  Pose2 pose() const { return path.pose_at(progress_m); }
};

class IdmAgents final : public BackgroundAgents {
 public:
  IdmAgents(const scenarios::EpisodeLog& log, const maps::Map& map, const sim::EgoState& ego,
            const IdmAgentParameters& params)
      : log_(log), map_(map), params_(params) {
    ego_shape_ = ego_shape(ego);
    const std::size_t t0 = scenarios::kCurrentSample;
    for (std::size_t i = 0; i < log.objects.size(); ++i) {
      const scenarios::EpisodeObjectTrack& track = log.objects[i];
      const scenarios::ObjectSample& s = track.samples[t0];
      if (!s.present || track.type != ObjectType::kVehicle) continue;
      std::optional<IdmAgent> agent = build_agent(static_cast<std::uint32_t>(i), track, s, ego);
      if (!agent) continue;
      // A snapped box meeting the ego or an agent placed before is dropped (nuPlan).
      bool blocked = shapes_intersect(agent->footprint, ego_shape_);
      for (const IdmAgent& placed : agents_) {
        blocked = blocked || shapes_intersect(agent->footprint, placed.footprint);
      }
      if (!blocked) agents_.push_back(std::move(*agent));
    }
    load_open_loop(scenarios::kCurrentSample);
    publish();
  }

  std::span<const AgentState> current() const override { return current_; }

  void step(const sim::EgoState& ego) override {
    ego_shape_ = ego_shape(ego);
    const sim::Point2 ego_center =
        sim::ego_footprint({ego.x, ego.y, ego.heading}, sim::pacifica_parameters()).center;
    // Out of range: removed for good.
    std::erase_if(agents_, [&](const IdmAgent& a) {
      const Pose2 p = a.pose();
      return std::hypot(p.x - ego_center.x, p.y - ego_center.y) > params_.radius_m;
    });
    const int sample = scenarios::kCurrentSample + step_;
    std::unordered_set<std::string> red;
    for (const auto& light : log_.traffic_lights) {
      if (light.red[static_cast<std::size_t>(clamped(sample))]) red.insert(light.lane_connector_id);
    }
    for (std::size_t a = 0; a < agents_.size(); ++a) {
      IdmAgent& agent = agents_[a];
      plan_route(agent, red);
      const Pose2 pose = agent.pose();
      // The path to go, buffered by half the width.
      Shape to_go;
      agent.path.buffer(agent.progress_m, agent.path.length(), agent.width / 2.0, to_go.quads);
      std::vector<Shape> stop_lines = relevant_stop_lines(agent, red);
      double gap = 0.0, lead_velocity = 0.0, length_rear = 0.0;
      bool leader = false;
      if (!to_go.quads.empty()) {
        close_bounds(to_go);
        double nearest = std::numeric_limits<double>::infinity();
        const auto consider = [&](const Shape& other, double speed, double heading) {
          if (!shapes_intersect(to_go, other)) return;
          const double d = shape_distance(agent.footprint, other);
          if (d >= nearest) return;
          nearest = d;
          leader = true;
          // The leader's speed projected on the agent's heading.
          lead_velocity = speed * std::cos(sim::principal_value(heading - pose.heading));
        };
        consider(ego_shape_, std::hypot(ego.vx, ego.vy), ego.heading);
        for (std::size_t b = 0; b < agents_.size(); ++b) {
          if (b != a)
            consider(agents_[b].footprint, agents_[b].velocity_mps, agents_[b].pose().heading);
        }
        for (std::size_t o = 0; o < open_loop_.size(); ++o) {
          const AgentState& s = open_loop_states_[o];
          consider(open_loop_[o], std::hypot(s.vx_mps, s.vy_mps), s.center_global.heading);
        }
        for (const Shape& line : stop_lines) consider(line, 0.0, pose.heading);
        gap = nearest;
      }
      if (!leader) {
        // Free road: the path's end is the leader, at rest.
        gap = agent.path.length() - agent.progress_m;
        length_rear = agent.length / 2.0;
        lead_velocity = 0.0;
      }
      propagate(agent, gap - length_rear, lead_velocity);
      agent.footprint = projected_footprint(agent);
    }
    ++step_;
    load_open_loop(sample + 1);
    publish();
  }

 private:
  int clamped(int sample) const { return std::clamp(sample, 0, log_.num_samples() - 1); }

  static Shape ego_shape(const sim::EgoState& ego) {
    Shape s;
    s.quads.push_back(
        sim::ego_box({ego.x, ego.y, ego.heading}, sim::pacifica_parameters()).corners());
    close_bounds(s);
    return s;
  }

  // nuPlan's get_starting_segment and snapping: the lanes holding the centre (connectors when it
  // is in an intersection), the one whose baseline heading is closest, the box moved onto it.
  std::optional<IdmAgent> build_agent(std::uint32_t index,
                                      const scenarios::EpisodeObjectTrack& track,
                                      const scenarios::ObjectSample& s,
                                      const sim::EgoState& ego) const {
    const std::vector<std::uint32_t> holding = map_.lanes_containing({s.x, s.y});
    std::vector<std::uint32_t> lanes, connectors;
    for (const std::uint32_t l : holding)
      (map_.lanes()[l].is_connector ? connectors : lanes).push_back(l);
    const std::vector<std::uint32_t>& candidates = lanes.empty() ? connectors : lanes;
    if (candidates.empty()) return std::nullopt;
    std::uint32_t best = candidates.front();
    Projection best_projection;
    double best_error = std::numeric_limits<double>::infinity();
    for (const std::uint32_t l : candidates) {
      const Projection p = project(map_.lanes()[l].centreline, {s.x, s.y});
      const double error = std::abs(sim::normalize_angle(p.heading - s.heading));
      if (error < best_error) {
        best_error = error;
        best = l;
        best_projection = p;
      }
    }
    IdmAgent agent;
    agent.track = index;
    agent.length = track.length;
    agent.width = track.width;
    agent.route = {best};
    agent.path.append(map_.lanes()[best].centreline);
    if (agent.path.points.size() < 2) return std::nullopt;
    agent.progress_m = best_projection.s;
    const double speed = std::hypot(s.vx, s.vy);
    agent.velocity_mps = std::isfinite(speed) ? speed : std::hypot(ego.vx, ego.vy);
    const double limit = map_.lanes()[best].speed_limit_mps;
    agent.target_velocity_mps = limit > 0.0 ? limit : params_.target_velocity_mps;
    agent.footprint = box_shape(agent.pose(), agent.length, agent.width);
    return agent;
  }

  // nuPlan's plan_route: extend while the path to go is short, never into a red connector,
  // taking the successor with the lowest curvature (going straight).
  void plan_route(IdmAgent& agent, const std::unordered_set<std::string>& red) const {
    const double wanted =
        params_.minimum_path_length_m + agent.target_velocity_mps * params_.headway_time_s;
    while (agent.path.length() - agent.progress_m < wanted) {
      const maps::Lane& last = map_.lanes()[agent.route.back()];
      std::optional<std::uint32_t> next;
      double lowest = std::numeric_limits<double>::infinity();
      for (const std::uint32_t succ : last.successors) {
        const maps::Lane& lane = map_.lanes()[succ];
        if (lane.centreline.size() < 2 || red.contains(lane.id)) continue;
        const double c = mean_curvature(lane);
        if (c < lowest) {
          lowest = c;
          next = succ;
        }
      }
      if (!next) break;
      agent.route.push_back(*next);
      agent.path.append(map_.lanes()[*next].centreline);
    }
  }

  // Stop lines of the red connectors on the agent's route that start ahead of its centre.
  std::vector<Shape> relevant_stop_lines(const IdmAgent& agent,
                                         const std::unordered_set<std::string>& red) const {
    std::vector<Shape> out;
    for (const std::uint32_t l : agent.route) {
      const maps::Lane& lane = map_.lanes()[l];
      if (!lane.is_connector || !red.contains(lane.id)) continue;
      const Point2& a = lane.centreline[0];
      const Point2& b = lane.centreline[1];
      const double h = std::atan2(b.y - a.y, b.x - a.x);
      const Projection p = project(agent.path.points, a);
      if (p.s <= agent.progress_m) continue;
      const Pose2 center{a.x + std::cos(h) * kStopLineDepthM / 2.0,
                         a.y + std::sin(h) * kStopLineDepthM / 2.0, h};
      out.push_back(box_shape(center, kStopLineDepthM, lane.width_m));
    }
    return out;
  }

  // nuPlan's solve_forward_euler_idm_policy from progress 0 to a leader `gap` ahead.
  void propagate(IdmAgent& agent, double gap, double lead_velocity) const {
    const double v = agent.velocity_mps;
    const double s_star = params_.min_gap_to_lead_agent_m + v * params_.headway_time_s +
                          v * (v - lead_velocity) /
                              (2.0 * std::sqrt(params_.accel_max_mps2 * params_.decel_max_mps2));
    const double s_alpha = std::max(gap, params_.min_gap_to_lead_agent_m);
    double a =
        params_.accel_max_mps2 * (1.0 - std::pow(v / agent.target_velocity_mps, kIdmExponent) -
                                  (s_star / s_alpha) * (s_star / s_alpha));
    a = std::clamp(a, -params_.decel_max_mps2, params_.accel_max_mps2);
    agent.progress_m = std::min(agent.progress_m + v * kStepS, agent.path.length());
    agent.velocity_mps = std::max(v + a * kStepS, 0.0);
    const double limit = map_.lanes()[agent.route.back()].speed_limit_mps;
    if (limit > 0.0) agent.target_velocity_mps = limit;
  }

  // nuPlan's projected_footprint: the box and the path ahead of it for one headway.
  Shape projected_footprint(const IdmAgent& agent) const {
    Shape s = box_shape(agent.pose(), agent.length, agent.width);
    agent.path.buffer(
        agent.progress_m - agent.length / 2.0,
        agent.progress_m + agent.length / 2.0 + agent.velocity_mps * params_.headway_time_s,
        agent.width / 2.0, s.quads);
    close_bounds(s);
    return s;
  }

  // The log's open-loop objects at `sample`: what the agents see and what is published with them.
  void load_open_loop(int sample) {
    open_loop_.clear();
    open_loop_states_.clear();
    for (std::size_t i = 0; i < log_.objects.size(); ++i) {
      const auto& track = log_.objects[i];
      if (!replayed_open_loop(track.type)) continue;
      const auto& s = track.samples[static_cast<std::size_t>(clamped(sample))];
      if (!s.present) continue;
      open_loop_.push_back(box_shape({s.x, s.y, s.heading}, track.length, track.width));
      open_loop_states_.push_back(
          {static_cast<std::uint32_t>(i), {s.x, s.y, s.heading}, s.vx, s.vy});
    }
  }

  void publish() {
    current_.clear();
    for (const IdmAgent& a : agents_) {
      const Pose2 p = a.pose();
      current_.push_back(
          {a.track, p, a.velocity_mps * std::cos(p.heading), a.velocity_mps * std::sin(p.heading)});
    }
    current_.insert(current_.end(), open_loop_states_.begin(), open_loop_states_.end());
  }

  const scenarios::EpisodeLog& log_;
  const maps::Map& map_;
  IdmAgentParameters params_;
  std::vector<IdmAgent> agents_;
  Shape ego_shape_;
  std::vector<Shape> open_loop_;
  std::vector<AgentState> open_loop_states_;
  std::vector<AgentState> current_;
  int step_ = 0;
};

}  // namespace

std::unique_ptr<BackgroundAgents> make_idm_agents(const scenarios::EpisodeLog& log,
                                                  const maps::Map& map, const sim::EgoState& ego_t0,
                                                  const IdmAgentParameters& params) {
  return std::make_unique<IdmAgents>(log, map, ego_t0, params);
}

}  // namespace s2sim::closed_loop
