#include "s2sim/sensors/sample_shard.h"

#include <cstdio>
#include <cstring>
#include <stdexcept>

namespace s2sim::sensors {
namespace {

constexpr std::size_t kTokenChars = 64;  // <U64

template <typename T>
void append_raw(std::vector<std::uint8_t>& bytes, const T* values, std::size_t count) {
  const auto* p = reinterpret_cast<const std::uint8_t*>(values);
  bytes.insert(bytes.end(), p, p + count * sizeof(T));
}

// Stacks one per-sample field of every sample; `expected` values per sample.
template <typename T, typename Get>
NpyArray stacked(std::string name, std::string descr, std::vector<std::size_t> shape,
                 std::span<const TrainingSample> samples, Get get) {
  std::size_t per_sample = 1;
  for (const std::size_t d : shape) per_sample *= d;
  NpyArray a{std::move(name), std::move(descr), {samples.size()}, {}};
  a.shape.insert(a.shape.end(), shape.begin(), shape.end());
  a.bytes.reserve(samples.size() * per_sample * sizeof(T));
  for (const TrainingSample& s : samples) {
    const auto& values = get(s);
    if (values.size() != per_sample) {
      throw std::invalid_argument("scene " + s.token + ": " + a.name + " has " +
                                  std::to_string(values.size()) + " values, expected " +
                                  std::to_string(per_sample));
    }
    append_raw(a.bytes, values.data(), values.size());
  }
  return a;
}

NpyArray token_array(std::span<const TrainingSample> samples) {
  NpyArray a{"token", "<U" + std::to_string(kTokenChars), {samples.size()}, {}};
  a.bytes.assign(samples.size() * kTokenChars * 4, 0);
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const std::string& t = samples[i].token;
    if (t.size() > kTokenChars) throw std::invalid_argument("token " + t + ": over 64 characters");
    // Tokens are ASCII hex: UTF-32LE is the byte and three zeros.
    for (std::size_t k = 0; k < t.size(); ++k) {
      a.bytes[(i * kTokenChars + k) * 4] = static_cast<std::uint8_t>(t[k]);
    }
  }
  return a;
}

}  // namespace

std::string shard_file_name(std::size_t shard) {
  char name[32];
  std::snprintf(name, sizeof name, "shard-%05zu.npz", shard);
  return name;
}

std::vector<NpyArray> shard_arrays(std::span<const TrainingSample> samples, FeatureSet features,
                                   const SampleResolution& r) {
  using S = const TrainingSample&;
  const bool transfuser = features == FeatureSet::kTransfuser;
  const bool s2vla = features == FeatureSet::kS2vla;
  const bool targets = transfuser || s2vla;
  const auto tile = static_cast<std::size_t>(r.tile_px);
  const std::size_t bev_rows = kBevTargetRows, bev_cols = kBevTargetCols, agents = kMaxAgentTargets,
                    lidar = kLidarHistogramSize;
  std::vector<NpyArray> out;
  // Sorted key order, as s2sim.train.samples.SampleWriter writes them.
  if (targets) {
    out.push_back(stacked<std::uint8_t>(
        "agent_labels", "|u1", {agents}, samples,
        [](S s) -> const auto& { return s.agents.labels; }));
    out.push_back(stacked<float>("agent_states", "<f4", {agents, 5}, samples, [](S s) {
      std::vector<float> flat;
      for (const auto& box : s.agents.states) flat.insert(flat.end(), box.begin(), box.end());
      return flat;
    }));
    out.push_back(stacked<std::uint8_t>(
        "bev_semantic", "|u1", {bev_rows, bev_cols}, samples,
        [](S s) -> const auto& { return s.bev_semantic; }));
  }
  if (s2vla) {
    out.push_back(stacked<std::uint8_t>(
        "cam_f0_tiles", "|u1", {9, 3, tile, tile}, samples,
        [](S s) -> const auto& { return s.cam_f0_tiles; }));
  }
  out.push_back(stacked<float>(
      "ego_history", "<f4", {4, 7}, samples, [](S s) -> const auto& { return s.ego_history; }));
  out.push_back(stacked<float>(
      "ego_status", "<f4", {8}, samples, [](S s) -> const auto& { return s.ego_status; }));
  if (transfuser) {
    out.push_back(stacked<float>(
        "lidar_histogram", "<f4", {lidar, lidar}, samples,
        [](S s) -> const auto& { return s.lidar_histogram; }));
  }
  out.push_back(token_array(samples));
  out.push_back(stacked<float>(
      "trajectory", "<f4", {8, 3}, samples, [](S s) -> const auto& { return s.trajectory; }));
  if (transfuser) {
    out.push_back(stacked<std::uint8_t>(
        "transfuser_camera", "|u1",
        {static_cast<std::size_t>(r.camera_height_px), static_cast<std::size_t>(r.camera_width_px),
         3},
        samples, [](S s) -> const auto& { return s.transfuser_camera; }));
  }
  return out;
}

void write_sample_shard(const std::filesystem::path& directory, std::size_t shard,
                        std::span<const TrainingSample> samples, FeatureSet features,
                        const SampleResolution& resolution) {
  const std::vector<NpyArray> arrays = shard_arrays(samples, features, resolution);
  write_npz(directory / shard_file_name(shard), arrays);
}

}  // namespace s2sim::sensors
