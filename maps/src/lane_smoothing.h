#pragma once

#include <span>
#include <vector>

#include <s2sim/maps/map_polygon.h>

namespace s2sim::maps::detail {

// SUMO lane shapes are polylines with kinks at every vertex (single-lane ramps turn ~0.13 rad
// every 20-25 m); nuPlan's lanes are curves. Each interior vertex is replaced by a circular arc
// tangent to both of its segments, drawn as chords no farther than `max_chord_error_m` from the
// arc. An arc uses at most half of each of its segments, so neighbouring arcs never overlap and
// the first and last half segments stay straight: lane ends, end directions and end caps stay
// where SUMO has them, and lanes still meet their successors as before.
//
// `lines` are the road lanes of one edge, rightmost first. When all have the same number of
// points (netconvert offsets them from one edge shape) their arcs share centres and chord
// angles, so neighbouring lanes still abut without gaps; otherwise each lane is smoothed alone.
// Lines with fewer than 3 points are returned unchanged.
std::vector<std::vector<Point2>> smooth_lane_group(std::span<const std::vector<Point2>> lines,
                                                   double max_chord_error_m);

}  // namespace s2sim::maps::detail
