#include "s2sim/maps/map.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <unordered_map>

#include <s2sim/maps/centreline.h>

#include "byte_io.h"

namespace s2sim::maps {
namespace {

constexpr std::array<std::string_view, 7> kTurnNames = {
    "straight", "left", "right", "partial_left", "partial_right", "turnaround", "unknown"};

// Uniform grid over lane centreline segments for radius queries.
class SegmentGrid {
 public:
  void build(const std::vector<Lane>& lanes) {
    double min_x = std::numeric_limits<double>::infinity(), min_y = min_x;
    double max_x = -min_x, max_y = -min_x;
    for (const Lane& l : lanes) {
      for (const Point2& p : l.centreline) {
        min_x = std::min(min_x, p.x), min_y = std::min(min_y, p.y);
        max_x = std::max(max_x, p.x), max_y = std::max(max_y, p.y);
      }
    }
    if (lanes.empty()) return;
    origin_x_ = min_x;
    origin_y_ = min_y;
    const double w = std::max(max_x - min_x, 1.0), h = std::max(max_y - min_y, 1.0);
    cell_ = std::max(kCell, std::sqrt(w * h / 4.0e6));
    nx_ = static_cast<int>(w / cell_) + 1;
    ny_ = static_cast<int>(h / cell_) + 1;
    std::vector<std::pair<std::uint32_t, std::uint32_t>> pairs;  // (cell, lane)
    for (std::uint32_t li = 0; li < lanes.size(); ++li) {
      const auto& c = lanes[li].centreline;
      for (std::size_t i = 0; i + 1 < c.size(); ++i) {
        const int x0 = cx(std::min(c[i].x, c[i + 1].x)), x1 = cx(std::max(c[i].x, c[i + 1].x));
        const int y0 = cy(std::min(c[i].y, c[i + 1].y)), y1 = cy(std::max(c[i].y, c[i + 1].y));
        for (int y = y0; y <= y1; ++y) {
          for (int x = x0; x <= x1; ++x) {
            pairs.emplace_back(static_cast<std::uint32_t>(y * nx_ + x), li);
          }
        }
      }
    }
    std::sort(pairs.begin(), pairs.end());
    pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
    start_.assign(static_cast<std::size_t>(nx_) * ny_ + 1, 0);
    for (const auto& pr : pairs) ++start_[pr.first + 1];
    for (std::size_t i = 1; i < start_.size(); ++i) start_[i] += start_[i - 1];
    items_.resize(pairs.size());
    for (std::size_t i = 0; i < pairs.size(); ++i) items_[i] = pairs[i].second;
  }

  // Lanes with a segment whose bounding box meets the square around p; unsorted, unique.
  void lanes_near(const Point2& p, double r, std::vector<std::uint32_t>& out) const {
    if (start_.empty() || !std::isfinite(p.x) || !std::isfinite(p.y)) return;
    const int x0 = cx(p.x - r), x1 = cx(p.x + r), y0 = cy(p.y - r), y1 = cy(p.y + r);
    for (int y = y0; y <= y1; ++y) {
      for (int x = x0; x <= x1; ++x) {
        const std::size_t c = static_cast<std::size_t>(y) * nx_ + x;
        for (std::uint32_t k = start_[c]; k < start_[c + 1]; ++k) out.push_back(items_[k]);
      }
    }
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
  }

