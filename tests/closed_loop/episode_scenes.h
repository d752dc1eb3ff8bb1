#pragma once

// Hand-built episodes on the straight test network (tests/data/maps/straight.net.xml: lane AB_1
// along y = -1.6 from x = 0 to 498.5, 20 m/s, then a junction B and lane BC_1 on to x = 1000).

#include <memory>
#include <string>
#include <vector>

#include <s2sim/maps/map.h>
#include <s2sim/maps/sumo_import.h>
#include <s2sim/policy/policy.h>
#include <s2sim/scenarios/episode_log.h>
#include <s2sim/scenarios/scene.h>

namespace s2sim::closed_loop::test {

inline const maps::Map& straight_map() {
  static const maps::Map map(maps::import_sumo_network(std::string(S2SIM_SOURCE_DIR) +
                                                       "/tests/data/maps/straight.net.xml"));
  return map;
}

inline constexpr double kLaneY = -1.6;

// A scene and its episode log of `horizon_s` past t0: the logged ego drives along AB_1 from x0 at
// `speed` m/s (accelerating at `accel` m/s^2, never backwards).
struct TestEpisode {
  scenarios::Scene scene;
  scenarios::EpisodeLog log;
};

inline double along(double x0, double speed, double accel, double t) {
  if (accel < 0.0 && speed + accel * t < 0.0) return x0 - speed * speed / (2.0 * accel);
  return x0 + speed * t + 0.5 * accel * t * t;
}

inline TestEpisode straight_episode(double x0, double speed, double horizon_s = 15.0,
                                    double accel = 0.0) {
  TestEpisode e;
  scenarios::Scene& s = e.scene;
  s.token = "00112233445566aa";
  s.log_name = "straight-test";
  s.map_name = "straight";
  s.ego_vehicle_id = "ego.1";
  s.t0_us = 20'000'000;
  s.route_roadblock_ids = {"AB", "BC"};
  s.driving_command = scenarios::DrivingCommand::kStraight;
  const int n = scenarios::kCurrentSample + 1 + static_cast<int>(horizon_s * 10.0 + 0.5);
  e.log.scene_token = s.token;
  e.log.ego.resize(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    const double t = (i - scenarios::kCurrentSample) * 0.1;
    scenarios::EgoSample& ego = e.log.ego[static_cast<std::size_t>(i)];
    ego.x = along(x0, speed, accel, t);
    ego.y = kLaneY;
    ego.vx = std::max(0.0, speed + accel * t);
    ego.ax = accel;
    if (i < scenarios::kNumSamples) s.ego[static_cast<std::size_t>(i)] = ego;
  }
  return e;
}

// A vehicle (or other object) in the log, driving along y at constant speed from x0 at t0.
inline void add_log_object(TestEpisode& e, const std::string& token, scenarios::ObjectType type,
                           double x0, double y, double vx, double length = 4.5,
                           double width = 1.9) {
  scenarios::EpisodeObjectTrack t;
  t.token = token;
  t.type = type;
  t.length = length;
  t.width = width;
  t.height = 1.6;
  t.samples.resize(e.log.ego.size());
  scenarios::ObjectTrack st{token, type, length, width, 1.6, {}};
  for (std::size_t i = 0; i < t.samples.size(); ++i) {
    const double dt = (static_cast<int>(i) - scenarios::kCurrentSample) * 0.1;
    t.samples[i] = {true, x0 + vx * dt, y, 0.0, vx, 0.0};
    if (i < static_cast<std::size_t>(scenarios::kNumSamples)) st.samples[i] = t.samples[i];
  }
  e.log.objects.push_back(std::move(t));
  e.scene.objects.push_back(std::move(st));
}

// A policy that returns the same plan (rear-axle frame of the current state) at every call and
// counts the calls.
class FixedPlanPolicy final : public policy::Policy {
 public:
  explicit FixedPlanPolicy(std::vector<sim::Pose2> poses, double interval_s = 0.5)
      : poses_(std::move(poses)), interval_s_(interval_s) {
    info_.name = "fixed_plan";
    info_.source = "test";
  }
  const policy::PolicyInfo& info() const override { return info_; }
  policy::Plan plan(const policy::Observation& obs) override {
    ++calls;
    timestamps_us.push_back(obs.timestamp_us);
    return {poses_, interval_s_};
  }
  int calls = 0;
  std::vector<std::int64_t> timestamps_us;

 private:
  std::vector<sim::Pose2> poses_;
  double interval_s_;
  policy::PolicyInfo info_;
};

// Stands still where it is: every pose at the current rear axle.
inline std::unique_ptr<FixedPlanPolicy> stop_policy() {
  return std::make_unique<FixedPlanPolicy>(std::vector<sim::Pose2>(8, sim::Pose2{}));
}

}  // namespace s2sim::closed_loop::test
