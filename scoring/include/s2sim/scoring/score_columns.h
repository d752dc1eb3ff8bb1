#pragma once

#include <optional>
#include <span>
#include <string_view>

#include <s2sim/scoring/aggregation.h>

namespace s2sim::scoring {

// What a reported number means: which NAVSIM table it would appear in.
enum class ScoringMode : std::uint8_t {
  kNavsimV1 = 0,        // v1.1 PDMS (navtest leaderboard)
  kNavsimV2,            // v2.2 one-stage EPDMS, after the human filter
  kNavsimV2ScorerOnly,  // v2.2 PDMScorer's own row, before the human filter
};

// "navsim-v1", "navsim-v2", "navsim-v2-scorer-only".
std::string_view scoring_mode_name(ScoringMode mode);
std::optional<ScoringMode> parse_scoring_mode(std::string_view name);
// The value of a `--scorer NAME` option; throws InputError naming the option and the known names.
ScoringMode scoring_mode_option(std::string_view name);
ScorerVersion scorer_version(ScoringMode mode);

// NAVSIM's metric column names for the mode, in its CSV order (token and valid excluded):
// v1.1 PDMResults order; v2 run_pdm_score_one_stage order (two_frame_extended_comfort before
// score); scorer-only without EC.
std::span<const std::string_view> score_columns(ScoringMode mode);

// The value of one column of a row; nullopt for an unknown column name.
std::optional<double> score_column_value(const SubScores& scores, std::string_view column);

}  // namespace s2sim::scoring
