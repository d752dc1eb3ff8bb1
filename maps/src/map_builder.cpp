#include "map_builder.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>
#include <unordered_set>

#include <s2sim/maps/centreline.h>
#include <s2sim/sim/input_error.h>

#include "lane_area.h"
#include "lane_smoothing.h"

namespace s2sim::maps::detail {
namespace {

constexpr double kDefaultParkingWidth = 3.2;  // SUMO_const_laneWidth

TurnDirection turn_of(char dir) {
  switch (dir) {
    case 's':
      return TurnDirection::kStraight;
    case 'l':
      return TurnDirection::kLeft;
    case 'r':
      return TurnDirection::kRight;
    case 'L':
      return TurnDirection::kPartialLeft;
    case 'R':
      return TurnDirection::kPartialRight;
    case 't':
      return TurnDirection::kTurnaround;
    default:
      return TurnDirection::kUnknown;
  }
}

// ":J_w0" -> "J", ":J_c1" -> "J", ":J_3_0" -> "J" (junction ids may contain '_').
std::string junction_of_internal_id(const std::string& id, int suffix_parts) {
  std::string s = id.substr(id.starts_with(':') ? 1 : 0);
  for (int k = 0; k < suffix_parts; ++k) {
    const auto us = s.rfind('_');
    if (us == std::string::npos) return "";
    s.resize(us);
  }
  return s;
}

std::string at_line(const std::string& file, int line) {
  return file + ":" + std::to_string(line);
}

class Builder {
 public:
  Builder(const SumoNet& net, double gap, double chord_error)
      : net_(net), gap_(gap), chord_error_(chord_error) {}

  MapData build() {
    find_genuine_walking_areas();
    collect_lanes();
    connect_lanes();
    drop_zero_length_connectors();
    link_roadblocks();
    build_intersections();
    build_lane_and_roadblock_areas();
    build_pedestrian_areas();
    build_carparks();
    return std::move(map_);
  }

 private:
  void warn(std::string msg) { map_.warnings.push_back(std::move(msg)); }

  std::uint32_t add_polygons(MapLayer layer, const std::string& id, std::uint32_t owner,
                             const std::vector<Area>& areas) {
    std::uint32_t first = static_cast<std::uint32_t>(map_.polygons.size());
    for (const Area& a : areas) {
      map_.polygons.push_back({id, layer, a.outer, a.holes});
      map_.polygon_owner.push_back(owner);
    }
    return first;
  }

  std::vector<std::uint32_t> polygons_of(MapLayer layer, const std::string& id, std::uint32_t owner,
                                         const std::vector<Area>& areas) {
    const std::uint32_t first = add_polygons(layer, id, owner, areas);
    std::vector<std::uint32_t> out;
    for (std::uint32_t i = first; i < map_.polygons.size(); ++i) out.push_back(i);
    return out;
  }

  // netconvert also writes walking areas where no sidewalk or crossing meets (e.g. between road
  // lanes that merely allow pedestrians); only those linked to a sidewalk or crossing are real.
  void find_genuine_walking_areas() {
    std::unordered_set<std::string> pedestrian_edges, walking_edges;
    for (const SumoEdge& e : net_.edges) {
      if (e.function == EdgeFunction::kWalkingArea) walking_edges.insert(e.id);
      if (e.function == EdgeFunction::kCrossing) pedestrian_edges.insert(e.id);
      if (e.function == EdgeFunction::kNormal) {
        for (const SumoLane& l : e.lanes) {
          if (!l.road && l.pedestrian) pedestrian_edges.insert(e.id);
        }
      }
    }
    for (const SumoConnection& c : net_.connections) {
      if (walking_edges.contains(c.from_edge) && pedestrian_edges.contains(c.to_edge)) {
        genuine_walking_areas_.insert(c.from_edge);
      }
      if (walking_edges.contains(c.to_edge) && pedestrian_edges.contains(c.from_edge)) {
        genuine_walking_areas_.insert(c.to_edge);
      }
    }
  }

