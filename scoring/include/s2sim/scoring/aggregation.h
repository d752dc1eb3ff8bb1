#pragma once

#include <cstdint>
#include <limits>
#include <span>
#include <string_view>
#include <vector>

namespace s2sim::scoring {

// Which NAVSIM scorer a number means the same thing as.
enum class ScorerVersion : std::uint8_t {
  kNavsimV1 = 0,  // v1.1, the navtest PDMS leaderboard
  kNavsimV2,      // v2.2 one-stage EPDMS
};

// A proposal's metric values before EP is normalised across its batch.
struct ProposalMetrics {
  double no_at_fault_collisions = 1.0;
  double drivable_area_compliance = 1.0;
  double driving_direction_compliance = 1.0;
  double traffic_light_compliance = 1.0;  // v2
  double time_to_collision_within_bound = 1.0;
  double comfort = 1.0;          // v1 C
  double lane_keeping = 1.0;     // v2
  double history_comfort = 1.0;  // v2
  double progress_raw_m = 0.0;
};

// One row of NAVSIM's result table for a proposal.
struct SubScores {
  double no_at_fault_collisions = 1.0;
  double drivable_area_compliance = 1.0;
  double driving_direction_compliance = 1.0;
  double traffic_light_compliance = 1.0;
  double ego_progress = 1.0;
  double time_to_collision_within_bound = 1.0;
  double comfort = 1.0;
  double lane_keeping = 1.0;
  double history_comfort = 1.0;
  // v2 two-frame extended comfort: NaN when the scene has no predecessor (then its weight drops).
  double two_frame_extended_comfort = std::numeric_limits<double>::quiet_NaN();
  double multiplicative_product = 1.0;
  double score = 0.0;
  double progress_raw_m = 0.0;
};

// A SubScores field with its column name in NAVSIM's result table (and s2sim's scores.csv and
// scene JSON); sub_score_fields() lists every field once, in SubScores' order.
struct SubScoreField {
  std::string_view name;
  double SubScores::*member;
};
std::span<const SubScoreField> sub_score_fields();

// NC * DAC (v1) or NC * DAC * TLC * DDC (v2), in NAVSIM's row order.
double multiplicative_product(ScorerVersion version, const ProposalMetrics& m);

// NAVSIM's ego progress for every proposal of one batch (spec 4.3 / 5.2): the masked maximum
// max_p(raw_p * product_p) decides; above 5 m v1 gives masked_p / max and v2
// clip(raw_p / max, 0, 1); otherwise 1, except 0 for v1 proposals with a zero product.
std::vector<double> normalised_progress(ScorerVersion version,
                                        std::span<const ProposalMetrics> batch);

// The proposal's sub-scores and score given its normalised EP. v1: product * (5 EP + 5 TTC +
// 2 C + 0 DDC) / 12; v2: product * (5 EP + 5 TTC + 2 LK + 2 HC [+ 2 EC]) / (14 [+ 2]), EC
// counted only when it is not NaN.
SubScores sub_scores(ScorerVersion version, const ProposalMetrics& m, double ego_progress,
                     double two_frame_extended_comfort = std::numeric_limits<double>::quiet_NaN());

// Recomputes the score of a row from its (possibly edited) sub-scores, as NAVSIM v2.2's
// compute_final_scores does after the human filter.
void recompute_score(ScorerVersion version, SubScores& s);

// NAVSIM v2's human penalty filter (fixed form of commit 359c7f7): every sub-metric the human's
// own trajectory scores exactly 0 on is set to 1 for the agent, then the score is recomputed.
// EC is never filtered. Returns the names of the filtered metrics.
std::vector<std::string_view> apply_human_filter(SubScores& agent, const SubScores& human);

}  // namespace s2sim::scoring
