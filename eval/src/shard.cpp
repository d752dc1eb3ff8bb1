#include "s2sim/eval/shard.h"

#include <charconv>
#include <map>
#include <utility>

#include <s2sim/sim/input_error.h>

namespace s2sim::eval {
namespace {

constexpr std::size_t kMaxShards = 100000;

bool parse_count(std::string_view text, std::size_t& value) {
  if (text.empty()) return false;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  return ec == std::errc() && end == text.data() + text.size();
}

}  // namespace

Shard parse_shard(const std::string& text, const std::string& option) {
  const std::size_t slash = text.find('/');
  Shard s;
  if (slash != std::string::npos && parse_count(std::string_view(text).substr(0, slash), s.index) &&
      parse_count(std::string_view(text).substr(slash + 1), s.count) && s.count >= 1 &&
      s.count <= kMaxShards && s.index < s.count) {
    return s;
  }
  throw InputError(option + ": expected I/N with 0 <= I < N <= " + std::to_string(kMaxShards) +
                   " (shard I of N, counted from 0), got '" + text + "'");
}

std::string shard_name(const Shard& shard) {
  return std::to_string(shard.index) + "/" + std::to_string(shard.count);
}

std::vector<std::size_t> shard_assignment(const std::vector<scenarios::SceneSummary>& scenes,
                                          std::size_t count) {
  std::map<std::pair<std::string, std::string>, std::size_t> sequence_number;
  std::vector<std::size_t> shard_of;
  shard_of.reserve(scenes.size());
  for (const scenarios::SceneSummary& s : scenes) {
    const auto [it, added] = sequence_number.emplace(std::make_pair(s.log_name, s.ego_vehicle_id),
                                                     sequence_number.size());
    shard_of.push_back(count == 0 ? 0 : it->second % count);
  }
  return shard_of;
}

std::vector<scenarios::SceneSummary> scenes_of_shard(
    const std::vector<scenarios::SceneSummary>& scenes, const Shard& shard) {
  if (shard.count == 0) return scenes;
  const std::vector<std::size_t> shard_of = shard_assignment(scenes, shard.count);
  std::vector<scenarios::SceneSummary> picked;
  for (std::size_t i = 0; i < scenes.size(); ++i) {
    if (shard_of[i] == shard.index) picked.push_back(scenes[i]);
  }
  return picked;
}

}  // namespace s2sim::eval
