// Draws one replay frame: the BEV panel (map, objects, ego, trajectories, infractions) and the
// strip below it (scene, time, sub-scores, the explanation).

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <opencv2/imgproc.hpp>

#include <s2sim/replay/run_comparison.h>

#include "number_text.h"
#include "replay_frame.h"

namespace s2sim::replay {
namespace {

constexpr int kStripHeightPx = 160;
constexpr double kStepSeconds = 0.1;

cv::Scalar bgr(const std::array<std::uint8_t, 3>& c) {
  return {static_cast<double>(c[0]), static_cast<double>(c[1]), static_cast<double>(c[2])};
}

// Light-theme map classes of sensors::class_id_image: nothing, drivable, intersection, lane,
// lane connector, crosswalk, centreline, lane boundary.
constexpr std::array<std::array<std::uint8_t, 3>, 8> kMapPalette = {{{238, 238, 238},
                                                                     {196, 196, 196},
                                                                     {186, 182, 196},
                                                                     {208, 208, 208},
                                                                     {204, 206, 212},
                                                                     {160, 160, 160},
                                                                     {232, 232, 232},
                                                                     {140, 140, 140}}};

cv::Scalar object_colour(scenarios::ObjectType type) {
  switch (type) {
    case scenarios::ObjectType::kVehicle:
      return {170, 110, 50};
    case scenarios::ObjectType::kPedestrian:
      return {0, 190, 210};
    case scenarios::ObjectType::kBicycle:
      return {140, 170, 0};
    default:
      return {110, 110, 110};
  }
}

class Painter {
 public:
  Painter(cv::Mat& image, const BevView& view) : image_(image), view_(view) {}

  cv::Point pixel(double x, double y) const {
    const auto [col, row] = view_.to_pixel(x, y);
    return {static_cast<int>(std::lround(col)), static_cast<int>(std::lround(row))};
  }
  std::vector<cv::Point> polygon(const std::array<sim::Point2, 4>& corners) const {
    std::vector<cv::Point> p;
    for (const sim::Point2& c : corners) p.push_back(pixel(c.x, c.y));
    return p;
  }
  void fill_box(const sim::OrientedBox& box, const cv::Scalar& colour) {
    const auto p = polygon(box.corners());
    cv::fillConvexPoly(image_, p, colour, cv::LINE_AA);
  }
  void outline_box(const sim::OrientedBox& box, const cv::Scalar& colour, int thickness) {
    const std::vector<std::vector<cv::Point>> p = {polygon(box.corners())};
    cv::polylines(image_, p, true, colour, thickness, cv::LINE_AA);
  }
  // `origin`: whether the path starts at the t0 rear axle (plans and the logged future do).
  void path(const std::vector<sim::Pose2>& poses, const cv::Scalar& colour, int thickness,
            bool origin, bool dots) {
    std::vector<cv::Point> p;
    if (origin) p.push_back(pixel(0, 0));
    for (const sim::Pose2& q : poses) p.push_back(pixel(q.x, q.y));
    if (p.size() >= 2)
      cv::polylines(image_, std::vector<std::vector<cv::Point>>{p}, false, colour, thickness,
                    cv::LINE_AA);
    if (dots) {
      for (std::size_t i = origin ? 1 : 0; i < p.size(); ++i) {
        cv::circle(image_, p[i], 3, colour, cv::FILLED, cv::LINE_AA);
      }
    }
  }
  void label(const std::string& text, cv::Point at, const cv::Scalar& colour) {
    cv::putText(image_, text, at + cv::Point(1, 1), cv::FONT_HERSHEY_SIMPLEX, 0.45, {255, 255, 255},
                3, cv::LINE_AA);
    cv::putText(image_, text, at, cv::FONT_HERSHEY_SIMPLEX, 0.45, colour, 1, cv::LINE_AA);
  }

  cv::Mat& image() { return image_; }

