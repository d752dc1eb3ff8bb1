#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include <s2sim/maps/map.h>

namespace s2sim::maps {

// The most bytes a network or additional file may hold, after gunzipping: 512 MiB, ~130x LuST.
// A small .gz can inflate to gigabytes; inflating stops at this bound.
inline constexpr std::size_t kMaxMapFileBytes = std::size_t{512} << 20;

// The largest |x| or |y| (and any other number: widths, lengths, positions) a network may hold:
// 20,000 km. SUMO shifts projected networks near the origin (LuST: netOffset -285448.66,
// -5492398.13), and even un-shifted UTM coordinates (eastings < 1,000 km, northings < 10,000 km
// with the southern false northing) fit. Beyond this, doubles lose the centimetres the geometry
// needs, and the drivable-area index would need coarse cells.
inline constexpr double kMaxMapCoordinate_m = 2.0e7;

// The most points one shape (a lane, junction or crossing) may have. Real networks stay far
// below (LuST: 59); the exact unions cost superlinear time in the points of one lane (8,000:
// ~5 s, 20,000: ~18 s on this project's machine), so above kWarnShapePoints a lane gets a
// warning and above kMaxShapePoints the network is refused.
inline constexpr std::size_t kMaxShapePoints = 10000;
inline constexpr std::size_t kWarnShapePoints = 2000;

struct ImportOptions {
  // SUMO additional files whose <parkingArea>s become car-park areas.
  std::vector<std::string> additional_files = {};
  // Also use every "<stem>*.add.xml" beside the network "<stem>.net.xml[.gz]".
  bool find_additional_files = true;
  // Every piece (lane segment, bend, junction shape, parking strip) is grown by this much before
  // the unions, so that the 0.01 m rounding gaps of SUMO coordinates close.
  double gap_closing_m = 0.01;
  // SUMO lane shapes kink at every vertex; nuPlan's lanes are curves. Each interior vertex of a
  // road lane becomes a circular arc (within half of each of its segments, so lane ends stay),
  // drawn as chords at most this far from the arc; the lane's area and baseline both follow it.
  // 0 keeps SUMO's polylines.
  double smoothing_chord_error_m = 0.03;
  // Files larger than this (decompressed) are an InputError naming the file and the bound.
  std::size_t max_file_bytes = kMaxMapFileBytes;
};

// The files an import reads: the network first, then the additional files.
std::vector<std::string> import_sources(const std::string& net_path,
                                        const ImportOptions& options = {});

// Imports a SUMO network (.net.xml or .net.xml.gz, SUMO 1.x format). Throws s2sim::InputError
// naming the file, line and element for bad input; irregularities that can be repaired are
// listed in MapData::warnings.
MapData import_sumo_network(const std::string& net_path, const ImportOptions& options = {});

}  // namespace s2sim::maps
