#include "s2sim/closed_loop/reference_episode_cache.h"

#include <cmath>
#include <cstdio>
#include <filesystem>

#include <s2sim/sim/binary_fields.h>
#include <s2sim/sim/content_hash.h>
#include <s2sim/sim/sealed_payload.h>
#include <s2sim/sim/source_digest.h>
#include <s2sim/sim/version.h>

namespace s2sim::closed_loop {
namespace {

constexpr char kMagic[8] = {'S', '2', 'S', 'I', 'M', 'C', 'L', 'R'};
// Bump when the layout changes, or when the reference episodes come out differently without a
// new git revision (a dirty tree).
constexpr std::uint32_t kFormatVersion = 1;

// ProposalMetrics's fields in file order.
constexpr double scoring::ProposalMetrics::*kFields[] = {
    &scoring::ProposalMetrics::no_at_fault_collisions,
    &scoring::ProposalMetrics::drivable_area_compliance,
    &scoring::ProposalMetrics::driving_direction_compliance,
    &scoring::ProposalMetrics::traffic_light_compliance,
    &scoring::ProposalMetrics::time_to_collision_within_bound,
    &scoring::ProposalMetrics::comfort,
    &scoring::ProposalMetrics::lane_keeping,
    &scoring::ProposalMetrics::history_comfort,
    &scoring::ProposalMetrics::progress_raw_m,
};

// %.17g: the doubles' exact text, so the key of 0.5 s is always the same string.
std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

// The key without the build: what the file's name is made from, so that a new build replaces
// the file of the same settings instead of adding one.
std::string settings_text(const ReferenceEpisodeKey& key) {
  std::string text = "split " + key.split_hash + " agents " +
                     std::string(agents_mode_name(key.agents)) + " horizon " +
                     number(key.horizon_s) + " replan " + number(key.replan_period_s) +
                     " episodes " + key.episodes + " sumo " + key.sumo_version;
  for (const auto& [name, hash] : key.map_hashes) text += " map " + name + " " + hash;
  return text;
}

}  // namespace

std::string reference_episode_key_text(const ReferenceEpisodeKey& key) {
  return "s2sim-closed-loop-reference/" + std::to_string(kFormatVersion) + " s2sim " +
         std::string(kVersion) + " " + kClosedLoopSourceDigest + " " + settings_text(key);
}

std::string serialize_reference_episodes(
    std::string_view key_text,
    const std::map<std::string, scoring::ProposalMetrics, std::less<>>& metrics) {
  sim::BinaryWriter body;
  body.str(key_text);
  body.pod(static_cast<std::uint32_t>(metrics.size()));
  for (const auto& [token, m] : metrics) {
    body.str(token);
    for (const auto field : kFields) body.pod(m.*field);
  }
  return sim::seal_payload({kMagic, sizeof kMagic}, kFormatVersion, body.take());
}

ReadReferenceEpisodes deserialize_reference_episodes(std::string_view bytes) {
  ReadReferenceEpisodes out;
  const std::optional<std::string_view> payload =
      sim::unseal_payload(bytes, {kMagic, sizeof kMagic}, kFormatVersion);
  if (!payload) return out;
  sim::BinaryReader r(*payload);
  ReadReferenceEpisodes read;
  read.key_text = r.str();
  const std::uint32_t count = r.count(4 + sizeof kFields / sizeof kFields[0] * 8);
  for (std::uint32_t i = 0; i < count && r.ok(); ++i) {
    std::string token = r.str();
    scoring::ProposalMetrics m;
    for (const auto field : kFields) {
      m.*field = r.pod<double>();
      if (!std::isfinite(m.*field)) return out;
    }
    if (!read.metrics.emplace(std::move(token), m).second) return out;
  }
  if (!r.ok() || !r.at_end()) return out;
  read.ok = true;
  return read;
}

ReferenceEpisodeCache::ReferenceEpisodeCache(std::string dir, const ReferenceEpisodeKey& key,
                                             std::size_t save_every)
    : dir_(std::move(dir)),
      file_(dir_ + "/" + key.split_hash + "-closed-loop-" +
            std::string(agents_mode_name(key.agents)) + "-" +
            sim::sha256_hex(settings_text(key)).substr(0, 16) + ".s2clref"),
      key_text_(reference_episode_key_text(key)),
      save_every_(save_every == 0 ? 1 : save_every) {
  if (!std::filesystem::exists(file_)) return;  // nothing stored yet
  ReadReferenceEpisodes read = deserialize_reference_episodes(sim::read_cache_file(file_));
  if (!read.ok) {
    warning_ = file_ + ": the reference cache is corrupt or of another format; driving again";
  } else if (read.key_text != key_text_) {
    warning_ = file_ + ": the reference cache was made by another s2sim build; driving again";
  } else {
    metrics_ = std::move(read.metrics);
    stored_ = metrics_.size();
  }
  if (!warning_.empty()) std::fprintf(stderr, "s2sim: warning: %s\n", warning_.c_str());
}

std::size_t ReferenceEpisodeCache::stored() const {
  const std::lock_guard lock(mutex_);
  return stored_;
}

std::size_t ReferenceEpisodeCache::computed() const {
  const std::lock_guard lock(mutex_);
  return computed_;
}

std::optional<scoring::ProposalMetrics> ReferenceEpisodeCache::find(std::string_view token) const {
  const std::lock_guard lock(mutex_);
  const auto it = metrics_.find(token);
  if (it == metrics_.end()) return std::nullopt;
  return it->second;
}

void ReferenceEpisodeCache::insert(const std::string& token,
                                   const scoring::ProposalMetrics& metrics) {
  const std::lock_guard lock(mutex_);
  if (!metrics_.emplace(token, metrics).second) return;
  ++computed_;
  if (computed_ - computed_when_saved_ >= save_every_) save_locked();
}

void ReferenceEpisodeCache::save() {
  const std::lock_guard lock(mutex_);
  save_locked();
}

void ReferenceEpisodeCache::save_locked() {
  if (computed_ == computed_when_saved_) return;
  sim::write_cache_file(file_, serialize_reference_episodes(key_text_, metrics_),
                        "reference cache");
  computed_when_saved_ = computed_;
}

}  // namespace s2sim::closed_loop