 private:
  cv::Mat& image_;
  const BevView& view_;
};

sim::OrientedBox ego_box_at(const ReplayScene& s, const sim::Pose2& rear_axle) {
  const double d = s.ego_rear_axle_to_center_m;
  return {{rear_axle.x + d * std::cos(rear_axle.heading),
           rear_axle.y + d * std::sin(rear_axle.heading), rear_axle.heading},
          s.ego_length_m,
          s.ego_width_m};
}

void draw_map(cv::Mat& panel, const ReplayScene& s, const BevView& view) {
  const bool have_map =
      s.map_classes.size() == static_cast<std::size_t>(view.width_px) * view.height_px;
  for (int r = 0; r < view.height_px; ++r) {
    auto* row = panel.ptr<cv::Vec3b>(r);
    for (int c = 0; c < view.width_px; ++c) {
      const std::uint8_t id =
          have_map ? s.map_classes[static_cast<std::size_t>(r) * view.width_px + c] : 0;
      const auto& colour = kMapPalette[std::min<std::size_t>(id, kMapPalette.size() - 1)];
      row[c] = {colour[0], colour[1], colour[2]};
    }
  }
}

void draw_events(Painter& p, const ReplayScene& s, std::size_t step) {
  const cv::Scalar red = bgr(ReplayColours::kInfraction);
  if (s.simulated.empty()) return;
  int labels = 0;  // events on one object get their labels one under the other
  for (const ReplayEvent& e : s.events) {
    if (static_cast<std::size_t>(e.step) > step) continue;
    const std::size_t at =
        std::min<std::size_t>(static_cast<std::size_t>(e.step), s.simulated.size() - 1);
    if (e.kind == ReplayEvent::Kind::kOffRoad) {
      const sim::OrientedBox box = ego_box_at(s, s.simulated[at]);
      p.outline_box(box, red, 2);
      const auto corners = box.corners();
      for (int c = 0; c < 4; ++c) {
        if (e.corners & (1u << c)) {
          cv::circle(p.image(), p.pixel(corners[c].x, corners[c].y), 6, red, 2, cv::LINE_AA);
        }
      }
      continue;
    }
    if (e.kind == ReplayEvent::Kind::kTimeToCollision) {
      const sim::Pose2& q = s.simulated[at];
      const double ahead = s.simulated_speed[at] * e.projection_steps * kStepSeconds;
      const sim::Pose2 projected{q.x + ahead * std::cos(q.heading),
                                 q.y + ahead * std::sin(q.heading), q.heading};
      p.outline_box(ego_box_at(s, projected), red, 1);
    }
    // The object involved, where it is at this step, with its token and class.
    if (s.objects.empty()) continue;
    const std::vector<ReplayObject>& now = s.objects[std::min(step, s.objects.size() - 1)];
    for (const ReplayObject& o : now) {
      if (o.token != e.object_token) continue;
      p.outline_box(o.box, red, 3);
      const cv::Point at_px =
          p.pixel(o.box.center.x, o.box.center.y) + cv::Point(12, -10 + 16 * labels++);
      p.label((e.kind == ReplayEvent::Kind::kCollision ? "collision: " : "TTC: ") + o.token + " (" +
                  e.object_type + ")",
              at_px, red);
    }
  }
}

void draw_strip(cv::Mat& strip, const ReplayScene& s, std::size_t step) {
  strip.setTo(cv::Scalar(250, 250, 250));
  const auto text = [&](const std::string& t, int x, int y, const cv::Scalar& colour,
                        double scale = 0.45) {
    cv::putText(strip, t, {x, y}, cv::FONT_HERSHEY_SIMPLEX, scale, colour, 1, cv::LINE_AA);
  };
  const double t = static_cast<double>(step) * kStepSeconds;
  const double speed = s.simulated_speed.empty() ? 0.0 : s.simulated_speed[step];
  text(s.token + "  " + s.run_label + "  map " + s.map_name + "  command " + s.command, 8, 20,
       {30, 30, 30});
  text("t = " + fixed_decimals(t, 1) + " s / " +
           fixed_decimals((s.simulated.size() - 1) * kStepSeconds, 1) +
           " s   v = " + fixed_decimals(speed, 1) + " m/s",
       8, 42, {30, 30, 30});
  int x = 8;
  for (const auto& [column, value] : s.scores) {
    if (std::isnan(value)) continue;
    const bool bad = column != "score" && column != "ego_progress" && value < 1.0;
    const std::string cell = column_abbreviation(column, s.mode) + " " + fixed_decimals(value, 2);
    text(cell, x, 66, bad ? bgr(ReplayColours::kInfraction) : cv::Scalar(30, 30, 30));
    x += 12 + 8 * static_cast<int>(cell.size());
  }
  int y = 90;
  for (const auto& [metric, why] : s.reasons) {
    if (y > kStripHeightPx - 12) break;
    std::string line = column_abbreviation(metric, s.mode) + ": " + why;
    if (line.size() > 95) line = line.substr(0, 92) + "...";
    text(line, 8, y, bgr(ReplayColours::kInfraction), 0.4);
    y += 18;
  }
  // Time bar along the bottom edge.
  const int width = static_cast<int>(std::lround(
      strip.cols * (s.simulated.size() > 1 ? t / ((s.simulated.size() - 1) * kStepSeconds) : 1.0)));
  cv::rectangle(strip, {0, kStripHeightPx - 4}, {width, kStripHeightPx - 1},
                bgr(ReplayColours::kEgo), cv::FILLED);
}

void draw_legend(Painter& p, const ReplayScene& s) {
  p.label("plan", {10, 20}, bgr(ReplayColours::kPlan));
  p.label("human", {60, 20}, bgr(ReplayColours::kHuman));
  p.label("PDM-Closed", {125, 20}, bgr(ReplayColours::kPdmClosed));
  p.label("ego", {230, 20}, bgr(ReplayColours::kEgo));
  if (!s.predicted_boxes.empty()) p.label("detected", {270, 20}, bgr(ReplayColours::kPredicted));
}

// The camera panel right of the BEV, at the top: CAM_F0 from the simulated ego at this step.
void draw_camera(cv::Mat& image, const ReplayScene& s, std::size_t step) {
  const std::size_t k = std::min(step, s.camera_rgb.size() - 1);
  const cv::Mat rgb(s.camera_height_px, s.camera_width_px, CV_8UC3,
                    const_cast<std::uint8_t*>(s.camera_rgb[k].data()));
  cv::Mat target = image(cv::Rect(s.view.width_px, 0, s.camera_width_px, s.camera_height_px));
  cv::cvtColor(rgb, target, cv::COLOR_RGB2BGR);
  cv::putText(image, "CAM_F0, simulated ego (plan in blue)",
              cv::Point(s.view.width_px + 8, s.camera_height_px + 22), cv::FONT_HERSHEY_SIMPLEX,
              0.5, cv::Scalar(230, 230, 230), 1, cv::LINE_AA);
}

}  // namespace

cv::Mat render_frame_mat(const ReplayScene& s, int step_in) {
  const BevView& view = s.view;
  const bool camera = !s.camera_rgb.empty();
  const int width = view.width_px + (camera ? s.camera_width_px : 0);
  cv::Mat image(view.height_px + kStripHeightPx, width, CV_8UC3, cv::Scalar(30, 30, 30));
  cv::Mat panel = image(cv::Rect(0, 0, view.width_px, view.height_px));
  cv::Mat strip = image(cv::Rect(0, view.height_px, width, kStripHeightPx));
  const std::size_t step = std::min<std::size_t>(static_cast<std::size_t>(std::max(step_in, 0)),
                                                 s.simulated.empty() ? 0 : s.simulated.size() - 1);
  draw_map(panel, s, view);
  Painter p(panel, view);
  if (step < s.objects.size()) {
    for (const ReplayObject& o : s.objects[step]) {
      p.fill_box(o.box, object_colour(o.type));
      p.outline_box(o.box, {40, 40, 40}, 1);
    }
  }
  // The policy's detections are at t0: shown while the world has not moved far from them.
  if (step < 5) {
    for (const sim::OrientedBox& b : s.predicted_boxes) {
      p.outline_box(b, bgr(ReplayColours::kPredicted), 2);
    }
  }
  p.path(s.human, bgr(ReplayColours::kHuman), 2, true, true);
  p.path(s.pdm_closed, bgr(ReplayColours::kPdmClosed), 2, false, false);
  p.path(s.plan, bgr(ReplayColours::kPlan), 2, true, true);
  if (!s.simulated.empty()) {
    // Where the ego has been: every 0.5 s footprint so far, then the current one filled.
    for (std::size_t k = 0; k < step; k += 5)
      p.outline_box(ego_box_at(s, s.simulated[k]), bgr(ReplayColours::kEgo), 1);
    const std::vector<sim::Pose2> travelled(s.simulated.begin(), s.simulated.begin() + step + 1);
    p.path(travelled, bgr(ReplayColours::kEgo), 2, false, false);
    const sim::OrientedBox ego = ego_box_at(s, s.simulated[step]);
    p.fill_box(ego, bgr(ReplayColours::kEgo));
    p.outline_box(ego, {0, 70, 140}, 1);
  }
  draw_events(p, s, step);
  draw_legend(p, s);
  if (camera) draw_camera(image, s, step);
  draw_strip(strip, s, step);
  return image;
}

Frame render_replay_frame(const ReplayScene& scene, int step) {
  const cv::Mat m = render_frame_mat(scene, step);
  Frame f{m.cols, m.rows, {}};
  f.bgr.assign(m.data, m.data + m.total() * m.elemSize());
  return f;
}

}  // namespace s2sim::replay
