// `s2sim simulate`'s input (app/simulate_command.cpp, compiled into this harness): the real
// subcommand parses the case file, rolls every case out and prints the result (standard output
// is /dev/null).

#include <vector>

#include <CLI/CLI.hpp>
#include <fcntl.h>
#include <unistd.h>

#include <s2sim/sim/input_error.h>

#include "commands.h"
#include "fuzz_support.h"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  const int null_fd = ::open("/dev/null", O_WRONLY);
  if (null_fd < 0 || ::dup2(null_fd, STDOUT_FILENO) < 0) std::abort();
  ::close(null_fd);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = s2sim::fuzz::write_input(data, size, "cases.json");
  CLI::App app("s2sim");
  s2sim::app::add_simulate_command(app);
  try {
    app.parse(std::vector<std::string>{path, "-i", "simulate"});  // CLI11 wants them reversed
  } catch (const s2sim::InputError&) {
  }
  return 0;
}
