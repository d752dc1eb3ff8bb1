#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <s2sim/maps/map_polygon.h>
#include <s2sim/maps/polygon_index.h>
#include <s2sim/sim/pose2.h>

namespace s2sim::maps {

using sim::Pose2;

// SUMO's connection direction (`dir`): s, l, r, L, R, t.
enum class TurnDirection : std::uint8_t {
  kStraight = 0,
  kLeft,
  kRight,
  kPartialLeft,
  kPartialRight,
  kTurnaround,
  kUnknown
};
std::string_view turn_direction_name(TurnDirection dir);  // "straight", "left", ...

// A nuPlan lane (a road lane of a SUMO normal edge) or lane connector (a road lane of a SUMO
// internal edge, id ":..."). Lanes and connectors share one index space, the nodes of the lane
// graph: Map::lanes()[i].
struct Lane {
  std::string id;  // SUMO lane id
  bool is_connector = false;
  std::uint32_t roadblock = 0;  // index into Map::roadblocks(): its roadblock (connector)
  int sumo_index = 0;           // SUMO lane index in its edge: 0 is the rightmost lane
  // Baseline path: the SUMO centreline, global frame, >= 2 points, repeated points removed.
  std::vector<Point2> centreline;
  double length_m = 0.0;  // arc length of the centreline
  double width_m = 3.2;
  double speed_limit_mps = 0.0;
  // Whether SUMO lets passenger cars (the ego's class) use it; false e.g. on bus-only lanes.
  bool allows_passenger = true;
  // Whether SUMO lets bicycles use it (demand generation sends bicycles only there).
  bool allows_bicycle = true;
  // Neighbouring road lanes of the same roadblock (-1: none), in the driving direction.
  std::int32_t left = -1;
  std::int32_t right = -1;
  // Lane graph edges (indices into Map::lanes()), in SUMO connection order: a lane leads to
  // connectors, a connector to the next connector or a lane. Networks built without internal
  // links connect lanes directly.
  std::vector<std::uint32_t> successors;
  std::vector<std::uint32_t> predecessors;
  // Connectors only. The traffic light and link index controlling the connection (empty / -1
  // when unsignalised); the second part of a connection split at an internal junction inherits
  // them from the first part, as do direction and intersection.
  std::string traffic_light;
  std::int32_t link_index = -1;
  TurnDirection turn = TurnDirection::kUnknown;
  std::int32_t intersection = -1;  // index into Map::intersections()
  // Indices into Map::polygons() of this lane's area (normally one polygon; none if the
  // centreline has no length).
  std::vector<std::uint32_t> polygons;
};

// A nuPlan roadblock (SUMO normal edge, id = edge id) or roadblock connector (SUMO internal
// edge, id ":J_n"). Its polygon is the union of its lanes.
struct Roadblock {
  std::string id;
  bool is_connector = false;
  std::vector<std::uint32_t> lanes;  // interior lanes, rightmost first
  // Roadblock graph edges (nuPlan incoming_edges / outgoing_edges), derived from the lane graph
  // in first-seen order: roadblock -> connector -> roadblock (-> connector -> ... at internal
  // junctions).
  std::vector<std::uint32_t> successors;
  std::vector<std::uint32_t> predecessors;
  std::int32_t intersection = -1;          // connectors: the junction they cross
  std::string from_junction, to_junction;  // roadblocks: SUMO junction ids at both ends
  std::vector<std::uint32_t> polygons;
};

// A SUMO junction with an area: its shape joined with its internal road lanes, minus its walking
// areas (so sidewalk corners are not drivable).
struct Intersection {
  std::string id;    // SUMO junction id
  std::string type;  // SUMO junction type: priority, traffic_light, ...
  bool signalised = false;
  Point2 position;
  std::vector<std::uint32_t> connectors;  // lane indices
  std::vector<std::uint32_t> polygons;
};

// An object that is only an area: crosswalk (SUMO crossing), walkway (SUMO walking area or
// sidewalk lane), car-park area (SUMO parking area from an additional file).
struct AreaObject {
  std::string id;
  std::vector<std::uint32_t> polygons;
  // Car parks only: the road lane the SUMO parking area lies beside (index into Map::lanes(); -1
  // for other areas) and how many vehicles it holds (roadsideCapacity + explicit spaces).
  std::int32_t lane = -1;
  int capacity = 0;
};

struct MapObjectRef {
  MapLayer layer = MapLayer::kRoadblock;
  std::uint32_t index = 0;  // into the layer's object list (lanes(), roadblocks(), ...)
  bool operator==(const MapObjectRef&) const = default;
};

struct Bounds {
  double min_x = 0.0, min_y = 0.0, max_x = 0.0, max_y = 0.0;
};

// Everything a map is made of, as plain data: what the importer builds and the cache stores.
struct MapData {
  std::string name;                           // e.g. the network file's stem
  std::string source;                         // the network file
  std::vector<std::string> additional_files;  // SUMO additional files read with it
  std::string content_hash;                   // hash of the source files' contents (hex)
  std::vector<Lane> lanes;
  std::vector<Roadblock> roadblocks;
  std::vector<Intersection> intersections;
  std::vector<AreaObject> crosswalks;
  std::vector<AreaObject> walkways;
  std::vector<AreaObject> carparks;
  std::vector<MapPolygon> polygons;          // all layers
  std::vector<std::uint32_t> polygon_owner;  // per polygon: object index in its layer's list
  std::vector<std::string> warnings;         // irregularities repaired on import
};

// A lane near a query pose.
struct LaneMatch {
  std::uint32_t lane = 0;
  double distance_m = 0.0;         // from the point to the centreline
  double progress_m = 0.0;         // arc length of the nearest centreline point
  double lateral_m = 0.0;          // signed offset from the centreline, + = left
  double heading_error_rad = 0.0;  // |pose heading - centreline heading there|, in [0, pi]
};

// An imported map with its spatial indices. Immutable and thread-safe for queries.
class Map {
 public:
  explicit Map(MapData data);
  // The same with the query indices as built_indices() gave them for this data (the
  // compiled-map cache): nothing is triangulated. Throws std::invalid_argument when they are not
  // intact or not for this data.
  Map(MapData data, std::string_view built_indices);
  ~Map();
  Map(Map&&) noexcept;
  Map& operator=(Map&&) noexcept;