  void collect_lanes() {
    for (const SumoEdge& edge : net_.edges) {
      if (edge.function != EdgeFunction::kNormal && edge.function != EdgeFunction::kInternal) {
        continue;
      }
      const bool connector = edge.function == EdgeFunction::kInternal;
      std::vector<const SumoLane*> road;
      for (const SumoLane& l : edge.lanes) {
        if (l.road) road.push_back(&l);
      }
      if (road.empty()) continue;
      std::sort(road.begin(), road.end(),
                [](const SumoLane* a, const SumoLane* b) { return a->index < b->index; });
      Roadblock rb;
      rb.id = edge.id;
      rb.is_connector = connector;
      rb.from_junction = edge.from_junction;
      rb.to_junction = edge.to_junction;
      const auto rb_index = static_cast<std::uint32_t>(map_.roadblocks.size());
      std::vector<std::vector<Point2>> shapes;
      for (const SumoLane* sl : road) shapes.push_back(without_repeats(sl->shape));
      if (chord_error_ > 0.0) {
        for (std::size_t k = 0; k < road.size(); ++k) polyline_of_[road[k]->id] = shapes[k];
        shapes = smooth_lane_group(shapes, chord_error_);
      }
      for (std::size_t k = 0; k < road.size(); ++k) {
        const SumoLane* sl = road[k];
        Lane lane;
        lane.id = sl->id;
        lane.is_connector = connector;
        lane.roadblock = rb_index;
        lane.sumo_index = sl->index;
        lane.centreline = std::move(shapes[k]);
        if (lane.centreline.size() < 2) {
          // Connectors without length are dropped after linking (drop_zero_length_connectors).
          if (!connector) {
            warn(at_line(net_.file, sl->line) + ": lane '" + sl->id +
                 "' has no length (all shape points equal); it keeps its graph links but has no "
                 "area");
          }
          lane.centreline = {sl->shape.front(), sl->shape.front()};
        }
        lane.length_m = polyline_length(lane.centreline);
        lane.width_m = sl->width;
        lane.speed_limit_mps = sl->speed;
        lane.allows_passenger = sl->passenger;
        lane.allows_bicycle = sl->bicycle;
        const auto li = static_cast<std::uint32_t>(map_.lanes.size());
        lane_by_id_[lane.id] = li;
        rb.lanes.push_back(li);
        map_.lanes.push_back(std::move(lane));
      }
      // SUMO numbers lanes from the outside: from the right in right-hand traffic.
      for (std::size_t k = 0; k < rb.lanes.size(); ++k) {
        Lane& lane = map_.lanes[rb.lanes[k]];
        const std::int32_t lower = k > 0 ? static_cast<std::int32_t>(rb.lanes[k - 1]) : -1;
        const std::int32_t higher =
            k + 1 < rb.lanes.size() ? static_cast<std::int32_t>(rb.lanes[k + 1]) : -1;
        lane.right = net_.lefthand ? higher : lower;
        lane.left = net_.lefthand ? lower : higher;
      }
      map_.roadblocks.push_back(std::move(rb));
    }
  }

  std::optional<std::uint32_t> lane(const std::string& id) const {
    const auto it = lane_by_id_.find(id);
    if (it == lane_by_id_.end()) return std::nullopt;
    return it->second;
  }

  static void add_unique(std::vector<std::uint32_t>& v, std::uint32_t x) {
    if (std::find(v.begin(), v.end(), x) == v.end()) v.push_back(x);
  }

