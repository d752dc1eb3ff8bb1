#pragma once

#include <filesystem>
#include <string>

#include <s2sim/sensors/training_sample.h>

namespace s2sim::sensors {

// What a model's training samples hold, from a training config of python/s2sim/train/configs
// (its `model` section: name and field overrides).
struct ModelInputs {
  FeatureSet features = FeatureSet::kEgoMlp;
  SampleResolution resolution;
};

// `ego_mlp` -> ego_mlp; `transfuser`, `transfuser-mini` -> transfuser at camera_width x
// camera_height (default 1024 x 256, both sizes); `s2vla-tiny` -> s2vla with 112 px tiles
// (448 / vit_pool 4), `s2vla-internvl3-2b` -> 448 px (vit_pool 1); `image_size` / `vit_pool`
// overrides count. Throws s2sim::InputError naming the file and the field for anything else.
ModelInputs model_inputs_of_config(const std::filesystem::path& training_config);

// "1024x256" (TransFuser's camera) or "112" (S2-VLA's tile side) applied to `resolution` for
// `features`; throws s2sim::InputError naming --resolution.
SampleResolution parse_resolution(const std::string& text, FeatureSet features,
                                  SampleResolution resolution);

}  // namespace s2sim::sensors
