#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <memory>
#include <sstream>

#include <pugixml.hpp>
#include <zlib.h>

#include <s2sim/sim/input_error.h>

#include "sumo_net.h"

namespace s2sim::maps::detail {
namespace {

constexpr const char* kCoordinateLimitText = "2e7 m";
static_assert(kMaxMapCoordinate_m == 2.0e7, "update kCoordinateLimitText");

// Byte offset -> 1-based line number.
class LineTable {
 public:
  explicit LineTable(std::string_view text) {
    for (std::size_t i = 0; i < text.size(); ++i) {
      if (text[i] == '\n') newlines_.push_back(i);
    }
  }
  int line_of(std::ptrdiff_t offset) const {
    if (offset < 0) return 0;
    return static_cast<int>(std::upper_bound(newlines_.begin(), newlines_.end(),
                                             static_cast<std::size_t>(offset)) -
                            newlines_.begin()) +
           1;
  }

 private:
  std::vector<std::size_t> newlines_;
};

// Reads the attributes of one element, with errors naming the file, line, element and id.
class ElementReader {
 public:
  ElementReader(const std::string& file, const LineTable& lines, pugi::xml_node node)
      : file_(file), node_(node), line_(lines.line_of(node.offset_debug())) {}

  int line() const { return line_; }

  [[noreturn]] void fail(const std::string& what) const {
    std::string where = file_ + ":" + std::to_string(line_) + ": <" + node_.name();
    const char* id = node_.attribute("id").value();
    if (*id) where += " id=\"" + std::string(id) + "\"";
    throw InputError(where + ">: " + what);
  }

  bool has(const char* name) const { return !node_.attribute(name).empty(); }

  std::string text(const char* name) const {
    const pugi::xml_attribute a = node_.attribute(name);
    if (a.empty()) fail(std::string("missing attribute '") + name + "'");
    return a.value();
  }
  std::string text_or(const char* name, const std::string& fallback) const {
    const pugi::xml_attribute a = node_.attribute(name);
    return a.empty() ? fallback : std::string(a.value());
  }

  double number(const char* name) const { return parse_number(name, text(name)); }
  double number_or(const char* name, double fallback) const {
    return has(name) ? number(name) : fallback;
  }
  int integer(const char* name) const {
    const std::string s = text(name);
    int v = 0;
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (ec != std::errc() || end != s.data() + s.size()) {
      fail(std::string("attribute '") + name + "' is not an integer: \"" + s + "\"");
    }
    return v;
  }
  int integer_or(const char* name, int fallback) const {
    return has(name) ? integer(name) : fallback;
  }

  // "x,y x,y ..." (an optional z per point is ignored).
  std::vector<Point2> shape(const char* name) const {
    const std::string s = text(name);
    std::vector<Point2> pts;
    std::size_t i = 0;
    while (i < s.size()) {
      while (i < s.size() && std::isspace(static_cast<unsigned char>(s[i]))) ++i;
      if (i >= s.size()) break;
      std::size_t j = i;
      while (j < s.size() && !std::isspace(static_cast<unsigned char>(s[j]))) ++j;
      const std::string_view token(s.data() + i, j - i);
      double xyz[3] = {0, 0, 0};
      int n = 0;
      bool ok = true;
      for (std::size_t k = 0; ok && k <= token.size(); ++n) {
        const std::size_t comma = std::min(token.find(',', k), token.size());
        const std::string_view num = token.substr(k, comma - k);
        ok = n < 3 && !num.empty();
        if (ok) {
          const auto [end, ec] = std::from_chars(num.data(), num.data() + num.size(), xyz[n]);
          ok = ec == std::errc() && end == num.data() + num.size() && std::isfinite(xyz[n]);
        }
        k = comma + 1;
      }
      if (!ok || n < 2) {
        fail(std::string("attribute '") + name + "': \"" + std::string(token) +
             "\" is not an x,y point");
      }
      if (std::abs(xyz[0]) > kMaxMapCoordinate_m || std::abs(xyz[1]) > kMaxMapCoordinate_m) {
        fail(std::string("attribute '") + name + "': point " + std::to_string(pts.size()) + " \"" +
             std::string(token) +
             "\" is outside the supported range |x|, |y| <= " + kCoordinateLimitText);
      }
      if (pts.size() == kMaxShapePoints) {
        std::size_t total = 0;
        for (std::size_t k = 0; k < s.size();) {
          while (k < s.size() && std::isspace(static_cast<unsigned char>(s[k]))) ++k;
          if (k < s.size()) ++total;
          while (k < s.size() && !std::isspace(static_cast<unsigned char>(s[k]))) ++k;
        }
        fail(std::string("attribute '") + name + "' has " + std::to_string(total) +
             " points; at most " + std::to_string(kMaxShapePoints) + " are supported");
      }
      pts.push_back({xyz[0], xyz[1]});
      i = j;
    }
    return pts;
  }