  void connect_lanes() {
    std::vector<bool> signal_set(map_.lanes.size(), false);
    for (const SumoConnection& c : net_.connections) {
      const auto from = lane(c.from_edge + "_" + std::to_string(c.from_lane));
      if (!from) continue;
      const auto to =
          c.via.empty() ? lane(c.to_edge + "_" + std::to_string(c.to_lane)) : lane(c.via);
      if (!to) continue;
      add_unique(map_.lanes[*from].successors, *to);
      add_unique(map_.lanes[*to].predecessors, *from);
      Lane& target = map_.lanes[*to];
      if (!c.via.empty() && target.is_connector) {
        if (target.turn == TurnDirection::kUnknown) target.turn = turn_of(c.dir);
        if (!signal_set[*to] && !c.traffic_light.empty()) {
          target.traffic_light = c.traffic_light;
          target.link_index = c.link_index;
          signal_set[*to] = true;
        }
      }
    }
    // The second part of a connection split at an internal junction carries no signal of its
    // own in SUMO: it is the same connection, so it inherits from the first part.
    for (bool changed = true; changed;) {
      changed = false;
      for (Lane& l : map_.lanes) {
        if (!l.is_connector) continue;
        for (std::uint32_t p : l.predecessors) {
          const Lane& prev = map_.lanes[p];
          if (!prev.is_connector) continue;
          if (l.traffic_light.empty() && !prev.traffic_light.empty()) {
            l.traffic_light = prev.traffic_light;
            l.link_index = prev.link_index;
            changed = true;
          }
          if (l.turn == TurnDirection::kUnknown && prev.turn != TurnDirection::kUnknown) {
            l.turn = prev.turn;
            changed = true;
          }
        }
      }
    }
  }

  // nuPlan's roadblock graph (incoming / outgoing edges) from the lane graph.
  void link_roadblocks() {
    for (Roadblock& rb : map_.roadblocks) {
      for (std::uint32_t li : rb.lanes) {
        for (std::uint32_t s : map_.lanes[li].successors) {
          const std::uint32_t other = map_.lanes[s].roadblock;
          const auto self = static_cast<std::uint32_t>(&rb - map_.roadblocks.data());
          if (other == self) continue;
          add_unique(rb.successors, other);
          add_unique(map_.roadblocks[other].predecessors, self);
        }
      }
    }
  }