 private:
  static constexpr double kCell = 8.0;
  int cx(double x) const {
    return std::clamp(static_cast<int>(std::floor((x - origin_x_) / cell_)), 0, nx_ - 1);
  }
  int cy(double y) const {
    return std::clamp(static_cast<int>(std::floor((y - origin_y_) / cell_)), 0, ny_ - 1);
  }
  double origin_x_ = 0, origin_y_ = 0, cell_ = kCell;
  int nx_ = 1, ny_ = 1;
  std::vector<std::uint32_t> start_, items_;
};

}  // namespace

std::string_view turn_direction_name(TurnDirection dir) {
  return kTurnNames.at(static_cast<std::size_t>(dir));
}

struct Map::Index {
  PolygonIndex polygons;
  PolygonIndex drivable;  // the drivable layers alone, for in_drivable_area
  SegmentGrid segments;
  std::unordered_map<std::string, std::uint32_t> lane_by_id, roadblock_by_id, intersection_by_id;
  Bounds bounds;
  // The all-layer index answers the less frequent lane and object queries: 2 m cells keep its
  // memory at a quarter of the drivable index's 1 m grid.
  static constexpr double kAllLayersCell = 2.0;
  explicit Index(const std::vector<MapPolygon>& p)
      : polygons(p, kAllLayersCell), drivable(polygons_of_layers(p, kDrivableLayers)) {}
  Index(const std::vector<MapPolygon>& p, std::string_view all_state,
        std::string_view drivable_state)
      : polygons(PolygonIndex::from_built_state(p, all_state)),
        drivable(PolygonIndex::from_built_state(polygons_of_layers(p, kDrivableLayers),
                                                drivable_state)) {}
  static std::vector<MapPolygon> polygons_of_layers(const std::vector<MapPolygon>& all,
                                                    LayerMask layers) {
    std::vector<MapPolygon> out;
    for (const MapPolygon& p : all) {
      if (layer_bit(p.layer) & layers) out.push_back(p);
    }
    return out;
  }
};

Map::Map(MapData data) : data_(std::move(data)) {
  index_ = std::make_unique<Index>(data_.polygons);
  index_lookups();
}

Map::Map(MapData data, std::string_view built_indices) : data_(std::move(data)) {
  detail::Reader r(built_indices);
  const std::string_view all = r.view64();
  const std::string_view drivable = r.view64();
  if (!r.ok() || !r.at_end()) throw std::invalid_argument("Map: stored indices are truncated");
  index_ = std::make_unique<Index>(data_.polygons, all, drivable);
  index_lookups();
}

std::string Map::built_indices() const {
  detail::Writer w;
  w.str64(index_->polygons.built_state());
  w.str64(index_->drivable.built_state());
  return w.take();
}

void Map::index_lookups() {
  for (std::uint32_t i = 0; i < data_.lanes.size(); ++i) index_->lane_by_id[data_.lanes[i].id] = i;
  for (std::uint32_t i = 0; i < data_.roadblocks.size(); ++i) {
    index_->roadblock_by_id[data_.roadblocks[i].id] = i;
  }
  for (std::uint32_t i = 0; i < data_.intersections.size(); ++i) {
    index_->intersection_by_id[data_.intersections[i].id] = i;
  }
  index_->segments.build(data_.lanes);
  Bounds b{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
           -std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
  const auto add = [&](const Point2& p) {
    b.min_x = std::min(b.min_x, p.x), b.min_y = std::min(b.min_y, p.y);
    b.max_x = std::max(b.max_x, p.x), b.max_y = std::max(b.max_y, p.y);
  };
  for (const MapPolygon& poly : data_.polygons) {
    for (const Point2& p : poly.ring) add(p);
  }
  for (const Lane& l : data_.lanes) {
    for (const Point2& p : l.centreline) add(p);
  }
  if (!std::isfinite(b.min_x)) b = {};
  index_->bounds = b;
}

Map::~Map() = default;
Map::Map(Map&&) noexcept = default;
Map& Map::operator=(Map&&) noexcept = default;

const PolygonIndex& Map::polygon_index() const {
  return index_->polygons;
}
Bounds Map::bounds() const {
  return index_->bounds;
}

namespace {
template <typename M>
std::optional<std::uint32_t> lookup(const M& m, std::string_view id) {
  const auto it = m.find(std::string(id));
  if (it == m.end()) return std::nullopt;
  return it->second;
}
}  // namespace

std::optional<std::uint32_t> Map::find_lane(std::string_view id) const {
  return lookup(index_->lane_by_id, id);
}
std::optional<std::uint32_t> Map::find_roadblock(std::string_view id) const {
  return lookup(index_->roadblock_by_id, id);
}
std::optional<std::uint32_t> Map::find_intersection(std::string_view id) const {
  return lookup(index_->intersection_by_id, id);
}

MapObjectRef Map::owner(std::uint32_t polygon_index) const {
  return {data_.polygons.at(polygon_index).layer, data_.polygon_owner.at(polygon_index)};
}

const std::string& Map::object_id(const MapObjectRef& ref) const {
  switch (ref.layer) {
    case MapLayer::kLane:
    case MapLayer::kLaneConnector:
      return data_.lanes.at(ref.index).id;
    case MapLayer::kRoadblock:
    case MapLayer::kRoadblockConnector:
      return data_.roadblocks.at(ref.index).id;
    case MapLayer::kIntersection:
      return data_.intersections.at(ref.index).id;
    case MapLayer::kCrosswalk:
      return data_.crosswalks.at(ref.index).id;
    case MapLayer::kWalkway:
      return data_.walkways.at(ref.index).id;
    case MapLayer::kCarparkArea:
      return data_.carparks.at(ref.index).id;
    default:
      break;
  }
  throw std::out_of_range("object_id: bad layer");
}

std::size_t Map::count(MapLayer layer) const {
  switch (layer) {
    case MapLayer::kLane:
      return static_cast<std::size_t>(std::count_if(data_.lanes.begin(), data_.lanes.end(),
                                                    [](const Lane& l) { return !l.is_connector; }));
    case MapLayer::kLaneConnector:
      return static_cast<std::size_t>(std::count_if(data_.lanes.begin(), data_.lanes.end(),
                                                    [](const Lane& l) { return l.is_connector; }));
    case MapLayer::kRoadblock:
      return static_cast<std::size_t>(
          std::count_if(data_.roadblocks.begin(), data_.roadblocks.end(),
                        [](const Roadblock& r) { return !r.is_connector; }));
    case MapLayer::kRoadblockConnector:
      return static_cast<std::size_t>(
          std::count_if(data_.roadblocks.begin(), data_.roadblocks.end(),
                        [](const Roadblock& r) { return r.is_connector; }));
    case MapLayer::kIntersection:
      return data_.intersections.size();
    case MapLayer::kCrosswalk:
      return data_.crosswalks.size();
    case MapLayer::kWalkway:
      return data_.walkways.size();
    case MapLayer::kCarparkArea:
      return data_.carparks.size();
    default:
      return 0;
  }
}

std::vector<MapPolygon> Map::layer_polygons(MapLayer layer) const {
  std::vector<MapPolygon> out;
  for (const MapPolygon& p : data_.polygons) {
    if (p.layer == layer) out.push_back(p);
  }
  return out;
}

bool Map::in_drivable_area(const Point2& p) const {
  return index_->drivable.any_contains(p, kDrivableLayers);
}

std::vector<MapObjectRef> Map::objects_containing(const Point2& p, LayerMask layers) const {
  std::vector<std::uint32_t> hits;
  index_->polygons.polygons_containing(p, layers, hits);
  std::vector<MapObjectRef> out;
  for (std::uint32_t h : hits) out.push_back(owner(h));
  std::sort(out.begin(), out.end(), [](const MapObjectRef& a, const MapObjectRef& b) {
    return a.layer != b.layer ? a.layer < b.layer : a.index < b.index;
  });
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

std::vector<std::uint32_t> Map::lanes_containing(const Point2& p) const {
  std::vector<std::uint32_t> hits;
  index_->polygons.polygons_containing(p, kLaneLayers, hits);
  std::vector<std::uint32_t> out;
  for (std::uint32_t h : hits) out.push_back(data_.polygon_owner[h]);
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

std::vector<MapPolygon> Map::proximal_polygons(const Point2& center, double half_size_m,
                                               LayerMask layers) const {
  std::vector<std::uint32_t> hits;
  index_->polygons.polygons_intersecting_box({center.x - half_size_m, center.y - half_size_m},
                                             {center.x + half_size_m, center.y + half_size_m},
                                             layers, hits);
  std::vector<MapPolygon> out;
  out.reserve(hits.size());
  for (std::uint32_t h : hits) out.push_back(data_.polygons[h]);
  return out;
}

std::vector<MapObjectRef> Map::proximal_objects(const Point2& center, double half_size_m,
                                                LayerMask layers) const {
  std::vector<std::uint32_t> hits;
  index_->polygons.polygons_intersecting_box({center.x - half_size_m, center.y - half_size_m},
                                             {center.x + half_size_m, center.y + half_size_m},
                                             layers, hits);
  std::vector<MapObjectRef> out;
  for (std::uint32_t h : hits) {
    const MapObjectRef ref = owner(h);
    if (std::find(out.begin(), out.end(), ref) == out.end()) out.push_back(ref);
  }
  return out;
}

double Map::distance_to_object(const MapObjectRef& ref, const Point2& p) const {
  const std::vector<std::uint32_t>* polys = nullptr;
  switch (ref.layer) {
    case MapLayer::kLane:
    case MapLayer::kLaneConnector:
      polys = &data_.lanes.at(ref.index).polygons;
      break;
    case MapLayer::kRoadblock:
    case MapLayer::kRoadblockConnector:
      polys = &data_.roadblocks.at(ref.index).polygons;
      break;
    case MapLayer::kIntersection:
      polys = &data_.intersections.at(ref.index).polygons;
      break;
    case MapLayer::kCrosswalk:
      polys = &data_.crosswalks.at(ref.index).polygons;
      break;
    case MapLayer::kWalkway:
      polys = &data_.walkways.at(ref.index).polygons;
      break;
    case MapLayer::kCarparkArea:
      polys = &data_.carparks.at(ref.index).polygons;
      break;
    default:
      break;
  }
  double best = std::numeric_limits<double>::infinity();
  if (polys) {
    for (std::uint32_t i : *polys) best = std::min(best, index_->polygons.distance(i, p));
  }
  return best;
}

std::vector<LaneMatch> Map::lanes_near(const Pose2& pose, double radius_m,
                                       bool include_connectors) const {
  std::vector<std::uint32_t> candidates;
  const Point2 p{pose.x, pose.y};
  index_->segments.lanes_near(p, radius_m, candidates);
  std::vector<LaneMatch> out;
  for (std::uint32_t li : candidates) {
    const Lane& lane = data_.lanes[li];
    if (lane.is_connector && !include_connectors) continue;
    const PolylinePosition pos = locate_on_polyline(lane.centreline, p);
    if (!(pos.distance_m <= radius_m)) continue;
    LaneMatch m;
    m.lane = li;
    m.distance_m = pos.distance_m;
    m.progress_m = pos.progress_m;
    m.lateral_m = pos.lateral_m;
    const double heading = polyline_vertex_heading(lane.centreline, pos.segment);
    m.heading_error_rad = std::abs(sim::normalize_angle(pose.heading - heading));
    out.push_back(m);
  }
  std::sort(out.begin(), out.end(), [](const LaneMatch& a, const LaneMatch& b) {
    return a.distance_m != b.distance_m ? a.distance_m < b.distance_m : a.lane < b.lane;
  });
  return out;
}

std::optional<LaneMatch> Map::nearest_lane(const Pose2& pose, double max_distance_m,
                                           double max_heading_error_rad,
                                           bool include_connectors) const {
  for (const LaneMatch& m : lanes_near(pose, max_distance_m, include_connectors)) {
    if (m.heading_error_rad <= max_heading_error_rad) return m;
  }
  return std::nullopt;
}

}  // namespace s2sim::maps
