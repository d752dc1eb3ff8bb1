#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <s2sim/maps/map_polygon.h>
#include <s2sim/maps/sumo_import.h>

// The parts of a SUMO network (.net.xml, SUMO 1.x format) and of SUMO additional files that the
// map needs, as read, before any geometry is built. Line numbers point into the source file for
// error messages.
namespace s2sim::maps::detail {

struct SumoLane {
  std::string id;
  int index = 0;
  double speed = 0.0;
  double width = 3.2;  // SUMO's default lane width
  std::vector<Point2> shape;
  bool road = true;        // allows some motor-vehicle class
  bool pedestrian = true;  // allows pedestrians
  bool passenger = true;   // allows passenger cars
  bool bicycle = true;     // allows bicycles
  int line = 0;
};

enum class EdgeFunction { kNormal, kInternal, kCrossing, kWalkingArea, kOther };

struct SumoEdge {
  std::string id;
  EdgeFunction function = EdgeFunction::kNormal;
  std::string from_junction, to_junction;
  std::vector<SumoLane> lanes;
  int line = 0;
};

struct SumoJunction {
  std::string id;
  std::string type;
  Point2 position;
  std::vector<Point2> shape;
  std::vector<std::string> internal_lanes;
  int line = 0;
};

struct SumoConnection {
  std::string from_edge, to_edge;
  int from_lane = 0, to_lane = 0;
  std::string via;  // internal lane id, or empty
  std::string traffic_light;
  int link_index = -1;
  char dir = '?';
  int line = 0;
};

struct SumoParkingArea {
  std::string id;
  std::string lane;
  double start_pos = 0.0;
  double end_pos = -1.0;  // < 0: lane end
  double width = 0.0;     // 0: SUMO default (3.2)
  double length = 0.0;
  double angle = 0.0;  // degrees relative to the lane
  bool on_road = false;
  bool lefthand = false;
  int roadside_capacity = 0;
  struct Space {
    double x = 0, y = 0, width = 0, length = 0, angle = 0;
    bool has_width = false, has_length = false, has_angle = false;
  };
  std::vector<Space> spaces;
  std::string file;
  int line = 0;
};

struct SumoNet {
  std::string file;
  std::string version;
  bool lefthand = false;
  std::vector<SumoEdge> edges;
  std::vector<SumoJunction> junctions;
  std::vector<SumoConnection> connections;
  std::vector<std::string> traffic_lights;
  std::vector<SumoParkingArea> parking_areas;
  std::vector<std::string> warnings;
};

// Reads a .net.xml or .net.xml.gz. Throws s2sim::InputError naming the file, line and element
// for malformed XML, missing or non-numeric attributes, shapes with fewer than 2 points and
// unsupported network versions.
SumoNet read_sumo_net(const std::string& path, std::size_t max_bytes = kMaxMapFileBytes);

// Adds the parking areas of a SUMO additional file to `net`.
void read_sumo_additional(const std::string& path, SumoNet& net,
                          std::size_t max_bytes = kMaxMapFileBytes);

// Reads a whole file, gunzipping .gz files. Throws s2sim::InputError if it cannot be read or
// holds more than `max_bytes` (decompressed; inflating stops there).
std::string read_file_contents(const std::string& path, std::size_t max_bytes = kMaxMapFileBytes);

}  // namespace s2sim::maps::detail