  // netconvert writes internal lanes whose points are all equal (e.g. where an edge is split at
  // a junction without area: `:a3_a4.-40_0_*` on `arterial`); nuPlan's polylines need a length.
  // Such a connector goes (a documented repair, no warning: netconvert writes them routinely);
  // its predecessors lead straight to its successors (in its place in their successor order),
  // which inherit its signal and turn if they have none.
  void drop_zero_length_connectors() {
    std::vector<bool> drop(map_.lanes.size(), false);
    for (std::uint32_t li = 0; li < map_.lanes.size(); ++li) {
      drop[li] = map_.lanes[li].is_connector && map_.lanes[li].length_m <= 0.0;
    }
    if (std::find(drop.begin(), drop.end(), true) == drop.end()) return;
    for (std::uint32_t d = 0; d < map_.lanes.size(); ++d) {
      if (!drop[d]) continue;
      const Lane& gone = map_.lanes[d];
      for (std::uint32_t s : gone.successors) {
        Lane& next = map_.lanes[s];
        if (next.is_connector && next.traffic_light.empty() && !gone.traffic_light.empty()) {
          next.traffic_light = gone.traffic_light;
          next.link_index = gone.link_index;
        }
        if (next.is_connector && next.turn == TurnDirection::kUnknown) next.turn = gone.turn;
      }
      // In lane `owner`'s link list, `d` is replaced by `instead` (in d's place, skipping owner,
      // d and lanes already listed). Later dropped lanes see these links and pass them on in turn.
      const auto splice = [d](std::vector<std::uint32_t>& links, std::uint32_t owner,
                              const std::vector<std::uint32_t>& instead) {
        auto at = std::find(links.begin(), links.end(), d);
        if (at == links.end()) return;
        at = links.erase(at);
        for (std::uint32_t l : instead) {
          if (l == owner || l == d || std::find(links.begin(), links.end(), l) != links.end()) {
            continue;
          }
          at = std::next(links.insert(at, l));
        }
      };
      for (std::uint32_t p : gone.predecessors) {
        if (p != d) splice(map_.lanes[p].successors, p, gone.successors);
      }
      for (std::uint32_t s : gone.successors) {
        if (s != d) splice(map_.lanes[s].predecessors, s, gone.predecessors);
      }
    }
    // Renumber the lanes that stay; roadblocks left without lanes go too.
    std::vector<std::int64_t> new_lane(map_.lanes.size(), -1);
    std::vector<Lane> lanes;
    for (std::uint32_t li = 0; li < map_.lanes.size(); ++li) {
      if (drop[li]) continue;
      new_lane[li] = static_cast<std::int64_t>(lanes.size());
      lanes.push_back(std::move(map_.lanes[li]));
    }
    const auto remap = [&](std::vector<std::uint32_t>& v) {
      std::vector<std::uint32_t> out;
      for (std::uint32_t x : v) {
        if (new_lane[x] >= 0) out.push_back(static_cast<std::uint32_t>(new_lane[x]));
      }
      v = std::move(out);
    };
    // A dropped neighbour is skipped over to the next lane on that side.
    const auto neighbour = [&](std::int32_t n, bool left) {
      while (n >= 0 && drop[static_cast<std::size_t>(n)]) {
        const Lane& gone = map_.lanes[static_cast<std::size_t>(n)];
        n = left ? gone.left : gone.right;
      }
      return n < 0 ? -1 : static_cast<std::int32_t>(new_lane[static_cast<std::size_t>(n)]);
    };
    for (Lane& l : lanes) {
      remap(l.successors);
      remap(l.predecessors);
      l.left = neighbour(l.left, true);
      l.right = neighbour(l.right, false);
    }
    std::vector<Roadblock> roadblocks;
    for (Roadblock& rb : map_.roadblocks) {
      remap(rb.lanes);
      if (rb.lanes.empty()) continue;
      for (std::uint32_t li : rb.lanes)
        lanes[li].roadblock = static_cast<std::uint32_t>(roadblocks.size());
      roadblocks.push_back(std::move(rb));
    }
    map_.lanes = std::move(lanes);
    map_.roadblocks = std::move(roadblocks);
    lane_by_id_.clear();
    for (std::uint32_t li = 0; li < map_.lanes.size(); ++li) lane_by_id_[map_.lanes[li].id] = li;
  }

  // SUMO's vehicles (the logged human and every agent) drive the lanes' polylines, which leave
  // a smoothed lane by up to ~0.35 m at a vertex: the drivable layers (roadblocks,
  // intersections) also cover the polylines' bands, the lane layer and baselines only the arcs.
  std::vector<Ring> polyline_band(const Lane& l) const {
    const auto it = polyline_of_.find(l.id);
    if (it == polyline_of_.end() || it->second.size() < 3) return {};
    return band_pieces(it->second, -l.width_m / 2, l.width_m / 2);
  }

  // Where a lane leads into its successor with a small kink, their flat end caps leave a wedge
  // open on the outer side: a short bent band across the joint fills it. Only for lanes that
  // meet (end and start within kJointGap); farther apart, a gap is real.
  static constexpr double kJointGap = 0.05;
  std::vector<Ring> joint_pieces(std::uint32_t from, std::uint32_t to) const {
    const Lane& a = map_.lanes[from];
    const Lane& b = map_.lanes[to];
    if (a.length_m <= 0.0 || b.length_m <= 0.0) return {};
    const Point2 end = a.centreline.back();
    const Point2 start = b.centreline.front();
    if (std::hypot(end.x - start.x, end.y - start.y) > kJointGap) return {};
    const double ha = polyline_vertex_heading(a.centreline, a.centreline.size() - 1);
    const double hb = polyline_vertex_heading(b.centreline, 0);
    constexpr double kReach = 0.1;
    const std::vector<Point2> bent{
        {end.x - std::cos(ha) * kReach, end.y - std::sin(ha) * kReach},
        end,
        {start.x + std::cos(hb) * kReach, start.y + std::sin(hb) * kReach}};
    const double w = std::min(a.width_m, b.width_m);
    return band_pieces(bent, -w / 2, w / 2);
  }

