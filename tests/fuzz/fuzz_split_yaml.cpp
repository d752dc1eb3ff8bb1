// Split definitions (scenarios/src/split_definition.cpp, `scenes generate --split FILE`). Maps
// are looked up in tests/data/maps only, so a definition hashes small test networks.

#include <s2sim/scenarios/split_definition.h>
#include <s2sim/sim/input_error.h>

#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace s2sim::scenarios;
  static const MapSearchPath maps{{std::string(S2SIM_SOURCE_DIR) + "/tests/data/maps"}};
  const std::string path = s2sim::fuzz::write_input(data, size, "split.yaml");
  try {
    const SplitDefinition split = load_split_definition(path, maps);
    (void)split;
  } catch (const s2sim::InputError&) {
  }
  return 0;
}
