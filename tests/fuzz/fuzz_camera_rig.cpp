// Camera rig YAML (sensors/src/camera_rig.cpp, `--rig FILE`). A rig that loads gives finite
// camera-to-ego transforms.

#include <cmath>

#include <s2sim/sensors/camera_rig.h>
#include <s2sim/sim/input_error.h>

#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace s2sim::sensors;
  const std::string path = s2sim::fuzz::write_input(data, size, "rig.yaml");
  CameraRig rig;
  try {
    rig = load_camera_rig(path);
  } catch (const RigError&) {
    return 0;
  } catch (const s2sim::InputError&) {
    return 0;
  }
  for (const CameraCalibration& camera : rig.cameras) {
    for (double v : camera_to_ego_matrix(camera)) {
      if (!std::isfinite(v)) s2sim::fuzz::property_violated("rig loaded with a non-finite pose");
    }
  }
  return 0;
}
