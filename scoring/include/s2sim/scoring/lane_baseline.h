#pragma once

#include <span>
#include <vector>

#include <s2sim/maps/map.h>
#include <s2sim/sim/pose2.h>

namespace s2sim::scoring {

// nuPlan's headings of a discrete path (`compute_linestring_heading`): point i looks at point
// i + 1, the last point repeats the heading before it (a repeated point gives atan2(0, 0) = 0).
// So at a kink the vertex already has the next segment's heading; nothing is smoothed. Fewer
// than 2 points get heading 0 (nuPlan's polylines always have 2).
std::vector<double> forward_difference_headings(std::span<const sim::Point2> points);

// nuPlan's `lane.baseline_path.discrete_path` for an s2sim lane. nuPlan's maps store baseline
// points every few centimetres; a SUMO lane shape is a sparse polyline. s2sim's discrete path is
// the shape with points added so that none is more than `spacing_m` from the next
// (maps::densify_polyline), with nuPlan's forward-difference headings on those points.
std::vector<sim::Pose2> discrete_baseline(const maps::Lane& lane, double spacing_m);

// The discrete point nearest to `p` (Euclidean, the first on ties: numpy argmin).
std::size_t nearest_discrete_point(std::span<const sim::Pose2> path, const sim::Point2& p);

// Spacing used where NAVSIM measures to discrete baseline points (route correction, starting
// lane): well below NAVSIM's 3 m displacement threshold and 45 degree heading threshold.
inline constexpr double kLocalBaselineSpacing_m = 0.25;
// Spacing of the centreline's discrete path (PDM-Closed's paths, EP, LK): progress does not
// depend on it; it bounds how far ahead of the ego PDM-Closed's corridor starts (PDMPath.substring
// keeps only the path's own points inside the interval).
inline constexpr double kCenterlineSpacing_m = 0.5;

}  // namespace s2sim::scoring
