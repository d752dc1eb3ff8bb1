// A training config's model -> the feature set and resolution `dataset export --config` writes,
// on the shipped configs; --resolution's two forms and their errors.
#include <filesystem>
#include <fstream>
#include <functional>

#include <gtest/gtest.h>

#include <s2sim/sensors/model_inputs.h>
#include <s2sim/sim/input_error.h>

namespace s2sim::sensors {
namespace {

namespace fs = std::filesystem;

fs::path shipped(const char* name) {
  return fs::path(S2SIM_SOURCE_DIR) / "python/s2sim/train/configs" / name;
}

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(ModelInputs, ShippedConfigsGiveTheirModelsFeatureSetAndResolution) {
  EXPECT_EQ(model_inputs_of_config(shipped("ego_mlp.json")).features, FeatureSet::kEgoMlp);
  const ModelInputs tf = model_inputs_of_config(shipped("transfuser_mini.json"));
  EXPECT_EQ(tf.features, FeatureSet::kTransfuser);
  EXPECT_EQ(tf.resolution.camera_width_px, 1024);
  EXPECT_EQ(tf.resolution.camera_height_px, 256);
  const ModelInputs vla = model_inputs_of_config(shipped("s2vla_tiny.json"));
  EXPECT_EQ(vla.features, FeatureSet::kS2vla);
  EXPECT_EQ(vla.resolution.tile_px, 112);  // 448 / vit_pool 4
}

TEST(ModelInputs, OverridesAndUnknownModelsInAConfig) {
  const fs::path dir = fs::path(::testing::TempDir()) / "model_inputs_test";
  fs::create_directories(dir);
  std::ofstream(dir / "vla.json") << R"({"model": {"name": "s2vla-internvl3-2b"}})";
  EXPECT_EQ(model_inputs_of_config(dir / "vla.json").resolution.tile_px, 448);
  std::ofstream(dir / "pooled.json") << R"({"model": {"name": "s2vla-tiny", "vit_pool": 2}})";
  EXPECT_EQ(model_inputs_of_config(dir / "pooled.json").resolution.tile_px, 224);
  std::ofstream(dir / "other.json") << R"({"model": {"name": "resnet"}})";
  EXPECT_EQ(error_of([&] { model_inputs_of_config(dir / "other.json"); }),
            (dir / "other.json").string() +
                ": model.name 'resnet' has no sample feature set (ego_mlp, transfuser, "
                "transfuser-mini, s2vla-tiny, s2vla-internvl3-2b)");
}

TEST(ParseResolution, CameraSizeForTransfuserTileSideForS2vla) {
  const SampleResolution r = parse_resolution("512x128", FeatureSet::kTransfuser, {});
  EXPECT_EQ(r.camera_width_px, 512);
  EXPECT_EQ(r.camera_height_px, 128);
  EXPECT_EQ(r.tile_px, 448);
  EXPECT_EQ(parse_resolution("56", FeatureSet::kS2vla, {}).tile_px, 56);
  EXPECT_EQ(error_of([] { parse_resolution("100", FeatureSet::kS2vla, {}); }),
            "--resolution '100': S2-VLA's tile side must divide 448 (448, 224, 112, 64, ...)");
  EXPECT_EQ(error_of([] { parse_resolution("512x", FeatureSet::kTransfuser, {}); }),
            "--resolution '512x': TransFuser's camera is WIDTHxHEIGHT (NAVSIM's 1024x256)");
  EXPECT_EQ(error_of([] { parse_resolution("64", FeatureSet::kEgoMlp, {}); }),
            "--resolution: ego_mlp samples have no images");
}

}  // namespace
}  // namespace s2sim::sensors
