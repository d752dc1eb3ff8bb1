#include "s2sim/sim/atomic_file.h"

#include <cerrno>
#include <charconv>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>

#include <fcntl.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/un.h>
#include <unistd.h>

#include "s2sim/sim/input_error.h"

namespace s2sim::sim {
namespace {

namespace fs = std::filesystem;

// As the kernel's limit on nested links (ELOOP).
constexpr int kMaxSymlinkDepth = 40;

[[noreturn]] void fail(const std::string& path, const char* what, int error) {
  throw std::runtime_error(path + ": " + what + ": " + std::strerror(error));
}

// The descriptor a shell-style name stands for (`/dev/stdout` -> 1), or -1. Opening these names
// again would start a new file description at offset 0, so `>> log` would be overwritten.
int named_descriptor(const std::string& path) {
  if (path == "/dev/stdout") return 1;
  if (path == "/dev/stderr") return 2;
  for (const std::string_view prefix :
       {std::string_view("/dev/fd/"), std::string_view("/proc/self/fd/")}) {
    if (!path.starts_with(prefix)) continue;
    const char* first = path.data() + prefix.size();
    const char* last = path.data() + path.size();
    int fd = -1;
    const auto [end, ec] = std::from_chars(first, last, fd);
    if (ec == std::errc() && end == last && first != last && fd >= 0) return fd;
  }
  return -1;
}

void write_all(int fd, std::string_view contents, const std::string& path) {
  std::size_t written = 0;
  while (written < contents.size()) {
    const ssize_t n = ::write(fd, contents.data() + written, contents.size() - written);
    if (n < 0) {
      if (errno == EINTR) continue;
      fail(path, "write failed", errno);
    }
    written += static_cast<std::size_t>(n);
  }
}

// Follows every link of the last path component; the result is not a link (it may not exist).
fs::path resolve_links(const std::string& path) {
  fs::path p(path);
  for (int depth = 0;; ++depth) {
    struct stat st {};
    if (::lstat(p.c_str(), &st) != 0 || !S_ISLNK(st.st_mode)) return p;
    if (depth == kMaxSymlinkDepth) fail(path, "cannot resolve the symbolic link", ELOOP);
    std::error_code ec;
    const fs::path target = fs::read_symlink(p, ec);
    if (ec) fail(path, "cannot read the symbolic link", ec.value());
    p = target.is_absolute() ? target : p.parent_path() / target;
  }
}

void write_to_device(const fs::path& target, std::string_view contents, const std::string& path) {
  const int fd = ::open(target.c_str(), O_WRONLY | O_NOCTTY | O_CLOEXEC);
  if (fd < 0) fail(path, "cannot open for writing", errno);
  try {
    write_all(fd, contents, path);
  } catch (...) {
    ::close(fd);
    throw;
  }
  if (::close(fd) != 0) fail(path, "close failed", errno);
}

void write_to_socket(const fs::path& target, std::string_view contents, const std::string& path) {
  sockaddr_un address{};
  address.sun_family = AF_UNIX;
  if (target.native().size() >= sizeof(address.sun_path)) {
    fail(path, "cannot connect to the socket", ENAMETOOLONG);
  }
  std::memcpy(address.sun_path, target.c_str(), target.native().size());
  const int fd = ::socket(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (fd < 0) fail(path, "cannot create a socket", errno);
  if (::connect(fd, reinterpret_cast<const sockaddr*>(&address), sizeof(address)) != 0) {
    const int error = errno;
    ::close(fd);
    fail(path, "cannot connect to the socket", error);
  }
  try {
    write_all(fd, contents, path);
  } catch (...) {
    ::close(fd);
    throw;
  }
  ::close(fd);
}

void replace_atomically(const std::string& target, std::string_view contents, mode_t mode,
                        const std::string& path) {
  const fs::path target_path(target);
  if (target_path.has_parent_path()) {
    std::error_code ec;
    fs::create_directories(target_path.parent_path(), ec);
    if (ec) {
      throw std::runtime_error(path + ": cannot create the folder " +
                               target_path.parent_path().string() + ": " + ec.message());
    }
  }
  std::string tmp = target + ".tmp.XXXXXX";
  const int fd = ::mkstemp(tmp.data());
  if (fd < 0) fail(path, "cannot create a temporary file", errno);
  const auto give_up = [&](const char* what) {
    const int error = errno;
    ::close(fd);
    ::unlink(tmp.c_str());
    fail(path, what, error);
  };
  try {
    write_all(fd, contents, path);
  } catch (...) {
    ::close(fd);
    ::unlink(tmp.c_str());
    throw;
  }
  if (::fchmod(fd, mode) != 0) give_up("chmod failed");
  if (::fsync(fd) != 0) give_up("fsync failed");
  if (::close(fd) != 0) {
    const int error = errno;
    ::unlink(tmp.c_str());
    fail(path, "close failed", error);
  }
  if (std::rename(tmp.c_str(), target.c_str()) != 0) {
    const int error = errno;
    ::unlink(tmp.c_str());
    fail(path, "rename failed", error);
  }
}

}  // namespace

void write_file_atomically(const std::string& path, std::string_view contents) {
  if (const int fd = named_descriptor(path); fd >= 0) {
    write_all(fd, contents, path);
    return;
  }
  const fs::path target = resolve_links(path);
  struct stat st {};
  if (::stat(target.c_str(), &st) != 0) {
    replace_atomically(target.string(), contents, 0644, path);
  } else if (S_ISSOCK(st.st_mode)) {
    write_to_socket(target, contents, path);
  } else if (S_ISCHR(st.st_mode) || S_ISBLK(st.st_mode) || S_ISFIFO(st.st_mode)) {
    write_to_device(target, contents, path);
  } else {
    // A regular file keeps its permissions; a directory makes the rename fail (EISDIR).
    const mode_t mode = S_ISREG(st.st_mode) ? (st.st_mode & 07777) : 0644;
    replace_atomically(target.string(), contents, mode, path);
  }
}

void refuse_output_over_input(const std::string& output_option, const std::string& output,
                              const std::string& input_option, const std::string& input) {
  if (output.empty() || input.empty()) return;
  struct stat st {};
  if (::stat(output.c_str(), &st) != 0 || !S_ISREG(st.st_mode)) return;
  std::error_code ec;
  if (fs::equivalent(output, input, ec) && !ec) {
    throw InputError(output_option + " " + output + ": is the same file as " + input_option + " " +
                     input + " (writing it would destroy the input)");
  }
}

}  // namespace s2sim::sim
