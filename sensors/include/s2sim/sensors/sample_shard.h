#pragma once

#include <cstddef>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include <s2sim/sensors/npz_file.h>
#include <s2sim/sensors/training_sample.h>

namespace s2sim::sensors {

// "shard-00042.npz".
std::string shard_file_name(std::size_t shard);

// The arrays of one shard of the sample format (docs/models.md): the keys of `features`, each
// with the sample count as its first axis, in sorted key order (as s2sim.train.samples writes
// them); `token` is <U64, images uint8, everything else float32.
std::vector<NpyArray> shard_arrays(std::span<const TrainingSample> samples, FeatureSet features,
                                   const SampleResolution& resolution);

// Writes them as `directory`/shard_file_name(shard), atomically (write_npz).
void write_sample_shard(const std::filesystem::path& directory, std::size_t shard,
                        std::span<const TrainingSample> samples, FeatureSet features,
                        const SampleResolution& resolution);

}  // namespace s2sim::sensors
