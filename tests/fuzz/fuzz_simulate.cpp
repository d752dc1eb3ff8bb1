// `s2sim simulate`'s input (sim/app/simulate_command.cpp, compiled into this harness): the real
// subcommand parses the case file, rolls every case out and prints the result (to a discarded
// stream).

#include <iostream>
#include <sstream>
#include <vector>

#include <CLI/CLI.hpp>

#include <s2sim/sim/input_error.h>

#include "commands.h"
#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = s2sim::fuzz::write_input(data, size, "cases.json");
  CLI::App app("s2sim");
  s2sim::app::add_simulate_command(app);
  std::ostringstream discarded;
  std::streambuf* const cout_buffer = std::cout.rdbuf(discarded.rdbuf());
  try {
    app.parse(std::vector<std::string>{path, "-i", "simulate"});  // CLI11 wants them reversed
  } catch (const s2sim::InputError&) {
  }
  std::cout.rdbuf(cout_buffer);
  return 0;
}
