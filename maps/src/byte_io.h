#pragma once

#include <cstdint>
#include <vector>

#include <s2sim/maps/map_polygon.h>
#include <s2sim/sim/binary_fields.h>

// The compiled-map cache's fields (map data and query indices): sim's binary fields plus the
// map's point and index arrays (u32 counts).
namespace s2sim::maps::detail {

class Writer : public sim::BinaryWriter {
 public:
  void points(const std::vector<Point2>& v) {
    pod(static_cast<std::uint32_t>(v.size()));
    for (const Point2& p : v) pod(p.x), pod(p.y);
  }
  void indices(const std::vector<std::uint32_t>& v) {
    pod(static_cast<std::uint32_t>(v.size()));
    for (std::uint32_t i : v) pod(i);
  }
};

class Reader : public sim::BinaryReader {
 public:
  using BinaryReader::BinaryReader;
  std::vector<Point2> points() {
    std::vector<Point2> v(count(16));
    for (Point2& p : v) p.x = pod<double>(), p.y = pod<double>();
    return v;
  }
  std::vector<std::uint32_t> indices() {
    std::vector<std::uint32_t> v(count(4));
    for (std::uint32_t& i : v) i = pod<std::uint32_t>();
    return v;
  }
};

}  // namespace s2sim::maps::detail
