#include "s2sim/scoring/score_columns.h"

#include <array>
#include <string>

#include <s2sim/sim/input_error.h>

namespace s2sim::scoring {
namespace {

constexpr std::array<std::string_view, 7> kV1Columns = {"no_at_fault_collisions",
                                                        "drivable_area_compliance",
                                                        "ego_progress",
                                                        "time_to_collision_within_bound",
                                                        "comfort",
                                                        "driving_direction_compliance",
                                                        "score"};
constexpr std::array<std::string_view, 10> kV2Columns = {"no_at_fault_collisions",
                                                         "drivable_area_compliance",
                                                         "driving_direction_compliance",
                                                         "traffic_light_compliance",
                                                         "ego_progress",
                                                         "time_to_collision_within_bound",
                                                         "lane_keeping",
                                                         "history_comfort",
                                                         "two_frame_extended_comfort",
                                                         "score"};
constexpr std::array<std::string_view, 9> kV2ScorerOnlyColumns = {"no_at_fault_collisions",
                                                                  "drivable_area_compliance",
                                                                  "driving_direction_compliance",
                                                                  "traffic_light_compliance",
                                                                  "ego_progress",
                                                                  "time_to_collision_within_bound",
                                                                  "lane_keeping",
                                                                  "history_comfort",
                                                                  "score"};

constexpr std::array<std::string_view, 3> kModeNames = {"navsim-v1", "navsim-v2",
                                                        "navsim-v2-scorer-only"};

}  // namespace

std::string_view scoring_mode_name(ScoringMode mode) {
  return kModeNames[static_cast<std::size_t>(mode)];
}

std::optional<ScoringMode> parse_scoring_mode(std::string_view name) {
  for (std::size_t i = 0; i < kModeNames.size(); ++i) {
    if (kModeNames[i] == name) return static_cast<ScoringMode>(i);
  }
  return std::nullopt;
}

ScoringMode scoring_mode_option(std::string_view name) {
  if (const auto mode = parse_scoring_mode(name)) return *mode;
  throw InputError("--scorer: unknown scorer '" + std::string(name) +
                   "' (navsim-v1, navsim-v2, navsim-v2-scorer-only)");
}

ScorerVersion scorer_version(ScoringMode mode) {
  return mode == ScoringMode::kNavsimV1 ? ScorerVersion::kNavsimV1 : ScorerVersion::kNavsimV2;
}

std::span<const std::string_view> score_columns(ScoringMode mode) {
  switch (mode) {
    case ScoringMode::kNavsimV1:
      return kV1Columns;
    case ScoringMode::kNavsimV2:
      return kV2Columns;
    case ScoringMode::kNavsimV2ScorerOnly:
      return kV2ScorerOnlyColumns;
  }
  return {};
}

std::optional<double> score_column_value(const SubScores& s, std::string_view column) {
  if (column == "no_at_fault_collisions") return s.no_at_fault_collisions;
  if (column == "drivable_area_compliance") return s.drivable_area_compliance;
  if (column == "driving_direction_compliance") return s.driving_direction_compliance;
  if (column == "traffic_light_compliance") return s.traffic_light_compliance;
  if (column == "ego_progress") return s.ego_progress;
  if (column == "time_to_collision_within_bound") return s.time_to_collision_within_bound;
  if (column == "comfort") return s.comfort;
  if (column == "lane_keeping") return s.lane_keeping;
  if (column == "history_comfort") return s.history_comfort;
  if (column == "two_frame_extended_comfort") return s.two_frame_extended_comfort;
  if (column == "score") return s.score;
  return std::nullopt;
}

}  // namespace s2sim::scoring
