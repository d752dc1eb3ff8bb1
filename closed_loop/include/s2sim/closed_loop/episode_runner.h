#pragma once

#include <s2sim/closed_loop/background_agents.h>
#include <s2sim/closed_loop/episode.h>
#include <s2sim/policy/observation_builder.h>
#include <s2sim/policy/policy.h>
#include <s2sim/scenarios/episode_log.h>
#include <s2sim/scenarios/scene.h>

namespace s2sim::maps {
class Map;
}

namespace s2sim::closed_loop {

// What an episode runs on. All must outlive the call.
struct EpisodeWorld {
  const scenarios::Scene* scene = nullptr;
  const scenarios::EpisodeLog* log = nullptr;
  const maps::Map* map = nullptr;
  policy::SensorInputs sensors = {};  // how to render what the policy asks for
};

// The settings as an episode on `log` runs them: the horizon cut to the log's, checked. Throws
// s2sim::InputError for a step other than 0.1 s, a replanning period that is not a positive
// multiple of it or is longer than 4 s, or a horizon shorter than one step.
EpisodeSettings effective_settings(const EpisodeSettings& settings,
                                   const scenarios::EpisodeLog& log);

// Runs one closed-loop episode from the scene's t0: the ego starts in the logged state; every
// replanning period the policy gets a fresh observation of the simulated world (episode_view.h,
// built by the open-loop observation builder, privileged inputs prepared for the current state
// when the policy asks for them) and its plan is tracked from then on, one 0.1 s step at a time,
// by the scorer's LQR tracker and kinematic bicycle model (the plan interpolated exactly as NAVSIM
// interpolates a submission, knot 0 at the current simulated pose). The agents move after each
// ego step, reacting to the ego state of the step they leave. Policy errors (PolicyError) and bad
// plans (PolicyError naming the step) propagate.
Episode run_episode(const EpisodeWorld& world, policy::Policy& policy, BackgroundAgents& agents,
                    const EpisodeSettings& settings = {});

}  // namespace s2sim::closed_loop
