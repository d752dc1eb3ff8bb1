#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include <s2sim/scenarios/scene.h>

namespace s2sim::scenarios {

// The canonical binary form of a scene (format: docs/formats.md, "Scene store"). Every double
// round-trips bit-exactly; values on the storage grid (see quantise_for_storage) take 1-3 bytes
// as varint deltas, any other value takes 9 bytes. The scene's content hash is the SHA-256 of
// these bytes.
// Version 2 added parking stops and pedestrians for re-simulation; version 1 still decodes.
inline constexpr int kSceneCodecVersion = 2;
std::string encode_scene(const Scene& scene);
// Throws InputError naming `context` (file and token) if the bytes are not a valid scene.
Scene decode_scene(std::string_view bytes, const std::string& context);

// SHA-256 of encode_scene(scene), 64 lowercase hex characters.
std::string scene_content_hash(const Scene& scene);

// Rounds generated values to the storage grid: positions and lane positions to 0.1 mm, headings
// to 1 microradian, velocities and accelerations to 0.1 mm/s (s^2). Far below anything a
// policy or the scorer can resolve, and it makes generated scenes ~4x smaller.
void quantise_for_storage(Scene& scene);
// The same grid for single values, for other stored records cut from the same logs (episode
// logs), so that they agree with the scenes bit for bit.
double quantise_position(double v);
double quantise_heading_angle(double heading_rad);
double quantise_rate(double v);

// The largest t0_us a scene may have: 2^62 us (146,000 years), so that every sample's timestamp
// (t0_us -1.5 s .. +5 s) and any sum of two of them fits an int64.
inline constexpr std::int64_t kMaxT0_us = std::int64_t{1} << 62;

// Checks what the types cannot: token format, a map name (maps/map_name.h), 0 <= t0_us <=
// kMaxT0_us, finite numbers, positive sizes, a route, unique track tokens. Throws InputError
// naming `context` and the field.
void validate_scene(const Scene& scene, const std::string& context);

}  // namespace s2sim::scenarios
