#pragma once
// Standard output as a result channel: a full disk or a closed pipe must not end a command with
// exit code 0 (`s2sim score ... > result.json` on a full disk would leave an empty result).

#include <stdexcept>
#include <string_view>

namespace s2sim::app {

// "cannot write to standard output: <strerror>"; main() prints it as "s2sim: <message>" and
// exits with code 1.
class StandardOutputError : public std::runtime_error {
 public:
  explicit StandardOutputError(int error);
};

// Gives a stdout that is not a terminal a 1 MiB buffer: glibc forgets the errno of a failed
// write, so only a write that fails in finish_standard_output() can be named (a smaller result
// is then written in one piece at the end). Call before anything is written.
void buffer_standard_output();

// Writes `text` to stdout and flushes it, so the error is seen (and its errno named) at once.
void write_standard_output(std::string_view text);

// Flushes std::cout and stdout; throws StandardOutputError when a write failed, now or earlier.
void finish_standard_output();

}  // namespace s2sim::app
