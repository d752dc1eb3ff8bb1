#include "s2sim/scoring/reference_cache.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>

#include <s2sim/maps/map_store.h>
#include <s2sim/sim/atomic_file.h>
#include <s2sim/sim/binary_fields.h>
#include <s2sim/sim/input_error.h>
#include <s2sim/sim/sealed_payload.h>
#include <s2sim/sim/source_digest.h>
#include <s2sim/sim/version.h>

namespace s2sim::scoring {
namespace {

constexpr char kMagic[8] = {'S', '2', 'S', 'I', 'M', 'R', 'E', 'F'};
// Bump when the file layout changes, or when PDM-Closed or scene preparation plan differently
// without a new git revision (a dirty tree).
constexpr std::uint32_t kFormatVersion = 1;
// A PDM-Closed trajectory has 51 poses; anything longer is not one of ours.
constexpr std::uint32_t kMaxPoses = 1024;

const char* version_name(ScorerVersion v) {
  return v == ScorerVersion::kNavsimV2 ? "v2" : "v1";
}

using Reader = sim::BinaryReader;

}  // namespace

ReferenceKey reference_key(std::string split_hash,
                           const std::map<std::string, const maps::Map*>& maps_by_name,
                           ScorerVersion version) {
  ReferenceKey key;
  key.split_hash = std::move(split_hash);
  for (const auto& [name, map] : maps_by_name) {
    key.map_hashes.emplace(name, maps::compiled_map_hash(map->data()));
  }
  key.version = version;
  return key;
}

std::string reference_key_text(const ReferenceKey& key) {
  std::string text = "s2sim-reference/" + std::to_string(kFormatVersion) + " s2sim " + kVersion +
                     " " + kScoringSourceDigest + " scorer " + version_name(key.version) +
                     " split " + key.split_hash;
  for (const auto& [name, hash] : key.map_hashes) text += " map " + name + " " + hash;
  return text;
}

std::string serialize_references(
    std::string_view key_text,
    const std::map<std::string, std::vector<sim::Pose2>, std::less<>>& trajectories) {
  sim::BinaryWriter body;
  body.str(key_text);
  body.pod(static_cast<std::uint32_t>(trajectories.size()));
  for (const auto& [token, poses] : trajectories) {
    body.str(token);
    body.pod(static_cast<std::uint32_t>(poses.size()));
    for (const sim::Pose2& p : poses) body.pod(p.x), body.pod(p.y), body.pod(p.heading);
  }
  return sim::seal_payload({kMagic, sizeof kMagic}, kFormatVersion, body.take());
}

ReadReferences deserialize_references(std::string_view bytes) {
  ReadReferences out;
  const std::optional<std::string_view> payload =
      sim::unseal_payload(bytes, {kMagic, sizeof kMagic}, kFormatVersion);
  if (!payload) return out;
  Reader r(*payload);
  ReadReferences read;
  read.key_text = r.str();
  const auto count = r.pod<std::uint32_t>();
  for (std::uint32_t i = 0; i < count && r.ok(); ++i) {
    std::string token = r.str();
    const auto n = r.pod<std::uint32_t>();
    if (n == 0 || n > kMaxPoses) return out;
    std::vector<sim::Pose2> poses(n);
    for (sim::Pose2& p : poses) {
      p.x = r.pod<double>(), p.y = r.pod<double>(), p.heading = r.pod<double>();
      if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.heading)) return out;
    }
    if (!read.trajectories.emplace(std::move(token), std::move(poses)).second) return out;
  }
  if (!r.ok() || !r.at_end()) return out;
  read.ok = true;
  return read;
}

ReferenceCache::ReferenceCache(std::string dir, const ReferenceKey& key)
    : dir_(std::move(dir)),
      file_(dir_ + "/" + key.split_hash + "-" + version_name(key.version) + ".s2ref"),
      key_text_(reference_key_text(key)),
      version_(key.version) {
  if (!std::filesystem::exists(file_)) return;  // nothing stored yet
  ReadReferences read = deserialize_references(sim::read_cache_file(file_));
  if (!read.ok) {
    warning_ = file_ + ": the reference cache is corrupt or of another format; planning again";
  } else if (read.key_text != key_text_) {
    warning_ = file_ +
               ": the reference cache was made for other maps, scorer or s2sim build; planning "
               "again";
  } else {
    trajectories_ = std::move(read.trajectories);
    stored_ = trajectories_.size();
  }
  if (!warning_.empty()) std::fprintf(stderr, "s2sim: warning: %s\n", warning_.c_str());
}

std::size_t ReferenceCache::stored() const {
  const std::lock_guard lock(mutex_);
  return stored_;
}

std::size_t ReferenceCache::planned() const {
  const std::lock_guard lock(mutex_);
  return planned_;
}

PreparedScene ReferenceCache::prepare(const scenarios::Scene& scene, const maps::Map& map) {
  std::vector<sim::Pose2> known;
  {
    const std::lock_guard lock(mutex_);
    const auto it = trajectories_.find(scene.token);
    if (it != trajectories_.end()) known = it->second;
  }
  if (!known.empty()) return prepare_scene(scene, map, version_, known);
  PreparedScene prepared = prepare_scene(scene, map, version_);
  if (prepared.pdm_closed.trajectory.empty()) return prepared;
  const std::lock_guard lock(mutex_);
  if (trajectories_.emplace(scene.token, prepared.pdm_closed.trajectory).second) ++planned_;
  return prepared;
}

void ReferenceCache::save() const {
  const std::lock_guard lock(mutex_);
  if (planned_ == 0) return;
  sim::write_cache_file(file_, serialize_references(key_text_, trajectories_), "reference cache");
}

}  // namespace s2sim::scoring
