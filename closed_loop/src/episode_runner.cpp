#include "s2sim/closed_loop/episode_runner.h"

#include <cmath>
#include <optional>
#include <string>

#include <s2sim/maps/map.h>
#include <s2sim/policy/plugin_abi.h>
#include <s2sim/scoring/scene_preparation.h>
#include <s2sim/sim/input_error.h>
#include <s2sim/sim/kinematic_bicycle.h>
#include <s2sim/sim/lqr_tracker.h>
#include <s2sim/sim/trajectory_interpolation.h>

#include "s2sim/closed_loop/episode_view.h"

namespace s2sim::closed_loop {
namespace {

// Steps of 0.1 s in `seconds`, if it is a whole number of them.
std::optional<int> whole_steps(double seconds) {
  const double steps = seconds / scenarios::kSampleInterval_s;
  const double rounded = std::round(steps);
  if (!std::isfinite(steps) || std::abs(steps - rounded) > 1e-6) return std::nullopt;
  return static_cast<int>(rounded);
}

std::string seconds_text(double s) {
  std::string t = std::to_string(s);
  while (t.size() > 1 && t.back() == '0') t.pop_back();
  if (!t.empty() && t.back() == '.') t.pop_back();
  return t;
}

// Policies that read the prepared scene (centreline, red lights, PDM-Closed's plan) of the
// current state: asked for privileged map inputs, or the built-in PDM-Closed.
bool needs_prepared_scene(const policy::PolicyInfo& info) {
  return (info.inputs & S2SIM_INPUT_PRIVILEGED_MAP) != 0 ||
         (info.source == "builtin" && info.name == "pdm_closed");
}

void check_plan(const policy::Plan& plan, double time_s) {
  const std::string where = "plan at t = " + seconds_text(time_s) + " s: ";
  if (plan.poses.empty()) throw policy::PolicyError(where + "no poses");
  if (!std::isfinite(plan.interval_s) || plan.interval_s <= 0.0) {
    throw policy::PolicyError(where + "interval must be positive, got " +
                              std::to_string(plan.interval_s));
  }
  for (std::size_t i = 0; i < plan.poses.size(); ++i) {
    const sim::Pose2& p = plan.poses[i];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.heading)) {
      throw policy::PolicyError(where + "pose " + std::to_string(i) + " is not finite");
    }
  }
}

}  // namespace

EpisodeSettings effective_settings(const EpisodeSettings& settings,
                                   const scenarios::EpisodeLog& log) {
  if (std::abs(settings.step_s - scenarios::kSampleInterval_s) > 1e-9) {
    throw InputError("closed loop: step must be 0.1 s (the log's and the tracker's), got " +
                     seconds_text(settings.step_s) + " s");
  }
  const auto replan = whole_steps(settings.replan_period_s);
  if (!replan || *replan < 1 || *replan > sim::kNavsimNumSamples - 1) {
    throw InputError("closed loop: --replan must be a multiple of 0.1 s in [0.1, 4] s, got " +
                     seconds_text(settings.replan_period_s) + " s");
  }
  if (!std::isfinite(settings.horizon_s) || settings.horizon_s < scenarios::kSampleInterval_s) {
    throw InputError("closed loop: --horizon must be at least 0.1 s, got " +
                     seconds_text(settings.horizon_s) + " s");
  }
  if (log.num_samples() < scenarios::kCurrentSample + 2) {
    throw InputError("scene " + log.scene_token + ": its episode log ends at t0");
  }
  EpisodeSettings out = settings;
  // Whole steps only, never past the log's last sample.
  const int wanted = static_cast<int>(std::floor(settings.horizon_s / settings.step_s + 1e-6));
  const int held = log.num_samples() - 1 - scenarios::kCurrentSample;
  out.horizon_s = std::min(wanted, held) * scenarios::kSampleInterval_s;
  out.step_s = scenarios::kSampleInterval_s;
  out.replan_period_s = *replan * scenarios::kSampleInterval_s;
  return out;
}

