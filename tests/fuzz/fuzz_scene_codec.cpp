// The scene store's binary scene decoder (scenarios/src/scene_codec.cpp; the bytes after
// inflating a store row). A scene that decodes re-encodes canonically: decoding that encoding
// gives the same bytes again.

#include <s2sim/scenarios/scene_codec.h>
#include <s2sim/sim/input_error.h>

#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace s2sim::scenarios;
  Scene scene;
  try {
    scene = decode_scene(s2sim::fuzz::as_text(data, size), "fuzz.sqlite: scene");
  } catch (const s2sim::InputError&) {
    return 0;
  }
  const std::string bytes = encode_scene(scene);
  const Scene again = decode_scene(bytes, "fuzz.sqlite: scene (encoded again)");
  if (encode_scene(again) != bytes) s2sim::fuzz::property_violated("scene codec round trip");
  return 0;
}
