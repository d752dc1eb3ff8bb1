#pragma once

#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>

#include <s2sim/closed_loop/background_agents.h>
#include <s2sim/scoring/aggregation.h>

namespace s2sim::closed_loop {

// What the PDM-Closed reference episodes of a split depend on besides the code: the scenes
// (split hash), the compiled maps (by map name), the agents, the horizon and replanning period,
// where the episodes' logs come from and the SUMO version.
struct ReferenceEpisodeKey {
  std::string split_hash;
  std::map<std::string, std::string> map_hashes;  // map name -> compiled-map hash
  AgentsMode agents = AgentsMode::kLog;
  double horizon_s = 15.0;
  double replan_period_s = 0.5;
  // "scene_logs", or the episode store's identity (its split hash, horizon, s2sim and SUMO
  // versions).
  std::string episodes = "scene_logs";
  std::string sumo_version;
};

// The key's fields plus the s2sim version, the digest of the sources the episodes come from
// (sim/source_digest.h) and the file's format version: a file made from other sources is never
// used.
std::string reference_episode_key_text(const ReferenceEpisodeKey& key);

// The metrics of PDM-Closed's reference episode of every scene of a split (closed-loop PDMS's EP
// normalisation, episode_scores.h), kept on disk so that closed-loop runs of other policies on
// the same split and settings do not drive PDM-Closed again (about two thirds of a closed-loop
// run's time). One file per split and settings,
// `<dir>/<split hash>-closed-loop-<agents>-<settings digest>.s2clref` (docs/formats.md,
// "Reference cache"). A file whose key differs or that is not intact is ignored with one warning
// naming it, and replaced by save(). The stored metrics are the computed doubles, bit for bit,
// so scores are the same with and without the cache. Thread-safe; the file is the same for any
// number of threads.
//
// A cold run drives a reference episode per scene for up to half an hour (`sumo` agents), so
// insert() also saves the file every `save_every` new entries: a run that is killed keeps all
// but the last `save_every` of the reference episodes it drove. Its `--resume` drives the
// references of the scenes it still runs; the next run that needs the lost ones drives them.
class ReferenceEpisodeCache {
 public:
  static constexpr std::size_t kDefaultSaveEvery = 256;

  ReferenceEpisodeCache(std::string dir, const ReferenceEpisodeKey& key,
                        std::size_t save_every = kDefaultSaveEvery);

  const std::string& file() const { return file_; }
  const std::string& warning() const { return warning_; }
  std::size_t stored() const;    // entries read from the file
  std::size_t computed() const;  // entries added since

  std::optional<scoring::ProposalMetrics> find(std::string_view token) const;
  // Saves the file (as save()) when this insert makes `save_every` entries since the last save.
  void insert(const std::string& token, const scoring::ProposalMetrics& metrics);

  // Writes the file atomically when something was added since it was last read or written.
  // Throws InputError naming the file when it cannot be written.
  void save();

 private:
  std::string dir_;
  std::string file_;
  std::string key_text_;
  std::string warning_;
  mutable std::mutex mutex_;
  std::map<std::string, scoring::ProposalMetrics, std::less<>> metrics_;  // by token
  std::size_t save_every_;
  std::size_t stored_ = 0;
  std::size_t computed_ = 0;
  std::size_t computed_when_saved_ = 0;

  void save_locked();  // with mutex_ held
};

// The file format, exposed for tests.
std::string serialize_reference_episodes(
    std::string_view key_text,
    const std::map<std::string, scoring::ProposalMetrics, std::less<>>& metrics);
struct ReadReferenceEpisodes {
  bool ok = false;
  std::string key_text = {};
  std::map<std::string, scoring::ProposalMetrics, std::less<>> metrics = {};
};
ReadReferenceEpisodes deserialize_reference_episodes(std::string_view bytes);

}  // namespace s2sim::closed_loop