  void build_intersections() {
    std::unordered_map<std::string, std::uint32_t> junction_index;
    for (std::uint32_t j = 0; j < net_.junctions.size(); ++j) {
      junction_index[net_.junctions[j].id] = j;
    }
    // Connectors by junction: from the junction's intLanes, else from the internal lane id.
    std::vector<std::vector<std::uint32_t>> connectors(net_.junctions.size());
    std::vector<bool> assigned(map_.lanes.size(), false);
    for (std::uint32_t j = 0; j < net_.junctions.size(); ++j) {
      // Internal junctions list the foe lanes they wait for, not lanes of their own.
      if (net_.junctions[j].type == "internal") continue;
      for (const std::string& id : net_.junctions[j].internal_lanes) {
        const auto li = lane(id);
        if (li && map_.lanes[*li].is_connector && !assigned[*li]) {
          connectors[j].push_back(*li);
          assigned[*li] = true;
        }
      }
    }
    for (std::uint32_t li = 0; li < map_.lanes.size(); ++li) {
      if (!map_.lanes[li].is_connector || assigned[li]) continue;
      const auto it = junction_index.find(junction_of_internal_id(map_.lanes[li].id, 2));
      if (it != junction_index.end()) {
        connectors[it->second].push_back(li);
        assigned[li] = true;
      }
    }
    // Walking areas cut out of the junction shape.
    std::vector<std::vector<Ring>> walking(net_.junctions.size());
    for (const SumoEdge& e : net_.edges) {
      if (e.function != EdgeFunction::kWalkingArea || !genuine_walking_areas_.contains(e.id)) {
        continue;
      }
      const auto it = junction_index.find(junction_of_internal_id(e.id, 1));
      if (it == junction_index.end()) continue;
      for (const SumoLane& l : e.lanes) walking[it->second].push_back(l.shape);
    }
    for (std::uint32_t j = 0; j < net_.junctions.size(); ++j) {
      const SumoJunction& junction = net_.junctions[j];
      if (junction.type == "internal") continue;
      AreaRecipe recipe;
      const std::vector<Point2> shape = without_repeats(junction.shape);
      if (shape.size() >= 3) {
        if (!is_simple_ring(shape) && !is_collinear(shape)) {
          warn(at_line(net_.file, junction.line) + ": junction '" + junction.id +
               "' has a self-intersecting shape; its area is taken by the even-odd rule");
        }
        recipe.base.push_back(shape);
      }
      recipe.cut = walking[j];
      for (std::uint32_t li : connectors[j]) {
        const Lane& l = map_.lanes[li];
        for (Ring& piece : band_pieces(l.centreline, -l.width_m / 2, l.width_m / 2)) {
          recipe.extra.push_back(std::move(piece));
        }
        for (Ring& piece : polyline_band(l)) recipe.extra.push_back(std::move(piece));
        for (std::uint32_t p : l.predecessors) {
          for (Ring& piece : joint_pieces(p, li)) recipe.extra.push_back(std::move(piece));
        }
        for (std::uint32_t n : l.successors) {
          for (Ring& piece : joint_pieces(li, n)) recipe.extra.push_back(std::move(piece));
        }
      }
      std::vector<Area> areas;
      if (!recipe.base.empty() || !recipe.extra.empty()) areas = build_area(recipe, gap_);
      if (areas.empty() && connectors[j].empty()) continue;  // dead end without area
      Intersection in;
      in.id = junction.id;
      in.type = junction.type;
      in.position = junction.position;
      in.connectors = connectors[j];
      const auto ii = static_cast<std::uint32_t>(map_.intersections.size());
      for (std::uint32_t li : in.connectors) {
        Lane& l = map_.lanes[li];
        l.intersection = static_cast<std::int32_t>(ii);
        map_.roadblocks[l.roadblock].intersection = static_cast<std::int32_t>(ii);
        if (!l.traffic_light.empty()) in.signalised = true;
      }
      if (junction.type.starts_with("traffic_light")) in.signalised = true;
      in.polygons = polygons_of(MapLayer::kIntersection, in.id, ii, areas);
      map_.intersections.push_back(std::move(in));
    }
  }

