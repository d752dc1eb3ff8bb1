#pragma once

#include <s2sim/maps/map.h>

#include "sumo_net.h"

namespace s2sim::maps::detail {

// Builds the nuPlan-style map model from a parsed SUMO network: lanes, connectors, roadblocks,
// roadblock connectors, intersections, crosswalks, walkways and car parks, each piece grown by
// `gap_closing_m` before the unions so that 0.01 m rounding gaps close. Road lanes are smoothed
// (smooth_lane_group) to `smoothing_chord_error_m`; 0 keeps SUMO's polylines.
MapData build_map(const SumoNet& net, double gap_closing_m, double smoothing_chord_error_m);

}  // namespace s2sim::maps::detail
