#include "standard_output.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <string>

#include <unistd.h>

namespace s2sim::app {

StandardOutputError::StandardOutputError(int error)
    : std::runtime_error(std::string("cannot write to standard output: ") +
                         (error != 0 ? std::strerror(error) : "an earlier write failed")) {}

void buffer_standard_output() {
  if (::isatty(1)) return;  // a terminal keeps its line buffering
  static char buffer[std::size_t{1} << 20];
  std::setvbuf(stdout, buffer, _IOFBF, sizeof buffer);
}

void write_standard_output(std::string_view text) {
  errno = 0;
  if (std::fwrite(text.data(), 1, text.size(), stdout) != text.size() || std::fflush(stdout) != 0) {
    throw StandardOutputError(errno);
  }
}

// errno as a write to stdout can leave it; anything else in errno is not about stdout.
bool is_write_error(int error) {
  return error == ENOSPC || error == EPIPE || error == EIO || error == EDQUOT || error == EFBIG;
}

void finish_standard_output() {
  // A write that failed earlier (std::endl flushes at once) left its errno, if nothing since
  // replaced it.
  const int earlier = is_write_error(errno) ? errno : 0;
  errno = 0;
  // std::cout shares stdout's buffer (sync_with_stdio): its flush is fflush(stdout), and
  // stdout's error flag covers both.
  std::cout.flush();
  const bool flushed = std::fflush(stdout) == 0;
  const int now = errno;
  if (!flushed || std::ferror(stdout) || !std::cout) {
    std::clearerr(stdout);
    throw StandardOutputError(now != 0 ? now : earlier);
  }
}

}  // namespace s2sim::app