  void build_lane_and_roadblock_areas() {
    for (std::uint32_t ri = 0; ri < map_.roadblocks.size(); ++ri) {
      Roadblock& rb = map_.roadblocks[ri];
      AreaRecipe all;
      for (std::uint32_t li : rb.lanes) {
        Lane& l = map_.lanes[li];
        AreaRecipe one;
        one.base = band_pieces(l.centreline, -l.width_m / 2, l.width_m / 2);
        if (one.base.empty()) continue;
        all.base.insert(all.base.end(), one.base.begin(), one.base.end());
        for (Ring& piece : polyline_band(l)) all.base.push_back(std::move(piece));
        l.polygons = polygons_of(l.is_connector ? MapLayer::kLaneConnector : MapLayer::kLane, l.id,
                                 li, build_area(one, gap_));
      }
      if (all.base.empty()) continue;
      for (std::uint32_t li : rb.lanes) {
        for (std::uint32_t p : map_.lanes[li].predecessors) {
          if (map_.lanes[p].is_connector || map_.lanes[li].is_connector) continue;
          for (Ring& piece : joint_pieces(p, li)) all.base.push_back(std::move(piece));
        }
      }
      rb.polygons =
          polygons_of(rb.is_connector ? MapLayer::kRoadblockConnector : MapLayer::kRoadblock, rb.id,
                      ri, build_area(all, gap_));
    }
  }

  void build_pedestrian_areas() {
    for (const SumoEdge& e : net_.edges) {
      if (e.function == EdgeFunction::kCrossing) {
        for (const SumoLane& l : e.lanes) {
          AreaRecipe r;
          r.base = band_pieces(l.shape, -l.width / 2, l.width / 2);
          const auto idx = static_cast<std::uint32_t>(map_.crosswalks.size());
          map_.crosswalks.push_back(
              {e.id, polygons_of(MapLayer::kCrosswalk, e.id, idx, build_area(r, 0.0))});
        }
      } else if (e.function == EdgeFunction::kWalkingArea &&
                 genuine_walking_areas_.contains(e.id)) {
        for (const SumoLane& l : e.lanes) {
          AreaRecipe r;
          r.base.push_back(l.shape);
          const auto idx = static_cast<std::uint32_t>(map_.walkways.size());
          map_.walkways.push_back(
              {e.id, polygons_of(MapLayer::kWalkway, e.id, idx, build_area(r, 0.0))});
        }
      } else if (e.function == EdgeFunction::kNormal) {
        // Sidewalks and footways: lanes for pedestrians only.
        for (const SumoLane& l : e.lanes) {
          if (l.road || !l.pedestrian) continue;
          AreaRecipe r;
          r.base = band_pieces(l.shape, -l.width / 2, l.width / 2);
          const auto idx = static_cast<std::uint32_t>(map_.walkways.size());
          map_.walkways.push_back(
              {l.id, polygons_of(MapLayer::kWalkway, l.id, idx, build_area(r, 0.0))});
        }
      }
    }
  }

