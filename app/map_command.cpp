// `s2sim map info|query|render|check MAP ...`: look at a map (a SUMO network path or a bundled
// map name) the way the simulator sees it. Documented in docs/maps.md.

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <numbers>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <s2sim/maps/coverage.h>
#include <s2sim/maps/map_render.h>
#include <s2sim/maps/map_store.h>
#include <s2sim/sim/input_error.h>

#include "commands.h"
#include "option_checks.h"

namespace s2sim::app {
namespace {

using maps::MapLayer;

struct MapArgs {
  std::string map;
  bool no_cache = false;
};

maps::LoadedMap load(const MapArgs& a) {
  return maps::load_map(a.map, {.use_cache = !a.no_cache, .import = {}});
}

void add_map_arguments(CLI::App* cmd, MapArgs& a) {
  cmd->add_option("MAP", a.map, "A SUMO network (.net.xml, .net.xml.gz) or a bundled map name")
      ->required();
  cmd->add_flag("--no-cache", a.no_cache, "Import the network even if a compiled copy is cached");
}

std::string fmt(const char* format, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

// "x,y" -> point; InputError naming the option otherwise.
maps::Point2 parse_point(const std::string& text, const char* option) {
  double x = 0, y = 0;
  char tail = 0;
  if (std::sscanf(text.c_str(), "%lf,%lf%c", &x, &y, &tail) != 2 || !std::isfinite(x) ||
      !std::isfinite(y)) {
    throw InputError(std::string(option) + ": expected x,y in metres, got \"" + text + "\"");
  }
  return {x, y};
}

// OpenCV picks the encoder by the extension and throws a raw cv::Exception for anything else.
void check_image_extension(const std::string& out) {
  std::string ext = std::filesystem::path(out).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext != ".png" && ext != ".jpg" && ext != ".jpeg") {
    throw InputError("--out " + out + ": unknown image format, use .png or .jpg");
  }
}

void print_info(const maps::LoadedMap& loaded) {
  const maps::Map& map = loaded.map;
  const maps::Bounds b = map.bounds();
  std::printf("map:           %s\n", map.name().c_str());
  std::printf("source:        %s\n", map.data().source.c_str());
  for (const std::string& f : map.data().additional_files) {
    std::printf("additional:    %s\n", f.c_str());
  }
  std::printf("content hash:  %s\n", map.data().content_hash.c_str());
  std::printf("bounds:        x [%.1f, %.1f]  y [%.1f, %.1f]  (%.0f m x %.0f m)\n", b.min_x,
              b.max_x, b.min_y, b.max_y, b.max_x - b.min_x, b.max_y - b.min_y);
  std::printf("loaded in:     %.3f s (%s)\n", loaded.seconds,
              loaded.from_cache ? "compiled map from the cache" : "imported from the network");
  std::printf("cache file:    %s\n", loaded.cache_file.c_str());
  std::printf("layers:\n");
  const std::array<MapLayer, 8> order = {MapLayer::kRoadblock,    MapLayer::kRoadblockConnector,
                                         MapLayer::kLane,         MapLayer::kLaneConnector,
                                         MapLayer::kIntersection, MapLayer::kCrosswalk,
                                         MapLayer::kWalkway,      MapLayer::kCarparkArea};
  std::size_t polygons_per_layer[static_cast<int>(MapLayer::kNumLayers)] = {};
  for (const auto& p : map.polygons()) ++polygons_per_layer[static_cast<int>(p.layer)];
  for (MapLayer layer : order) {
    std::string extra;
    if (layer == MapLayer::kIntersection) {
      const auto n = std::count_if(map.intersections().begin(), map.intersections().end(),
                                   [](const maps::Intersection& i) { return i.signalised; });
      extra = "  (" + std::to_string(n) + " signalised)";
    } else if (layer == MapLayer::kLaneConnector) {
      const auto n = std::count_if(map.lanes().begin(), map.lanes().end(), [](const auto& l) {
        return l.is_connector && !l.traffic_light.empty();
      });
      extra = "  (" + std::to_string(n) + " signalised)";
    }
    std::printf("  %-20s %6zu objects %6zu polygons%s\n",
                std::string(maps::layer_name(layer)).c_str(), map.count(layer),
                polygons_per_layer[static_cast<int>(layer)], extra.c_str());
  }
  double lane_km = 0.0;
  for (const auto& l : map.lanes()) {
    if (!l.is_connector) lane_km += l.length_m / 1000.0;
  }
  std::size_t holes = 0;
  for (const auto& p : map.polygons()) holes += p.holes.size();
  const auto s = map.polygon_index().stats();
  std::printf("lane length:   %.1f km\n", lane_km);
  std::printf("polygons:      %zu (%zu holes), index: %zu triangles, %zu cells of %.2f m\n",
              map.polygons().size(), holes, s.triangles, s.cells, s.cell_size_m);
  std::printf("warnings:      %zu\n", map.data().warnings.size());
  for (const std::string& w : map.data().warnings) std::printf("  %s\n", w.c_str());
}

void print_query(const maps::Map& map, const maps::Point2& p, std::optional<double> heading) {
  std::printf("point:         %.3f, %.3f\n", p.x, p.y);
  std::printf("drivable:      %s\n", map.in_drivable_area(p) ? "yes" : "no");
  const auto objects = map.objects_containing(p, maps::kAllLayers);
  if (objects.empty()) std::printf("inside:        nothing\n");
  for (const auto& ref : objects) {
    std::string extra;
    if (ref.layer == MapLayer::kLane || ref.layer == MapLayer::kLaneConnector) {
      const maps::Lane& l = map.lanes()[ref.index];
      extra = "  speed " + fmt("%.2f", l.speed_limit_mps) + " m/s, width " +
              fmt("%.2f", l.width_m) + " m";
      if (l.is_connector) {
        extra += ", " + std::string(maps::turn_direction_name(l.turn));
        if (!l.traffic_light.empty()) {
          extra += ", signal " + l.traffic_light + " link " + std::to_string(l.link_index);
        }
      }
    }
    std::printf("inside:        %-20s %s%s\n", std::string(maps::layer_name(ref.layer)).c_str(),
                map.object_id(ref).c_str(), extra.c_str());
  }
  const maps::Pose2 pose{p.x, p.y, heading.value_or(0.0)};
  const auto near = map.lanes_near(pose, 10.0);
  if (near.empty()) std::printf("nearest lane:  none within 10 m\n");
  for (std::size_t i = 0; i < near.size() && i < 3; ++i) {
    const auto& m = near[i];
    std::printf("nearest lane:  %s  distance %.3f m, progress %.3f m, lateral %+.3f m",
                map.lanes()[m.lane].id.c_str(), m.distance_m, m.progress_m, m.lateral_m);
    if (heading) std::printf(", heading error %.3f rad", m.heading_error_rad);
    std::printf("\n");
  }
}

void print_check(const maps::Map& map, const maps::CoverageReport& r, std::size_t worst) {
  std::printf(
      "coverage check of %s: a %.3f m x %.3f m box every 1 m along %zu lanes and "
      "connectors (%zu narrower than the box skipped)\n",
      map.name().c_str(), sim::pacifica_parameters().length(), sim::pacifica_parameters().width,
      r.lanes_checked, r.lanes_skipped_narrow);
  std::printf("points outside: %zu of %zu (centres and corners)\n", r.points_outside, r.points);
  std::printf("boxes outside by reason:\n");
  for (int k = 0; k < static_cast<int>(maps::CoverageReason::kNumReasons); ++k) {
    std::printf(
        "  %-12s %zu\n",
        std::string(maps::coverage_reason_name(static_cast<maps::CoverageReason>(k))).c_str(),
        r.failures_by_reason[k]);
  }
  if (!r.failures.empty()) {
    std::printf(
        "worst places (unexplained first, then curve, turnaround, map_edge; each by "
        "distance outside):\n");
    std::printf("  %-28s %9s %22s %8s %10s  %s\n", "lane", "at [m]", "box centre x, y", "outside",
                "by [m]", "reason");
  }
  for (std::size_t i = 0; i < r.failures.size() && i < worst; ++i) {
    const auto& f = r.failures[i];
    std::string which;
    static const char* const kCorner[] = {"FL", "RL", "RR", "FR", "C"};
    for (int k = 0; k < 5; ++k) {
      if (f.outside & (1u << k)) which += (which.empty() ? "" : "+") + std::string(kCorner[k]);
    }
    std::printf("  %-28s %9.1f %11.2f,%10.2f %8s %10.3f  %s\n", map.lanes()[f.lane].id.c_str(),
                f.progress_m, f.box_center.x, f.box_center.y, which.c_str(), f.worst_distance_m,
                std::string(maps::coverage_reason_name(f.reason)).c_str());
  }
  std::printf("coverage: %.2f%% (%zu of %zu boxes inside)\n", r.percent_inside(), r.boxes_inside,
              r.boxes);
}

}  // namespace

void add_map_command(CLI::App& app) {
  CLI::App* map = app.add_subcommand("map", "Inspect a map: info, query, render, check");
  map->require_subcommand(1);

  auto info_args = std::make_shared<MapArgs>();
  CLI::App* info = map->add_subcommand("info", "Counts per layer, bounds, load time");
  add_map_arguments(info, *info_args);
  info->callback([info_args] { print_info(load(*info_args)); });

  struct QueryArgs {
    MapArgs map;
    double x = 0, y = 0;
    std::optional<double> heading;
  };
  auto query_args = std::make_shared<QueryArgs>();
  CLI::App* query = map->add_subcommand("query", "Which layers and lanes contain a point");
  add_map_arguments(query, query_args->map);
  query->add_option("x", query_args->x, "x in metres (map frame)")
      ->required()
      ->check(finite_in(-1e9, 1e9));
  query->add_option("y", query_args->y, "y in metres (map frame)")
      ->required()
      ->check(finite_in(-1e9, 1e9));
  query
      ->add_option("--heading", query_args->heading,
                   "Heading in radians (CCW from +x) for lane heading errors")
      ->check(finite_in(-1e3, 1e3));
  query->callback([query_args] {
    const maps::LoadedMap loaded = load(query_args->map);
    print_query(loaded.map, {query_args->x, query_args->y}, query_args->heading);
  });

  struct RenderArgs {
    MapArgs map;
    std::string out;
    std::string center;
    std::optional<double> size;
    int pixels = 1600;
  };
  auto render_args = std::make_shared<RenderArgs>();
  CLI::App* render = map->add_subcommand("render", "Draw the map as a PNG picture with a legend");
  add_map_arguments(render, render_args->map);
  render->add_option("--out", render_args->out, "The PNG file to write")->required();
  render->add_option("--center", render_args->center, "Centre of the view: x,y in metres");
  render->add_option("--size", render_args->size, "Side of the square view in metres");
  render->add_option("--pixels", render_args->pixels, "Side of the picture in pixels")
      ->check(CLI::Range(64, 16384));
  render->callback([render_args] {
    check_image_extension(render_args->out);
    maps::RenderOptions o;
    if (!render_args->center.empty()) o.center = parse_point(render_args->center, "--center");
    if (render_args->size) {
      if (!(*render_args->size > 0.0) || !std::isfinite(*render_args->size)) {
        throw InputError("--size: expected a positive number of metres");
      }
      o.size_m = render_args->size;
    }
    o.size_px = render_args->pixels;
    const maps::LoadedMap loaded = load(render_args->map);
    maps::render_map_png(loaded.map, o, render_args->out);
    std::printf("wrote %s\n", render_args->out.c_str());
  });

  struct CheckArgs {
    MapArgs map;
    double step = 1.0;
    std::size_t worst = 20;
  };
  auto check_args = std::make_shared<CheckArgs>();
  CLI::App* check = map->add_subcommand(
      "check", "Drivable-area coverage: a Pacifica box every metre along every lane");
  add_map_arguments(check, check_args->map);
  check->add_option("--step", check_args->step, "Spacing of the boxes along a lane (m)")
      ->check(finite_in(0.05, 100.0));
  check->add_option("--worst", check_args->worst, "How many of the worst places to list")
      ->check(whole_in(0, 1000000));
  check->callback([check_args] {
    const maps::LoadedMap loaded = load(check_args->map);
    maps::CoverageOptions o;
    o.step_m = check_args->step;
    print_check(loaded.map, maps::check_coverage(loaded.map, o), check_args->worst);
  });
}

}  // namespace s2sim::app