 private:
  double parse_number(const char* name, const std::string& s) const {
    double v = 0.0;
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (ec != std::errc() || end != s.data() + s.size() || !std::isfinite(v)) {
      fail(std::string("attribute '") + name + "' is not a finite number: \"" + s + "\"");
    }
    // Coordinates, widths, lengths and positions alike: nothing in a map is larger.
    if (std::abs(v) > kMaxMapCoordinate_m) {
      fail(std::string("attribute '") + name + "': " + s +
           " is outside the supported range (magnitude <= " + kCoordinateLimitText + ")");
    }
    return v;
  }

  const std::string& file_;
  pugi::xml_node node_;
  int line_;
};

std::vector<std::string> split_words(const std::string& s) {
  std::vector<std::string> out;
  std::istringstream in(s);
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}

// SUMO vehicle classes that drive on roads (everything but pedestrians, bicycles, rail, ships
// and the custom classes).
bool is_road_class(const std::string& c) {
  static const char* const kRoad[] = {"private",
                                      "emergency",
                                      "authority",
                                      "army",
                                      "vip",
                                      "passenger",
                                      "hov",
                                      "taxi",
                                      "bus",
                                      "coach",
                                      "delivery",
                                      "truck",
                                      "trailer",
                                      "motorcycle",
                                      "evehicle",
                                      "public_emergency",
                                      "public_authority",
                                      "public_army",
                                      "public_transport",
                                      "transport"};
  return std::any_of(std::begin(kRoad), std::end(kRoad), [&](const char* r) { return c == r; });
}

struct Permissions {
  bool road = true, pedestrian = true, passenger = true, bicycle = true;
};

Permissions permissions(const ElementReader& r) {
  Permissions p;
  if (r.has("allow")) {
    const auto classes = split_words(r.text("allow"));
    const auto has = [&](const char* c) {
      return std::find(classes.begin(), classes.end(), c) != classes.end();
    };
    if (has("all")) return p;
    p.road = std::any_of(classes.begin(), classes.end(), is_road_class);
    p.pedestrian = has("pedestrian");
    p.passenger = has("passenger");
    p.bicycle = has("bicycle");
  } else if (r.has("disallow")) {
    const auto classes = split_words(r.text("disallow"));
    const auto has = [&](const char* c) {
      return std::find(classes.begin(), classes.end(), c) != classes.end();
    };
    if (has("all")) return {false, false, false, false};
    p.pedestrian = !has("pedestrian");
    p.passenger = !has("passenger");
    p.bicycle = !has("bicycle");
    // Some road class remains allowed unless every one is listed.
    static const char* const kMain[] = {"passenger", "bus",       "truck",  "delivery",
                                        "taxi",      "emergency", "private"};
    p.road =
        !std::all_of(std::begin(kMain), std::end(kMain), [&](const char* c) { return has(c); });
  }
  return p;
}

EdgeFunction edge_function(const std::string& f) {
  if (f.empty() || f == "normal") return EdgeFunction::kNormal;
  if (f == "internal") return EdgeFunction::kInternal;
  if (f == "crossing") return EdgeFunction::kCrossing;
  if (f == "walkingarea") return EdgeFunction::kWalkingArea;
  return EdgeFunction::kOther;
}

struct ParsedXml {
  std::string text;
  pugi::xml_document doc;
  std::unique_ptr<LineTable> lines;
};

void parse_xml(const std::string& path, ParsedXml& xml, std::size_t max_bytes) {
  xml.text = read_file_contents(path, max_bytes);
  xml.lines = std::make_unique<LineTable>(xml.text);
  const pugi::xml_parse_result res = xml.doc.load_buffer(xml.text.data(), xml.text.size(),
                                                         pugi::parse_default, pugi::encoding_utf8);
  if (!res) {
    throw InputError(path + ":" + std::to_string(xml.lines->line_of(res.offset)) +
                     ": malformed XML: " + res.description());
  }
}

// SUMO 1.x writes network versions 1.0 ... 1.20; 0.x networks use another lane/junction model.
void check_version(const ElementReader& net, const std::string& v) {
  const auto dot = v.find('.');
  int major = -1, minor = -1;
  if (dot != std::string::npos) {
    std::from_chars(v.data(), v.data() + dot, major);
    std::from_chars(v.data() + dot + 1, v.data() + v.size(), minor);
  }
  if (major != 1 || minor < 0 || minor > 20) {
    net.fail("unsupported network version \"" + v +
             "\" (supported: SUMO 1.x networks, versions 1.0 to 1.20)");
  }
}

}  // namespace

std::string read_file_contents(const std::string& path, std::size_t max_bytes) {
  const auto too_large = [&](const char* what) {
    return InputError(path + ": " + what + " more than " + std::to_string(max_bytes) +
                      " bytes (the limit for map files)");
  };
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open file: " + std::strerror(errno));
  std::string raw;
  char buf[1 << 16];
  while (in) {
    in.read(buf, sizeof buf);
    raw.append(buf, static_cast<std::size_t>(in.gcount()));
    if (raw.size() > max_bytes) throw too_large("holds");
  }
  if (raw.size() < 2 || static_cast<unsigned char>(raw[0]) != 0x1f ||
      static_cast<unsigned char>(raw[1]) != 0x8b) {
    return raw;
  }
  raw = {};
  gzFile gz = gzopen(path.c_str(), "rb");
  if (!gz) throw InputError(path + ": cannot open gzip file");
  std::string out;
  for (;;) {
    const int n = gzread(gz, buf, sizeof buf);
    if (n < 0) {
      int err = 0;
      const std::string msg = gzerror(gz, &err);
      gzclose(gz);
      throw InputError(path + ": corrupt gzip data: " + msg);
    }
    if (n == 0) break;
    out.append(buf, static_cast<std::size_t>(n));
    // Checked per chunk, so a gzip bomb costs at most max_bytes + 64 KiB of memory.
    if (out.size() > max_bytes) {
      gzclose(gz);
      throw too_large("inflates to");
    }
  }
  gzclose(gz);
  return out;
}

SumoNet read_sumo_net(const std::string& path, std::size_t max_bytes) {
  ParsedXml xml;
  parse_xml(path, xml, max_bytes);
  const LineTable& lines = *xml.lines;
  const pugi::xml_node root = xml.doc.child("net");
  if (!root) {
    const pugi::xml_node first = xml.doc.first_child();
    throw InputError(path + ": not a SUMO network: the root element is <" +
                     std::string(first ? first.name() : "") + ">, expected <net>");
  }
  SumoNet net;
  net.file = path;
  const ElementReader net_reader(path, lines, root);
  if (!net_reader.has("version")) {
    net_reader.fail(
        "missing attribute 'version' (networks from SUMO before 1.0 are not supported)");
  }
  net.version = net_reader.text("version");
  check_version(net_reader, net.version);
  net.lefthand = net_reader.text_or("lefthand", "false") == "true";

  for (pugi::xml_node node : root.children()) {
    const std::string_view name = node.name();
    if (name == "edge") {
      const ElementReader r(path, lines, node);
      SumoEdge edge;
      edge.id = r.text("id");
      edge.function = edge_function(r.text_or("function", ""));
      edge.from_junction = r.text_or("from", "");
      edge.to_junction = r.text_or("to", "");
      edge.line = r.line();
      for (pugi::xml_node ln : node.children("lane")) {
        const ElementReader lr(path, lines, ln);
        SumoLane lane;
        lane.id = lr.text("id");
        lane.index = lr.integer_or("index", static_cast<int>(edge.lanes.size()));
        lane.speed = lr.number("speed");
        lane.width = lr.number_or("width", 3.2);
        if (lane.width <= 0.0) lr.fail("attribute 'width' must be positive");
        if (lane.speed < 0.0) lr.fail("attribute 'speed' must not be negative");
        lane.shape = lr.shape("shape");
        if (lane.shape.size() < 2) {
          lr.fail("attribute 'shape' has " + std::to_string(lane.shape.size()) +
                  " point(s); a lane needs at least 2");
        }
        if (lane.shape.size() > kWarnShapePoints) {
          net.warnings.push_back(path + ":" + std::to_string(lr.line()) + ": lane '" + lane.id +
                                 "' has " + std::to_string(lane.shape.size()) +
                                 " points; importing lanes this long takes seconds");
        }
        const Permissions p = permissions(lr);
        lane.road = p.road;
        lane.pedestrian = p.pedestrian;
        lane.passenger = p.passenger;
        lane.bicycle = p.bicycle;
        lane.line = lr.line();
        edge.lanes.push_back(std::move(lane));
      }
      if (edge.lanes.empty() && edge.function != EdgeFunction::kOther) {
        r.fail("edge has no <lane>");
      }
      net.edges.push_back(std::move(edge));
    } else if (name == "junction") {
      const ElementReader r(path, lines, node);
      SumoJunction j;
      j.id = r.text("id");
      j.type = r.text_or("type", "");
      j.position = {r.number("x"), r.number("y")};
      if (r.has("shape")) j.shape = r.shape("shape");
      j.internal_lanes = split_words(r.text_or("intLanes", ""));
      j.line = r.line();
      net.junctions.push_back(std::move(j));
    } else if (name == "connection") {
      const ElementReader r(path, lines, node);
      SumoConnection c;
      c.from_edge = r.text("from");
      c.to_edge = r.text("to");
      c.from_lane = r.integer("fromLane");
      c.to_lane = r.integer("toLane");
      c.via = r.text_or("via", "");
      c.traffic_light = r.text_or("tl", "");
      c.link_index = r.integer_or("linkIndex", -1);
      const std::string dir = r.text_or("dir", "?");
      c.dir = dir.empty() ? '?' : dir[0];
      c.line = r.line();
      net.connections.push_back(std::move(c));
    } else if (name == "tlLogic") {
      const ElementReader r(path, lines, node);
      net.traffic_lights.push_back(r.text("id"));
    }
  }
  if (net.edges.empty()) throw InputError(path + ": the network has no <edge> elements");
  return net;
}

void read_sumo_additional(const std::string& path, SumoNet& net, std::size_t max_bytes) {
  ParsedXml xml;
  parse_xml(path, xml, max_bytes);
  const pugi::xml_node root = xml.doc.child("additional");
  if (!root) {
    throw InputError(path + ": not a SUMO additional file: the root element is not <additional>");
  }
  for (pugi::xml_node node : root.children("parkingArea")) {
    const ElementReader r(path, *xml.lines, node);
    SumoParkingArea pa;
    pa.id = r.text("id");
    pa.lane = r.text("lane");
    pa.start_pos = r.number_or("startPos", 0.0);
    pa.end_pos = r.number_or("endPos", -1.0);
    pa.width = r.number_or("width", 0.0);
    pa.length = r.number_or("length", 0.0);
    pa.angle = r.number_or("angle", 0.0);
    pa.on_road = r.text_or("onRoad", "false") == "true";
    pa.roadside_capacity = r.integer_or("roadsideCapacity", 0);
    if (pa.roadside_capacity < 0) r.fail("attribute 'roadsideCapacity' must not be negative");
    pa.lefthand = r.text_or("lefthand", "false") == "true";
    pa.file = path;
    pa.line = r.line();
    for (pugi::xml_node sp : node.children("space")) {
      const ElementReader s(path, *xml.lines, sp);
      SumoParkingArea::Space space;
      space.x = s.number("x");
      space.y = s.number("y");
      space.has_width = s.has("width");
      space.has_length = s.has("length");
      space.has_angle = s.has("angle");
      space.width = s.number_or("width", 0.0);
      space.length = s.number_or("length", 0.0);
      space.angle = s.number_or("angle", 0.0);
      pa.spaces.push_back(space);
    }
    net.parking_areas.push_back(std::move(pa));
  }
}

}  // namespace s2sim::maps::detail
