#include "lane_smoothing.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace s2sim::maps::detail {
namespace {

// Below this turn a vertex is straight up to rounding: no arc.
constexpr double kMinTurnRad = 1e-6;
// Lanes of one edge count as parallel at a vertex when their turns differ by less than this
// (SUMO's 0.01 m rounding makes them differ slightly).
constexpr double kParallelTurnRad = 0.02;
// Chords turn by at most this much, so that headings taken from consecutive points (nuPlan's
// forward differences) also change in small steps on tight arcs, where the chord error alone
// allows large ones (SUMO's connectors kink up to ~0.4 rad). Not less: every point costs import
// time in the exact unions (LuST: 2.2x the points of SUMO's shapes).
constexpr double kMaxChordTurnRad = 0.25;
// Points closer than this are one point (arcs that meet at a segment's midpoint).
constexpr double kSamePoint_m = 1e-6;

struct Vertex {
  Point2 p, u_in, u_out;  // the vertex and unit directions of its two segments
  double len_in = 0.0, len_out = 0.0;
  double turn_rad = 0.0;  // signed, + = left
};

Vertex vertex_of(std::span<const Point2> line, std::size_t k) {
  Vertex v;
  v.p = line[k];
  const Point2& a = line[k - 1];
  const Point2& b = line[k + 1];
  v.len_in = std::hypot(v.p.x - a.x, v.p.y - a.y);
  v.len_out = std::hypot(b.x - v.p.x, b.y - v.p.y);
  v.u_in = {(v.p.x - a.x) / v.len_in, (v.p.y - a.y) / v.len_in};
  v.u_out = {(b.x - v.p.x) / v.len_out, (b.y - v.p.y) / v.len_out};
  v.turn_rad = std::atan2(v.u_in.x * v.u_out.y - v.u_in.y * v.u_out.x,
                          v.u_in.x * v.u_out.x + v.u_in.y * v.u_out.y);
  return v;
}

// The largest radius whose tangent points stay within the vertex's half of both segments.
double max_radius(const Vertex& v) {
  return std::min(v.len_in, v.len_out) / 2 / std::tan(std::abs(v.turn_rad) / 2);
}

// Chords an arc of this radius and turn needs to stay within the chord error.
int chords_needed(double radius_m, double turn_rad, double max_chord_error_m) {
  const double turn = std::abs(turn_rad);
  double step = kMaxChordTurnRad;
  if (radius_m > max_chord_error_m) {
    step = std::min(step, 2.0 * std::acos(1.0 - max_chord_error_m / radius_m));
  }
  return std::max(1, static_cast<int>(std::ceil(turn / step - 1e-9)));
}

void push_point(std::vector<Point2>& out, const Point2& p) {
  if (!out.empty() && std::hypot(out.back().x - p.x, out.back().y - p.y) < kSamePoint_m) return;
  out.push_back(p);
}

// The arc replacing vertex v: from the tangent point on the incoming segment to the one on the
// outgoing segment, `chords` chords, centre on the inner side.
void push_arc(std::vector<Point2>& out, const Vertex& v, double radius_m, int chords) {
  const double t = radius_m * std::tan(std::abs(v.turn_rad) / 2);
  const double side = v.turn_rad > 0 ? 1.0 : -1.0;
  const Point2 t_in{v.p.x - v.u_in.x * t, v.p.y - v.u_in.y * t};
  const Point2 centre{t_in.x - side * v.u_in.y * radius_m, t_in.y + side * v.u_in.x * radius_m};
  const double rx = t_in.x - centre.x, ry = t_in.y - centre.y;
  push_point(out, t_in);
  for (int i = 1; i < chords; ++i) {
    const double a = v.turn_rad * i / chords;
    const double c = std::cos(a), s = std::sin(a);
    push_point(out, {centre.x + c * rx - s * ry, centre.y + s * rx + c * ry});
  }
  push_point(out, {v.p.x + v.u_out.x * t, v.p.y + v.u_out.y * t});
}

}  // namespace

std::vector<std::vector<Point2>> smooth_lane_group(std::span<const std::vector<Point2>> lines,
                                                   double max_chord_error_m) {
  std::vector<std::vector<Point2>> out(lines.begin(), lines.end());
  if (lines.empty() || !(max_chord_error_m > 0.0)) return out;
  const std::size_t n = lines.front().size();
  bool grouped = n >= 3;
  for (const auto& l : lines) grouped = grouped && l.size() == n;
  if (!grouped) {
    if (lines.size() == 1) return out;  // fewer than 3 points: nothing to smooth
    for (std::size_t j = 0; j < lines.size(); ++j) {
      out[j] = smooth_lane_group(lines.subspan(j, 1), max_chord_error_m).front();
    }
    return out;
  }
  const std::size_t m = lines.size();
  std::vector<std::vector<Point2>> smoothed(m);
  for (std::size_t j = 0; j < m; ++j) smoothed[j].push_back(lines[j].front());
  std::vector<Vertex> v(m);
  std::vector<double> radius(m);
  for (std::size_t k = 1; k + 1 < n; ++k) {
    bool parallel = true;
    for (std::size_t j = 0; j < m; ++j) {
      v[j] = vertex_of(lines[j], k);
      const bool turns = std::abs(v[j].turn_rad) >= kMinTurnRad;
      radius[j] = turns ? max_radius(v[j]) : 0.0;
      parallel = parallel && turns && std::abs(v[j].turn_rad - v[0].turn_rad) < kParallelTurnRad;
    }
    if (parallel && m > 1) {
      // Concentric arcs: lane j lies d_j to the left of lane 0 (along lane 0's incoming normal),
      // so with a common centre its radius is r0 - side * d_j; r0 is the largest that fits all.
      const double side = v[0].turn_rad > 0 ? 1.0 : -1.0;
      std::vector<double> offset(m);
      double r0 = radius[0];
      for (std::size_t j = 0; j < m; ++j) {
        offset[j] = -v[0].u_in.y * (v[j].p.x - v[0].p.x) + v[0].u_in.x * (v[j].p.y - v[0].p.y);
        r0 = std::min(r0, radius[j] + side * offset[j]);
      }
      for (std::size_t j = 0; j < m; ++j) radius[j] = std::max(0.0, r0 - side * offset[j]);
    }
    int chords = 1;
    for (std::size_t j = 0; j < m; ++j) {
      if (radius[j] > 0.0) {
        chords = std::max(chords, chords_needed(radius[j], v[j].turn_rad, max_chord_error_m));
      }
    }
    for (std::size_t j = 0; j < m; ++j) {
      // One chord would stay within the chord error of the arc, and so does the vertex itself.
      if (radius[j] > 0.0 && chords > 1) {
        push_arc(smoothed[j], v[j], radius[j], chords);
      } else {
        push_point(smoothed[j], v[j].p);
      }
    }
  }
  for (std::size_t j = 0; j < m; ++j) {
    // The lane end stays exactly where SUMO has it (an arc may end within rounding of it).
    const Point2& end = lines[j].back();
    std::vector<Point2>& s = smoothed[j];
    if (s.size() >= 2 && std::hypot(s.back().x - end.x, s.back().y - end.y) < kSamePoint_m) {
      s.back() = end;
    } else {
      s.push_back(end);
    }
  }
  return smoothed;
}

}  // namespace s2sim::maps::detail
