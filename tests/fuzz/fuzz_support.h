#pragma once

// Shared by the libFuzzer harnesses (docs/fuzzing.md). A harness catches only the exceptions a
// parser documents for bad input (s2sim::InputError, or the library's own error type); anything
// else escapes, and libFuzzer reports it as a crash: bad input must never surface as a raw
// library exception, a sanitizer report or an abort.

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

#include <unistd.h>

namespace s2sim::fuzz {

// The parsers under test read paths: each input goes to one file per process and harness, named
// `file_name` so that the parser sees the extension it dispatches on.
inline std::string write_input(const std::uint8_t* data, std::size_t size,
                               const std::string& file_name) {
  static const std::filesystem::path dir = [] {
    auto d = std::filesystem::temp_directory_path() / ("s2sim-fuzz-" + std::to_string(::getpid()));
    std::filesystem::create_directories(d);
    return d;
  }();
  const std::string path = (dir / file_name).string();
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  out.close();
  if (!out) std::abort();  // the harness's own environment, not the input, is broken
  return path;
}

inline std::string_view as_text(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

// A property the code under test promises (e.g. a round trip) does not hold for this input.
[[noreturn]] inline void property_violated(const char* what) {
  std::fprintf(stderr, "s2sim fuzz: property violated: %s\n", what);
  std::abort();
}

}  // namespace s2sim::fuzz
