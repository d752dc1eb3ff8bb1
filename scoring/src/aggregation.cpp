#include "s2sim/scoring/aggregation.h"

#include <algorithm>
#include <cmath>

namespace s2sim::scoring {
namespace {

constexpr double kProgressDistanceThresholdM = 5.0;

// Weights of NAVSIM's weighted metrics (PDMScorerConfig).
constexpr double kProgressWeight = 5.0;
constexpr double kTtcWeight = 5.0;
constexpr double kComfortWeight = 2.0;           // v1
constexpr double kDrivingDirectionWeight = 0.0;  // v1.1
constexpr double kLaneKeepingWeight = 2.0;       // v2
constexpr double kHistoryComfortWeight = 2.0;    // v2
constexpr double kTwoFrameComfortWeight = 2.0;   // v2

// Sums in NAVSIM's order (metric * weight, rows added one after the other), then divides.
double weighted_v1(const SubScores& s) {
  double sum = s.ego_progress * kProgressWeight;
  sum += s.time_to_collision_within_bound * kTtcWeight;
  sum += s.comfort * kComfortWeight;
  sum += s.driving_direction_compliance * kDrivingDirectionWeight;
  return sum / (kProgressWeight + kTtcWeight + kComfortWeight + kDrivingDirectionWeight);
}

double weighted_v2(const SubScores& s) {
  const bool with_ec = !std::isnan(s.two_frame_extended_comfort);
  double sum = s.ego_progress * kProgressWeight;
  sum += s.time_to_collision_within_bound * kTtcWeight;
  sum += s.lane_keeping * kLaneKeepingWeight;
  sum += s.history_comfort * kHistoryComfortWeight;
  double total = kProgressWeight + kTtcWeight + kLaneKeepingWeight + kHistoryComfortWeight;
  if (with_ec) {
    sum += s.two_frame_extended_comfort * kTwoFrameComfortWeight;
    total += kTwoFrameComfortWeight;
  }
  return sum / total;
}

}  // namespace

double multiplicative_product(ScorerVersion version, const ProposalMetrics& m) {
  double p = m.no_at_fault_collisions * m.drivable_area_compliance;
  if (version == ScorerVersion::kNavsimV2) {
    p *= m.traffic_light_compliance;
    p *= m.driving_direction_compliance;
  }
  return p;
}

std::vector<double> normalised_progress(ScorerVersion version,
                                        std::span<const ProposalMetrics> batch) {
  std::vector<double> product(batch.size()), masked(batch.size());
  double max_masked = -std::numeric_limits<double>::infinity();
  for (std::size_t p = 0; p < batch.size(); ++p) {
    product[p] = multiplicative_product(version, batch[p]);
    masked[p] = batch[p].progress_raw_m * product[p];
    max_masked = std::max(max_masked, masked[p]);
  }
  std::vector<double> ep(batch.size(), 1.0);
  if (max_masked > kProgressDistanceThresholdM) {
    for (std::size_t p = 0; p < batch.size(); ++p) {
      ep[p] = version == ScorerVersion::kNavsimV1
                  ? masked[p] / max_masked
                  : std::clamp(batch[p].progress_raw_m / max_masked, 0.0, 1.0);
    }
  } else if (version == ScorerVersion::kNavsimV1) {
    for (std::size_t p = 0; p < batch.size(); ++p) {
      if (product[p] == 0.0) ep[p] = 0.0;
    }
  }
  return ep;
}

SubScores sub_scores(ScorerVersion version, const ProposalMetrics& m, double ego_progress,
                     double two_frame_extended_comfort) {
  SubScores s;
  s.no_at_fault_collisions = m.no_at_fault_collisions;
  s.drivable_area_compliance = m.drivable_area_compliance;
  s.driving_direction_compliance = m.driving_direction_compliance;
  s.traffic_light_compliance = m.traffic_light_compliance;
  s.ego_progress = ego_progress;
  s.time_to_collision_within_bound = m.time_to_collision_within_bound;
  s.comfort = m.comfort;
  s.lane_keeping = m.lane_keeping;
  s.history_comfort = m.history_comfort;
  s.two_frame_extended_comfort = two_frame_extended_comfort;
  s.progress_raw_m = m.progress_raw_m;
  recompute_score(version, s);
  return s;
}

void recompute_score(ScorerVersion version, SubScores& s) {
  ProposalMetrics m;
  m.no_at_fault_collisions = s.no_at_fault_collisions;
  m.drivable_area_compliance = s.drivable_area_compliance;
  m.driving_direction_compliance = s.driving_direction_compliance;
  m.traffic_light_compliance = s.traffic_light_compliance;
  s.multiplicative_product = multiplicative_product(version, m);
  const double weighted = version == ScorerVersion::kNavsimV1 ? weighted_v1(s) : weighted_v2(s);
  s.score = s.multiplicative_product * weighted;
}

std::span<const SubScoreField> sub_score_fields() {
  static constexpr SubScoreField kFields[] = {
      {"no_at_fault_collisions", &SubScores::no_at_fault_collisions},
      {"drivable_area_compliance", &SubScores::drivable_area_compliance},
      {"driving_direction_compliance", &SubScores::driving_direction_compliance},
      {"traffic_light_compliance", &SubScores::traffic_light_compliance},
      {"ego_progress", &SubScores::ego_progress},
      {"time_to_collision_within_bound", &SubScores::time_to_collision_within_bound},
      {"comfort", &SubScores::comfort},
      {"lane_keeping", &SubScores::lane_keeping},
      {"history_comfort", &SubScores::history_comfort},
      {"two_frame_extended_comfort", &SubScores::two_frame_extended_comfort},
      {"multiplicative_product", &SubScores::multiplicative_product},
      {"score", &SubScores::score},
      {"progress_raw_m", &SubScores::progress_raw_m},
  };
  return kFields;
}

std::vector<std::string_view> apply_human_filter(SubScores& agent, const SubScores& human) {
  std::vector<std::string_view> filtered;
  const auto filter = [&](double SubScores::*field, std::string_view name) {
    if (human.*field == 0.0) {
      if (agent.*field != 1.0) filtered.push_back(name);
      agent.*field = 1.0;
    }
  };
  filter(&SubScores::no_at_fault_collisions, "no_at_fault_collisions");
  filter(&SubScores::drivable_area_compliance, "drivable_area_compliance");
  filter(&SubScores::driving_direction_compliance, "driving_direction_compliance");
  filter(&SubScores::traffic_light_compliance, "traffic_light_compliance");
  filter(&SubScores::ego_progress, "ego_progress");
  filter(&SubScores::time_to_collision_within_bound, "time_to_collision_within_bound");
  filter(&SubScores::lane_keeping, "lane_keeping");
  filter(&SubScores::history_comfort, "history_comfort");
  recompute_score(ScorerVersion::kNavsimV2, agent);
  return filtered;
}

}  // namespace s2sim::scoring
