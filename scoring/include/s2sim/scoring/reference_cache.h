#pragma once

#include <map>
#include <mutex>
#include <string>
#include <string_view>
#include <vector>

#include <s2sim/maps/map.h>
#include <s2sim/scenarios/scene.h>
#include <s2sim/scoring/aggregation.h>
#include <s2sim/scoring/scene_preparation.h>
#include <s2sim/sim/pose2.h>

namespace s2sim::scoring {

// What a split's PDM-Closed references depend on besides the code: the scenes (split hash), the
// compiled maps they are on (maps::compiled_map_hash, by map name) and the scorer version whose
// rules PDM-Closed plans with.
struct ReferenceKey {
  std::string split_hash;
  std::map<std::string, std::string> map_hashes;  // map name -> compiled-map hash
  ScorerVersion version = ScorerVersion::kNavsimV1;
};

// The key of a split's references on these loaded maps (hashing each compiled map, ~10 ms per
// MB of map).
ReferenceKey reference_key(std::string split_hash,
                           const std::map<std::string, const maps::Map*>& maps_by_name,
                           ScorerVersion version);

// The text a cache file's key is compared by: the key's fields, the s2sim version and git
// revision and the cache's own format version, so a file from another build is never used.
std::string reference_key_text(const ReferenceKey& key);

// PDM-Closed's reference trajectory of every scene of a split, kept on disk so that a second
// `s2sim rescore` of any run on that split does not plan again (planning is two thirds of a
// scene's scoring time). One file per split and scorer version,
// `<dir>/<split hash>-<v1|v2>.s2ref` (docs/formats.md, "Reference cache"): its header holds the
// key text, its payload a SHA-256 checksum. A file whose key differs (other maps, another
// build) or that is not intact is ignored with one warning naming it, and replaced by save().
// prepare() gives exactly prepare_scene()'s scoring context either way: the stored poses are
// the planned doubles, bit for bit. Thread-safe; save() writes entries in token order, so the
// file is the same for any number of threads.
class ReferenceCache {
 public:
  ReferenceCache(std::string dir, const ReferenceKey& key);

  const std::string& file() const { return file_; }
  // Set when a file existed but could not be used (also printed on stderr).
  const std::string& warning() const { return warning_; }
  std::size_t stored() const;   // entries read from the file
  std::size_t planned() const;  // entries planned since

  // prepare_scene(scene, map, version): with the stored reference when the scene has one
  // (then PreparedScene::pdm_closed holds only the trajectory), else planned and remembered.
  PreparedScene prepare(const scenarios::Scene& scene, const maps::Map& map);

  // Writes the file atomically when something was planned since it was read. Throws InputError
  // naming the file when it cannot be written.
  void save() const;

 private:
  std::string dir_;
  std::string file_;
  std::string key_text_;
  ScorerVersion version_ = ScorerVersion::kNavsimV1;
  std::string warning_;
  mutable std::mutex mutex_;  // guards the table and the counts
  std::map<std::string, std::vector<sim::Pose2>, std::less<>> trajectories_;  // by token
  std::size_t stored_ = 0;
  std::size_t planned_ = 0;
};

// The file format, exposed for tests: the bytes of a cache file and their reading (nullopt-like
// empty result and ok = false for anything that is not an intact file of this format).
std::string serialize_references(
    std::string_view key_text,
    const std::map<std::string, std::vector<sim::Pose2>, std::less<>>& trajectories);
struct ReadReferences {
  bool ok = false;
  std::string key_text = {};
  std::map<std::string, std::vector<sim::Pose2>, std::less<>> trajectories = {};
};
ReadReferences deserialize_references(std::string_view bytes);

}  // namespace s2sim::scoring
