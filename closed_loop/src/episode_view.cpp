#include "s2sim/closed_loop/episode_view.h"

#include <algorithm>
#include <stdexcept>

namespace s2sim::closed_loop {

using scenarios::kCurrentSample;
using scenarios::kNumSamples;

sim::EgoState ego_state_of_sample(const scenarios::EgoSample& e) {
  sim::EgoState s;
  s.x = e.x;
  s.y = e.y;
  s.heading = e.heading;
  s.vx = e.vx;
  s.vy = e.vy;
  s.ax = e.ax;
  s.ay = e.ay;
  return s;
}

namespace {

scenarios::EgoSample sample_of_state(const sim::EgoState& s) {
  return {s.x, s.y, s.heading, s.vx, s.vy, s.ax, s.ay};
}

}  // namespace

scenarios::Scene scene_at_step(const scenarios::Scene& scene, const scenarios::EpisodeLog& log,
                               std::span<const sim::EgoState> simulated_ego,
                               std::span<const std::vector<AgentState>> agents, int step) {
  if (step < 0 || static_cast<std::size_t>(step) >= simulated_ego.size() ||
      static_cast<std::size_t>(step) >= agents.size()) {
    throw std::invalid_argument("scene_at_step: step beyond the simulated steps");
  }
  const int last_log_sample = log.num_samples() - 1;
  const auto log_sample = [&](int offset_steps) {
    return std::clamp(kCurrentSample + offset_steps, 0, last_log_sample);
  };

  scenarios::Scene view;
  view.token = scene.token;
  view.log_name = scene.log_name;
  view.map_name = scene.map_name;
  view.ego_vehicle_id = scene.ego_vehicle_id;
  view.t0_us = scene.t0_us + step * scenarios::kSampleInterval_us;
  view.route_roadblock_ids = scene.route_roadblock_ids;
  view.driving_command = scene.driving_command;

  std::vector<int> view_track(log.objects.size(), -1);
  for (int i = 0; i < kNumSamples; ++i) {
    const int offset = step + (i - kCurrentSample);  // steps after t0
    auto& ego = view.ego[static_cast<std::size_t>(i)];
    if (offset >= 0 && offset <= step) {
      ego = sample_of_state(simulated_ego[static_cast<std::size_t>(offset)]);
    } else {
      ego = log.ego[static_cast<std::size_t>(log_sample(offset))];
    }
    if (i > kCurrentSample) continue;
    const auto add = [&](std::size_t track, const scenarios::ObjectSample& sample) {
      if (view_track[track] < 0) {
        const scenarios::EpisodeObjectTrack& t = log.objects[track];
        view_track[track] = static_cast<int>(view.objects.size());
        scenarios::ObjectTrack o;
        o.token = t.token;
        o.type = t.type;
        o.length = t.length;
        o.width = t.width;
        o.height = t.height;
        view.objects.push_back(std::move(o));
      }
      view.objects[static_cast<std::size_t>(view_track[track])]
          .samples[static_cast<std::size_t>(i)] = sample;
    };
    if (offset < 0) {
      for (std::size_t t = 0; t < log.objects.size(); ++t) {
        const scenarios::ObjectSample& s =
            log.objects[t].samples[static_cast<std::size_t>(log_sample(offset))];
        if (s.present) add(t, s);
      }
    } else {
      for (const AgentState& a : agents[static_cast<std::size_t>(offset)]) {
        add(a.track, {true, a.center_global.x, a.center_global.y, a.center_global.heading, a.vx_mps,
                      a.vy_mps});
      }
    }
  }
  for (const scenarios::EpisodeTrafficLightTrack& t : log.traffic_lights) {
    scenarios::TrafficLightTrack v;
    v.lane_connector_id = t.lane_connector_id;
    for (int i = 0; i < kNumSamples; ++i) {
      v.red[static_cast<std::size_t>(i)] =
          t.red[static_cast<std::size_t>(log_sample(step + i - kCurrentSample))] != 0;
    }
    view.traffic_lights.push_back(std::move(v));
  }
  return view;
}

}  // namespace s2sim::closed_loop