Episode run_episode(const EpisodeWorld& world, policy::Policy& policy, BackgroundAgents& agents,
                    const EpisodeSettings& settings) {
  if (!world.scene || !world.log || !world.map) {
    throw std::invalid_argument("run_episode: scene, log and map are required");
  }
  const scenarios::Scene& scene = *world.scene;
  const scenarios::EpisodeLog& log = *world.log;
  Episode episode;
  episode.scene_token = scene.token;
  episode.t0_us = scene.t0_us;
  episode.settings = effective_settings(settings, log);
  const int num_steps = static_cast<int>(std::lround(episode.settings.horizon_s / 0.1));
  const int replan_steps = static_cast<int>(std::lround(episode.settings.replan_period_s / 0.1));

  for (const scenarios::EpisodeObjectTrack& t : log.objects) {
    episode.agent_tracks.push_back({t.token, t.type, t.length, t.width});
  }
  episode.ego.reserve(static_cast<std::size_t>(num_steps) + 1);
  episode.agents.reserve(static_cast<std::size_t>(num_steps) + 1);
  episode.ego.push_back(ego_state_of_sample(log.ego[scenarios::kCurrentSample]));
  episode.agents.emplace_back(agents.current().begin(), agents.current().end());
  episode.unrestored_objects = agents.unrestored();

  const policy::PolicyInfo& info = policy.info();
  const bool prepare = needs_prepared_scene(info);
  // One tracker for the episode: its construction inverts the velocity fit's normal matrix.
  sim::LqrTracker tracker(sim::kNavsimNumSamples);
  const sim::KinematicBicycleParameters vehicle;
  const double dt = tracker.parameters().discretization_time_s;
  int plan_step = 0;  // steps since the plan being tracked was made
  for (int k = 0; k < num_steps; ++k) {
    const sim::EgoState& now = episode.ego.back();
    if (k % replan_steps == 0) {
      const scenarios::Scene view = scene_at_step(scene, log, episode.ego, episode.agents, k);
      std::optional<scoring::PreparedScene> prepared;
      if (prepare)
        prepared =
            scoring::prepare_recentred_scene(view, *world.map, scoring::ScorerVersion::kNavsimV1);
      policy::PrivilegedSceneInputs privileged;
      privileged.map = world.map;
      if (prepared) {
        privileged.centerline = prepared->context.centerline;
        privileged.centerline_speed_limits_mps = prepared->centerline_speed_limits_mps;
        privileged.red_light_stops = prepared->red_light_stops;
      }
      policy::Observation obs =
          policy::build_observation(view, info.inputs, privileged, world.sensors);
      policy::BuiltinWorld builtin{&view, now, {}};
      if (prepared) builtin.pdm_closed_trajectory = prepared->context.pdm_closed_trajectory;
      obs.world = &builtin;
      const double time_s = k * dt;
      const policy::Plan plan = policy.plan(obs);
      check_plan(plan, time_s);
      const sim::Pose2 origin{now.x, now.y, now.heading};
      const std::vector<sim::Pose2> reference =
          sim::interpolate_relative_trajectory(origin, plan.poses, plan.interval_s, view.t0_us);
      tracker.set_reference(reference);
      plan_step = 0;
      PlanRecord record{k, time_s, plan.interval_s, {}};
      record.poses_global.reserve(plan.poses.size());
      for (const sim::Pose2& p : plan.poses) record.poses_global.push_back(sim::compose(origin, p));
      episode.plans.push_back(std::move(record));
    }
    const sim::TrackingCommand command = tracker.command(plan_step++, now);
    const sim::EgoState next = sim::propagate_bicycle(now, command, dt, vehicle);
    agents.step(now);
    episode.ego.push_back(next);
    episode.agents.emplace_back(agents.current().begin(), agents.current().end());
  }
  return episode;
}

}  // namespace s2sim::closed_loop