  const MapData& data() const { return data_; }
  const std::string& name() const { return data_.name; }
  const std::vector<Lane>& lanes() const { return data_.lanes; }
  const std::vector<Roadblock>& roadblocks() const { return data_.roadblocks; }
  const std::vector<Intersection>& intersections() const { return data_.intersections; }
  const std::vector<AreaObject>& crosswalks() const { return data_.crosswalks; }
  const std::vector<AreaObject>& walkways() const { return data_.walkways; }
  const std::vector<AreaObject>& carparks() const { return data_.carparks; }
  const std::vector<MapPolygon>& polygons() const { return data_.polygons; }
  const PolygonIndex& polygon_index() const;
  Bounds bounds() const;
  std::string built_indices() const;  // the polygon indices' built state, as bytes

  std::optional<std::uint32_t> find_lane(std::string_view id) const;       // lane or connector
  std::optional<std::uint32_t> find_roadblock(std::string_view id) const;  // either kind
  std::optional<std::uint32_t> find_intersection(std::string_view junction_id) const;
  // The object that owns polygon `index`.
  MapObjectRef owner(std::uint32_t polygon_index) const;
  const std::string& object_id(const MapObjectRef& ref) const;
  // Number of objects in a layer.
  std::size_t count(MapLayer layer) const;
  // The polygons of one layer, in object order.
  std::vector<MapPolygon> layer_polygons(MapLayer layer) const;

  // Strictly inside some roadblock, intersection or car-park polygon (NAVSIM's drivable set).
  bool in_drivable_area(const Point2& p) const;
  // Objects of `layers` whose area strictly contains `p`, ordered by layer then index.
  std::vector<MapObjectRef> objects_containing(const Point2& p, LayerMask layers) const;
  // Lanes and connectors whose polygon strictly contains `p` (lane indices, ascending).
  std::vector<std::uint32_t> lanes_containing(const Point2& p) const;
  // Polygons of `layers` that intersect the axis-aligned square of half side `half_size_m`
  // around `center` (touching counts), in Map::polygons() order: what NAVSIM's
  // get_proximal_map_objects returns (map_radius 100 -> half_size_m 100).
  std::vector<MapPolygon> proximal_polygons(const Point2& center, double half_size_m,
                                            LayerMask layers) const;
  // The objects owning those polygons, each once.
  std::vector<MapObjectRef> proximal_objects(const Point2& center, double half_size_m,
                                             LayerMask layers) const;
  // Distance from `p` to the nearest polygon of an object (0 inside).
  double distance_to_object(const MapObjectRef& ref, const Point2& p) const;

  // Lanes (and connectors if asked) whose centreline passes within `radius_m` of `p`, nearest
  // first; heading errors are measured against `pose.heading`.
  std::vector<LaneMatch> lanes_near(const Pose2& pose, double radius_m,
                                    bool include_connectors = true) const;
  // The lane whose centreline is nearest to the pose among those with heading error at most
  // `max_heading_error_rad`, within `max_distance_m`; nullopt if none.
  std::optional<LaneMatch> nearest_lane(const Pose2& pose, double max_distance_m = 10.0,
                                        double max_heading_error_rad = 3.2,
                                        bool include_connectors = true) const;

 private:
  void index_lookups();  // the id tables, segment grid and bounds (cheap; never stored)
  struct Index;
  MapData data_;
  std::unique_ptr<Index> index_;
};

}  // namespace s2sim::maps