  // A SUMO parking area: the strip beside its lane between startPos and endPos, as deep as a
  // space (width for parallel spaces, else the rotated space's extent across the lane), plus a
  // rectangle per explicit <space> (centred on x,y, `length` along the SUMO angle).
  void build_carparks() {
    for (const SumoParkingArea& pa : net_.parking_areas) {
      const std::string where = at_line(pa.file, pa.line) + ": <parkingArea id=\"" + pa.id + "\">";
      const auto li = lane(pa.lane);
      if (!li) throw InputError(where + ": unknown road lane '" + pa.lane + "'");
      const Lane& l = map_.lanes[*li];
      const double width = pa.width > 0.0 ? pa.width : kDefaultParkingWidth;
      AreaRecipe recipe;
      const double start = std::clamp(pa.start_pos, 0.0, l.length_m);
      const double end = pa.end_pos < 0.0 ? l.length_m : std::clamp(pa.end_pos, 0.0, l.length_m);
      if (end < start) throw InputError(where + ": endPos is before startPos");
      if (!pa.on_road && end > start) {
        const double a = pa.angle * std::numbers::pi / 180.0;
        const double length = pa.length > 0.0 ? pa.length : 5.0;
        const double depth = pa.angle == 0.0
                                 ? width
                                 : std::abs(width * std::cos(a)) + std::abs(length * std::sin(a));
        const std::vector<Point2> part = sub_polyline(l.centreline, start, end);
        const bool left = pa.lefthand != net_.lefthand;
        const double inner = l.width_m / 2;
        recipe.base = left ? band_pieces(part, inner, inner + depth)
                           : band_pieces(part, -inner - depth, -inner);
      }
      for (const auto& sp : pa.spaces) {
        const double w = sp.has_width ? sp.width : width;
        const double len = sp.has_length ? sp.length : (pa.length > 0.0 ? pa.length : 5.0);
        const double deg = sp.has_angle ? sp.angle : 0.0;
        // SUMO angles are navigational: degrees clockwise from north.
        const double h = std::numbers::pi / 2 - deg * std::numbers::pi / 180.0;
        const Point2 t{std::cos(h), std::sin(h)}, n{-std::sin(h), std::cos(h)};
        const auto corner = [&](double lon, double lat) {
          return Point2{sp.x + t.x * lon + n.x * lat, sp.y + t.y * lon + n.y * lat};
        };
        recipe.base.push_back({corner(-len / 2, -w / 2), corner(len / 2, -w / 2),
                               corner(len / 2, w / 2), corner(-len / 2, w / 2)});
      }
      const auto idx = static_cast<std::uint32_t>(map_.carparks.size());
      const std::vector<Area> areas = build_area(recipe, gap_);
      if (areas.empty()) warn(where + ": the parking area has no area (on-road or empty)");
      AreaObject carpark{pa.id, polygons_of(MapLayer::kCarparkArea, pa.id, idx, areas)};
      carpark.lane = static_cast<std::int32_t>(*li);
      carpark.capacity = pa.roadside_capacity + static_cast<int>(pa.spaces.size());
      map_.carparks.push_back(std::move(carpark));
    }
  }

  static std::vector<Point2> sub_polyline(const std::vector<Point2>& line, double s0, double s1) {
    const Centreline c(line);
    std::vector<Point2> out;
    const sim::Pose2 a = c.pose_at(s0);
    out.push_back({a.x, a.y});
    for (std::size_t i = 1; i + 1 < line.size(); ++i) {
      const double s = c.vertex_progress(i);
      if (s > s0 && s < s1) out.push_back(line[i]);
    }
    const sim::Pose2 b = c.pose_at(s1);
    out.push_back({b.x, b.y});
    return out;
  }

  const SumoNet& net_;
  double gap_;
  double chord_error_;  // lane smoothing; 0: SUMO's polylines as they are
  MapData map_;
  std::unordered_map<std::string, std::uint32_t> lane_by_id_;
  std::unordered_map<std::string, std::vector<Point2>> polyline_of_;  // road lanes: SUMO's shape
  std::unordered_set<std::string> genuine_walking_areas_;
};

}  // namespace

MapData build_map(const SumoNet& net, double gap_closing_m, double smoothing_chord_error_m) {
  return Builder(net, gap_closing_m, smoothing_chord_error_m).build();
}

}  // namespace s2sim::maps::detail
