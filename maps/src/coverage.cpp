#include "s2sim/maps/coverage.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <optional>

#include <s2sim/maps/centreline.h>
#include <s2sim/sim/oriented_box.h>

namespace s2sim::maps {
namespace {

constexpr std::array<std::string_view, 4> kReasonNames = {"unexplained", "curve", "turnaround",
                                                          "map_edge"};
// Rounding allowance when comparing a path deviation with a lane's slack.
constexpr double kDeviationTolerance = 0.02;

// Distance from p to the nearest drivable polygon near it (a diagnostic for failures only).
double distance_to_drivable(const Map& map, const Point2& p) {
  double best = 50.0;
  for (const MapObjectRef& ref : map.proximal_objects(p, 10.0, kDrivableLayers)) {
    best = std::min(best, map.distance_to_object(ref, p));
  }
  return best;
}

double end_heading(const Lane& l) {
  return polyline_vertex_heading(l.centreline, l.centreline.size() - 1);
}
double start_heading(const Lane& l) {
  return polyline_vertex_heading(l.centreline, 0);
}

// The straightest successor (forward) or predecessor of a lane; nullopt at a dead end.
std::optional<std::uint32_t> straightest_next(const Map& map, const Lane& lane, bool forward) {
  const auto& next = forward ? lane.successors : lane.predecessors;
  const double h = forward ? end_heading(lane) : start_heading(lane);
  std::optional<std::uint32_t> best;
  double best_err = 1e9;
  for (std::uint32_t n : next) {
    const Lane& nl = map.lanes()[n];
    // A U-turn does not carry a straight box on: the road ends there.
    if (nl.length_m <= 0.0 || nl.turn == TurnDirection::kTurnaround) continue;
    const double err =
        std::abs(sim::normalize_angle((forward ? start_heading(nl) : end_heading(nl)) - h));
    if (err < best_err) best_err = err, best = n;
  }
  return best;
}

// The point at arc length s along the lane path, continuing into the straightest successor
// (s > length) or predecessor (s < 0); nullopt beyond a dead end (or a U-turn).
std::optional<Point2> path_point(const Map& map, std::uint32_t li, double s, int depth = 0) {
  const Lane& lane = map.lanes()[li];
  if (s >= 0.0 && s <= lane.length_m) {
    const sim::Pose2 p = Centreline(lane.centreline).pose_at(s);
    return Point2{p.x, p.y};
  }
  if (depth > 8) return std::nullopt;
  const bool forward = s > lane.length_m;
  const auto best = straightest_next(map, lane, forward);
  if (!best) return std::nullopt;
  const double rest = forward ? s - lane.length_m : s + map.lanes()[*best].length_m;
  return path_point(map, *best, rest, depth + 1);
}

// Where the lane path ends (a dead end, or only a U-turn beyond) within reach_m of arc length s,
// forward or backward: the end point, heading out of the road; nullopt if it goes on that far.
std::optional<sim::Pose2> path_end(const Map& map, std::uint32_t li, double s, double reach_m,
                                   bool forward, int depth = 0) {
  const Lane& lane = map.lanes()[li];
  const double rest = forward ? lane.length_m - s : s;
  if (rest >= reach_m || depth > 8) return std::nullopt;
  if (const auto next = straightest_next(map, lane, forward)) {
    return path_end(map, *next, forward ? 0.0 : map.lanes()[*next].length_m, reach_m - rest,
                    forward, depth + 1);
  }
  const Point2& p = forward ? lane.centreline.back() : lane.centreline.front();
  return sim::Pose2{p.x, p.y, forward ? end_heading(lane) : start_heading(lane) + M_PI};
}

// Whether an outside corner of the box lies beyond the flat cap of a lane end near the box. The
// path samples of classify() stay on the box axis; a box turned against the path pokes a corner
// past the end cap of a dead-end lane shorter than half a box (e.g. where an OSM way is cut at
// the map border) while the axis samples stay on that short lane. The end is searched a box length
// along the path: on the inner side of a bend a corner projects farther along it than the box's
// half diagonal.
bool corner_beyond_path_end(const Map& map, const sim::VehicleParameters& vehicle,
                            const CoverageFailure& f) {
  const double half_diagonal = std::hypot(vehicle.length() / 2.0, vehicle.width / 2.0);
  const auto corners = sim::OrientedBox{f.box_center, vehicle.length(), vehicle.width}.corners();
  for (const bool forward : {true, false}) {
    const auto end = path_end(map, f.lane, f.progress_m, vehicle.length(), forward);
    if (!end) continue;
    const double c = std::cos(end->heading), s = std::sin(end->heading);
    for (int k = 0; k < 4; ++k) {
      if ((f.outside & (1u << k)) == 0) continue;
      const double dx = corners[k].x - end->x, dy = corners[k].y - end->y;
      // Past the cap's line, and across it no farther than a box reaches from the lane end.
      if (c * dx + s * dy > 0.0 && std::abs(-s * dx + c * dy) <= half_diagonal) return true;
    }
  }
  return false;
}

void classify(const Map& map, const sim::VehicleParameters& vehicle, CoverageFailure& f) {
  const Lane& lane = map.lanes()[f.lane];
  const double half = vehicle.length() / 2.0;
  const double c = std::cos(f.box_center.heading), s = std::sin(f.box_center.heading);
  double deviation = 0.0;
  bool edge = false;
  for (double u : {-half, -half / 2, half / 2, half}) {
    const auto q = path_point(map, f.lane, f.progress_m + u);
    if (!q) {
      edge = true;
      continue;
    }
    deviation =
        std::max(deviation, std::abs(-s * (q->x - f.box_center.x) + c * (q->y - f.box_center.y)));
  }
  f.path_deviation_m = deviation;
  const double slack = (lane.width_m - vehicle.width) / 2.0;
  if (lane.turn == TurnDirection::kTurnaround) {
    f.reason = CoverageReason::kTurnaround;
  } else if (edge) {
    f.reason = CoverageReason::kMapEdge;
  } else if (deviation > slack + kDeviationTolerance) {
    f.reason = CoverageReason::kCurve;
  } else if (corner_beyond_path_end(map, vehicle, f)) {
    f.reason = CoverageReason::kMapEdge;
  } else {
    f.reason = CoverageReason::kUnexplained;
  }
}

}  // namespace

std::string_view coverage_reason_name(CoverageReason reason) {
  return kReasonNames.at(static_cast<std::size_t>(reason));
}

CoverageReport check_coverage(const Map& map, const CoverageOptions& options) {
  CoverageReport report;
  const double length = options.vehicle.length();
  const double width = options.vehicle.width;
  for (std::uint32_t li = 0; li < map.lanes().size(); ++li) {
    const Lane& lane = map.lanes()[li];
    if (lane.is_connector && !options.include_connectors) continue;
    if (lane.width_m < width) {
      ++report.lanes_skipped_narrow;
      continue;
    }
    ++report.lanes_checked;
    const Centreline line(lane.centreline);
    for (double s = 0.0; s <= line.length(); s += options.step_m) {
      const sim::Pose2 center = line.pose_at(s);
      const sim::OrientedBox box{center, length, width};
      const auto corners = box.corners();
      std::uint8_t outside = 0;
      double worst = 0.0;
      const auto test = [&](const Point2& p, int bit) {
        if (!map.in_drivable_area(p)) {
          outside |= static_cast<std::uint8_t>(1u << bit);
          worst = std::max(worst, distance_to_drivable(map, p));
        }
      };
      for (int k = 0; k < 4; ++k) test(corners[k], k);
      test({center.x, center.y}, 4);
      ++report.boxes;
      report.points += 5;
      if (outside == 0) {
        ++report.boxes_inside;
        continue;
      }
      report.points_outside += static_cast<std::size_t>(std::popcount(outside));
      CoverageFailure f{li, s, center, outside, worst};
      classify(map, options.vehicle, f);
      ++report.failures_by_reason[static_cast<std::size_t>(f.reason)];
      report.failures.push_back(f);
    }
  }
  std::stable_sort(report.failures.begin(), report.failures.end(),
                   [](const CoverageFailure& a, const CoverageFailure& b) {
                     if (a.reason != b.reason) return a.reason < b.reason;
                     return a.worst_distance_m > b.worst_distance_m;
                   });
  return report;
}

}  // namespace s2sim::maps
