#pragma once

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include <s2sim/scenarios/episode_log.h>

namespace s2sim::scenarios {

// The episode store: the episode logs of one split's scenes, an SQLite file beside the scene store
// (schema: docs/formats.md, "Episode store").
inline constexpr int kEpisodeStoreSchemaVersion = 1;

struct EpisodeStoreMetadata {
  int schema_version = kEpisodeStoreSchemaVersion;
  std::string split_name;
  std::string split_hash;  // of the scene store the episodes belong to
  double horizon_s = 0.0;  // requested; an episode's own horizon_s() may be shorter
  std::size_t episode_count = 0;
  std::string s2sim_version;
  std::string sumo_version;
};

// "<dir>/<name>.sqlite" -> "<dir>/<name>.episodes.sqlite".
std::string default_episode_store_file(const std::string& scene_store_file);

// The canonical bytes of an episode log (format: docs/formats.md, "Episode store"); values on
// the scene store's grid take 1-3 bytes. Decoding throws InputError naming `context`.
std::string encode_episode_log(const EpisodeLog& episode);
EpisodeLog decode_episode_log(std::string_view bytes, const std::string& context);

// A read-only view of an episode store; const methods are safe from several threads.
class EpisodeStore {
 public:
  // Throws InputError naming the file if it is missing, not SQLite, not an episode store, from
  // a newer schema or inconsistent.
  static EpisodeStore open(const std::string& path);
  EpisodeStore(EpisodeStore&&) noexcept;
  EpisodeStore& operator=(EpisodeStore&&) noexcept;
  ~EpisodeStore();

  const std::string& path() const;
  const EpisodeStoreMetadata& metadata() const;
  std::size_t size() const;
  std::vector<std::string> tokens() const;  // sorted
  bool contains(std::string_view token) const;
  // Throws InputError naming the file and the token for an unknown token or a damaged row.
  EpisodeLog load(std::string_view token) const;
  // Throws InputError naming both files unless the episodes were cut for the scene store with
  // this split hash (a regenerated or edited split needs its episode logs cut again).
  void check_split_hash(const std::string& split_hash, const std::string& scene_store_path) const;

 private:
  struct Impl;
  explicit EpisodeStore(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

// Writes a new store at `path` through `<path>.tmp`; nothing appears at `path` before commit().
class EpisodeStoreWriter {
 public:
  EpisodeStoreWriter(std::string path, EpisodeStoreMetadata metadata);
  EpisodeStoreWriter(const EpisodeStoreWriter&) = delete;
  EpisodeStoreWriter& operator=(const EpisodeStoreWriter&) = delete;
  ~EpisodeStoreWriter();

  // `encoded` = encode_episode_log(episode); a second episode of one token is an InputError.
  void add_encoded(const std::string& token, double horizon_s, std::string_view encoded);
  std::size_t size() const;
  // Writes the metadata (episode_count), closes and renames; returns the bytes written.
  std::uintmax_t commit();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace s2sim::scenarios
