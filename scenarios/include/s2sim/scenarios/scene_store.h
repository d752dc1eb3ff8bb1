#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include <s2sim/scenarios/scene.h>

namespace s2sim::scenarios {

// The scene store: one SQLite file per split (schema: docs/formats.md, "Scene store").
inline constexpr int kSceneStoreSchemaVersion = 1;

struct StoreMetadata {
  int schema_version = kSceneStoreSchemaVersion;
  std::string split_name;
  std::string split_hash;  // content hash of the whole split (see split_content_hash)
  std::size_t scene_count = 0;
  std::string definition_hash;  // SHA-256 of the split definition the scenes came from
  std::string s2sim_version;
  std::string sumo_version;
  // What generation kept and dropped, "key=count" separated by spaces (mining filters, then
  // "dropped.<rule>=N" for the difficulty filtering); "" in stores written before it existed.
  std::string generation_counts;
};

// One row of the store's index: what list/stats need without decoding scenes.
struct SceneSummary {
  std::string token;
  std::string log_name;
  std::string map_name;
  std::int64_t t0_us = 0;
  std::string ego_vehicle_id;
  DrivingCommand driving_command = DrivingCommand::kUnknown;
  double ego_speed_mps = 0.0;  // at t0
  int num_objects = 0;
  std::string content_hash;
};

// The split hash: SHA-256 over the schema version and every (token, scene content hash) in
// store order (log name, t0, token). It depends on scene contents only, never on the machine,
// the number of workers or the s2sim build.
struct TokenAndHash {
  std::string token;
  std::string content_hash;
};
std::string split_content_hash(const std::vector<TokenAndHash>& scenes_in_store_order);

// A read-only, thread-safe view of a scene store. Any number of threads may call its const
// methods concurrently (one serialized SQLite connection; decoding happens outside it).
class SceneStore {
 public:
  // Throws InputError naming the file if it is missing, not SQLite, not a scene store, from a
  // newer schema, or inconsistent.
  static SceneStore open(const std::string& path);
  SceneStore(SceneStore&&) noexcept;
  SceneStore& operator=(SceneStore&&) noexcept;
  ~SceneStore();

  const std::string& path() const;
  const StoreMetadata& metadata() const;
  std::size_t size() const;
  // Index rows in store order (log name, t0, token).
  std::vector<SceneSummary> list() const;
  bool contains(std::string_view token) const;
  // Decodes one scene and checks its content hash. Throws InputError for an unknown token or a
  // damaged row, naming the file and the token.
  Scene load(std::string_view token) const;
  // The scene's canonical encoded bytes (scene_codec.h), hash-checked.
  std::string load_encoded(std::string_view token) const;
  // Re-hashes every scene and the split; throws InputError on the first mismatch.
  void verify() const;
  // Recomputes the split hash from the index rows' content hashes (cheap: no scene is decoded;
  // load() checks each scene against its row) and throws InputError naming the store when it
  // differs from the one in its metadata, which runs record in their manifests.
  void verify_split_hash() const;

 private:
  struct Impl;
  explicit SceneStore(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

// Writes a new store at `path` through `<path>.tmp`: nothing appears at `path` until commit()
// succeeds; a writer destroyed without commit removes its temporary file.
class SceneStoreWriter {
 public:
  SceneStoreWriter(std::string path, StoreMetadata metadata);
  SceneStoreWriter(const SceneStoreWriter&) = delete;
  SceneStoreWriter& operator=(const SceneStoreWriter&) = delete;
  ~SceneStoreWriter();

  // Validates and adds a scene (any order; duplicates of a token are an InputError).
  void add(const Scene& scene);
  // Adds an already encoded scene (the bytes of encode_scene).
  void add_encoded(const Scene& scene, std::string_view encoded);
  std::size_t size() const;
  // Writes the metadata with the split hash, closes and renames. Returns the split hash.
  std::string commit();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Adds `scene` to the store at `store_path`, replacing a scene with the same token; the file is
// rewritten through a temporary file and renamed. Returns the new split hash.
std::string import_scene(const std::string& store_path, const Scene& scene);

}  // namespace s2sim::scenarios
