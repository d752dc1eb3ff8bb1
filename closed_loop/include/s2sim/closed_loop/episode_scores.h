#pragma once

#include <vector>

#include <s2sim/closed_loop/background_agents.h>
#include <s2sim/closed_loop/episode.h>
#include <s2sim/closed_loop/episode_runner.h>
#include <s2sim/scenarios/episode_log.h>
#include <s2sim/scoring/aggregation.h>
#include <s2sim/scoring/scene_preparation.h>

namespace s2sim::maps {
class Map;
}

namespace s2sim::closed_loop {

// nuPlan's closed-loop score of one episode (closed_loop.md 1.2-1.3; docs/metrics.md,
// "Closed loop"): four multipliers times the weighted average of four scores.
struct NuplanScore {
  double no_ego_at_fault_collisions = 1.0;       // multiplier {0, 0.5, 1}
  double drivable_area_compliance = 1.0;         // multiplier {0, 1}
  double driving_direction_compliance = 1.0;     // multiplier {0, 0.5, 1}
  double ego_is_making_progress = 1.0;           // multiplier {0, 1}
  double ego_progress_along_expert_route = 1.0;  // weight 5, [0, 1]
  double time_to_collision_within_bound = 1.0;   // weight 5, {0, 1}
  double speed_limit_compliance = 1.0;           // weight 4, [0, 1]
  double ego_is_comfortable = 1.0;               // weight 2, {0, 1}
  double score = 0.0;
  double ego_progress_m = 0.0;     // along the expert's driven path
  double expert_progress_m = 0.0;  // length of that path over the episode
};

// What scoring an episode needs besides the episode: the map, the log (the expert), and the
// scene prepared at t0 for navsim-v1 (its corrected route's lanes and centreline).
struct EpisodeScoringInputs {
  const maps::Map* map = nullptr;
  const scenarios::EpisodeLog* log = nullptr;
  const scoring::PreparedScene* prepared = nullptr;
};

struct EpisodeScores {
  // Closed-loop PDMS before EP is normalised: NC, DAC, DDC, TTC, Comf and the raw progress
  // along the t0 centreline, over the whole episode.
  scoring::ProposalMetrics pdms_metrics;
  NuplanScore nuplan;
  std::vector<Infraction> infractions;  // in time order
};

EpisodeScores score_episode(const Episode& episode, const EpisodeScoringInputs& inputs);

// Closed-loop PDMS: NAVSIM v1's aggregation of the episode's metrics, EP normalised over the pair
// [reference, agent] as NAVSIM normalises [PDM-Closed, submission]. The reference is PDM-Closed
// run as the policy of the same episode (same scene, agents, horizon and replanning period);
// without one (nullptr) EP is normalised over the agent alone.
scoring::SubScores closed_loop_pdms(const scoring::ProposalMetrics& agent,
                                    const scoring::ProposalMetrics* reference);

// The reference of closed-loop PDMS's EP: PDM-Closed (the built-in `pdm_closed`) run as the
// policy of the same episode with `agents` (fresh ones, of the episode's kind), scored; its
// metrics before normalisation.
scoring::ProposalMetrics pdm_closed_reference(const EpisodeWorld& world, BackgroundAgents& agents,
                                              const EpisodeSettings& settings,
                                              const EpisodeScoringInputs& inputs);

// nuPlan's aggregation: product of the multipliers times (5 EP + 5 TTC + 4 SLC + 2 C) / 16.
double nuplan_score(const NuplanScore& s);

// nuPlan's thresholds (closed_loop.md 1.3).
inline constexpr double kNuplanDrivableAreaToleranceM = 0.3;
inline constexpr double kNuplanProgressFloorM = 2.0;  // score_progress_threshold
inline constexpr double kNuplanMakingProgressRatio = 0.2;
inline constexpr double kNuplanOverspeedNormMps = 2.23;

}  // namespace s2sim::closed_loop
