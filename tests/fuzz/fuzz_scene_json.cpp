// Scene JSON (scenarios/src/scene_json.cpp, what `scenes import` reads). A scene that parses
// must print and parse back to the same text and the same binary encoding (export -> import
// is exact, docs/formats.md).

#include <s2sim/scenarios/scene_codec.h>
#include <s2sim/scenarios/scene_json.h>
#include <s2sim/sim/input_error.h>

#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace s2sim::scenarios;
  Scene scene;
  try {
    scene = scene_from_json_text(s2sim::fuzz::as_text(data, size), "fuzz.json");
  } catch (const s2sim::InputError&) {
    return 0;
  }
  const std::string text = scene_to_json_text(scene);
  const Scene again = scene_from_json_text(text, "fuzz.json (printed again)");
  if (scene_to_json_text(again) != text) s2sim::fuzz::property_violated("scene JSON round trip");
  if (encode_scene(again) != encode_scene(scene)) {
    s2sim::fuzz::property_violated("scene JSON -> binary encoding differs after a round trip");
  }
  return 0;
}
