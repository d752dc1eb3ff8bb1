#pragma once

#include <memory>
#include <span>
#include <vector>

#include <s2sim/maps/map.h>
#include <s2sim/scenarios/scene.h>
#include <s2sim/scoring/drivable_map.h>
#include <s2sim/scoring/pdm_closed.h>
#include <s2sim/scoring/pdm_scorer.h>
#include <s2sim/scoring/scoring_context.h>

namespace s2sim::scoring {

struct PreparedScene {
  ScoringContext context;  // everything NAVSIM's metric cache holds, pdm_closed_trajectory filled
  std::shared_ptr<const DrivableMap> drivable_map;  // built once from context (for SceneScorer)
  std::vector<double>
      centerline_speed_limits_mps;           // one per context.centerline point (0 = unknown)
  std::vector<sim::Point2> red_light_stops;  // where the centreline enters a connector red at t0

  // What PDM-Closed planned (its 51 poses are context.pdm_closed_trajectory) and from what:
  // the centreline with headings, the starting lane's speed limit, the objects at t0 and the
  // red route connectors at t0.
  PdmClosedPlan pdm_closed;
  PdmClosedInputs pdm_closed_inputs;
  std::vector<std::string> corrected_route;  // route roadblock ids after NAVSIM's correction
  std::string starting_lane;                 // the lane PDM-Closed starts on
};

// Builds the scoring context of a stored scene on its map for one scorer version, as NAVSIM's
// metric caching does (route correction, centreline, 200 m drivable map, GT observation, red
// lights, human trajectory and history, PDM-Closed planned with that version's rules). Throws
// InputError naming the scene token for a scene that cannot be prepared (e.g. the ego is nowhere
// near its route). docs/metrics.md, "Scene preparation", says which parts are NAVSIM's and which
// s2sim's.
PreparedScene prepare_scene(const scenarios::Scene& scene, const maps::Map& map,
                            ScorerVersion version);
// The same with PDM-Closed's 51 poses already known (ReferenceCache: what an earlier
// prepare_scene planned for this scene, map and version): nothing is planned, and
// PreparedScene::pdm_closed holds only that trajectory (no proposal scores, chosen_proposal 0).
PreparedScene prepare_scene(const scenarios::Scene& scene, const maps::Map& map,
                            ScorerVersion version,
                            std::span<const sim::Pose2> known_pdm_closed_trajectory);

// The same for a scene re-centred where a closed-loop policy has driven the ego: the starting
// lane is NAVSIM's at any distance, so an ego that has strayed from its route gets a centreline
// back to it (PDM-Closed plans towards it) and the episode is scored, not lost.
PreparedScene prepare_recentred_scene(const scenarios::Scene& scene, const maps::Map& map,
                                      ScorerVersion version);

// The route lane farther than this from the ego footprint makes a scene unpreparable: NAVSIM
// would plan along a centreline that is not where the ego is.
inline constexpr double kMaxStartingLaneDistance_m = 5.0;

}  // namespace s2sim::scoring
