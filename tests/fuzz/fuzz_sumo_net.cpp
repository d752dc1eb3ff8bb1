// SUMO network import (maps/src/sumo_net_reader.cpp, sumo_import.cpp): XML, shapes, junctions,
// connections, and gzip (an input starting with the gzip magic is inflated first).

#include <s2sim/maps/sumo_import.h>
#include <s2sim/sim/input_error.h>

#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = s2sim::fuzz::write_input(data, size, "input.net.xml");
  s2sim::maps::ImportOptions options;
  options.find_additional_files = false;  // no stray .add.xml from the temp folder
  try {
    const s2sim::maps::MapData map = s2sim::maps::import_sumo_network(path, options);
    (void)map;
  } catch (const s2sim::InputError&) {
  }
  return 0;
}
