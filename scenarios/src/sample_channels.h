// Ego and object samples on the storage grid, the part of the scene and episode encodings
// (docs/formats.md) that is the same in both. Private to the scenarios library.
#pragma once

#include <span>

#include <s2sim/scenarios/scene.h>

#include "grid_stream.h"

namespace s2sim::scenarios {

// Storage grid, steps per unit: 0.1 mm, 1 microradian, 0.1 mm/s and 0.1 mm/s^2.
inline constexpr double kPositionScale = 1e4;
inline constexpr double kHeadingScale = 1e6;
inline constexpr double kRateScale = 1e4;

// Seven channels (x, y, heading, vx, vy, ax, ay), interleaved sample by sample.
void write_ego_samples(GridWriter& w, std::span<const EgoSample> samples);
void read_ego_samples(GridReader& r, std::span<EgoSample> samples);

// Five channels (x, y, heading, vx, vy) over the present samples only; the reader fills the
// samples whose `present` the caller has already set from the presence bitmap.
void write_object_samples(GridWriter& w, std::span<const ObjectSample> samples);
void read_object_samples(GridReader& r, std::span<ObjectSample> samples);

}  // namespace s2sim::scenarios
