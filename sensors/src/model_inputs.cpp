#include "s2sim/sensors/model_inputs.h"

#include <charconv>

#include <nlohmann/json.hpp>

#include <s2sim/sensors/internvl_tiles.h>
#include <s2sim/sim/input_error.h>
#include <s2sim/sim/json_input.h>

namespace s2sim::sensors {
namespace {

int int_field(const nlohmann::json& section, const char* key, int fallback,
              const std::string& where) {
  if (!section.contains(key)) return fallback;
  const nlohmann::json& v = section[key];
  if (!v.is_number_integer() || v.get<long long>() < 1 || v.get<long long>() > 100000) {
    throw InputError(where + ": model." + key + " must be a positive integer");
  }
  return v.get<int>();
}

bool parse_int(std::string_view text, int& value) {
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  return ec == std::errc() && end == text.data() + text.size() && value > 0 && value <= 100000;
}

}  // namespace

ModelInputs model_inputs_of_config(const std::filesystem::path& training_config) {
  const std::string file = training_config.string();
  const nlohmann::json doc = json_input::parse_file(file);
  if (!doc.is_object() || !doc.contains("model") || !doc["model"].is_object() ||
      !doc["model"].contains("name") || !doc["model"]["name"].is_string()) {
    throw InputError(file +
                     ": model.name: missing (a training config of "
                     "python/s2sim/train/configs)");
  }
  const nlohmann::json& model = doc["model"];
  const std::string name = model["name"].get<std::string>();
  ModelInputs in;
  if (name == "ego_mlp") {
    in.features = FeatureSet::kEgoMlp;
  } else if (name == "transfuser" || name == "transfuser-mini") {
    in.features = FeatureSet::kTransfuser;
    in.resolution.camera_width_px = int_field(model, "camera_width", 1024, file);
    in.resolution.camera_height_px = int_field(model, "camera_height", 256, file);
  } else if (name == "s2vla-tiny" || name == "s2vla-internvl3-2b") {
    in.features = FeatureSet::kS2vla;
    const int image = int_field(model, "image_size", kInternvlTilePx, file);
    if (image != kInternvlTilePx) {
      throw InputError(file + ": model.image_size " + std::to_string(image) +
                       ": the exporter tiles at InternVL's 448 only");
    }
    const int pool = int_field(model, "vit_pool", name == "s2vla-tiny" ? 4 : 1, file);
    if (kInternvlTilePx % pool) {
      throw InputError(file + ": model.vit_pool " + std::to_string(pool) + " does not divide 448");
    }
    in.resolution.tile_px = kInternvlTilePx / pool;
  } else {
    throw InputError(file + ": model.name '" + name +
                     "' has no sample feature set (ego_mlp, transfuser, transfuser-mini, "
                     "s2vla-tiny, s2vla-internvl3-2b)");
  }
  return in;
}

SampleResolution parse_resolution(const std::string& text, FeatureSet features,
                                  SampleResolution resolution) {
  if (features == FeatureSet::kTransfuser) {
    const std::size_t x = text.find('x');
    int w = 0, h = 0;
    if (x == std::string::npos || !parse_int(std::string_view(text).substr(0, x), w) ||
        !parse_int(std::string_view(text).substr(x + 1), h)) {
      throw InputError("--resolution '" + text +
                       "': TransFuser's camera is WIDTHxHEIGHT (NAVSIM's 1024x256)");
    }
    resolution.camera_width_px = w;
    resolution.camera_height_px = h;
  } else if (features == FeatureSet::kS2vla) {
    int side = 0;
    if (!parse_int(text, side) || kInternvlTilePx % side) {
      throw InputError("--resolution '" + text +
                       "': S2-VLA's tile side must divide 448 (448, 224, 112, 64, ...)");
    }
    resolution.tile_px = side;
  } else {
    throw InputError("--resolution: ego_mlp samples have no images");
  }
  return resolution;
}

}  // namespace s2sim::sensors
