#include "s2sim/policy/frame_socket.h"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <thread>
#include <utility>

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/mman.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/uio.h>
#include <sys/un.h>
#include <unistd.h>

namespace s2sim::policy::remote {

namespace {

using Clock = std::chrono::steady_clock;

constexpr int kSocketBufferBytes = 4 << 20;

std::string errno_text(int err) {
  return std::strerror(err);
}

// A deadline `timeout_s` from now; negative or infinite = never.
class Deadline {
 public:
  explicit Deadline(double timeout_s) {
    if (std::isfinite(timeout_s) && timeout_s >= 0.0) {
      end_ = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                std::chrono::duration<double>(std::min(timeout_s, 1e9)));
      forever_ = false;
    }
  }
  // Milliseconds left for poll(): -1 = forever, 0 = expired.
  int poll_ms() const {
    if (forever_) return -1;
    const auto left = end_ - Clock::now();
    if (left <= Clock::duration::zero()) return 0;
    const auto ms = std::chrono::ceil<std::chrono::milliseconds>(left).count();
    return static_cast<int>(std::min<long long>(ms, std::numeric_limits<int>::max()));
  }
  bool expired() const { return !forever_ && Clock::now() >= end_; }

 private:
  Clock::time_point end_{};
  bool forever_ = true;
};

std::string seconds_text(double s) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%g", s);
  return buf;
}

// Waits until fd is ready for `events`; false when the deadline passed first.
bool wait_for(int fd, short events, const Deadline& deadline) {
  for (;;) {
    pollfd p{fd, events, 0};
    const int ms = deadline.poll_ms();
    if (ms == 0) {
      // One last non-blocking look.
      const int r = ::poll(&p, 1, 0);
      return r > 0;
    }
    const int r = ::poll(&p, 1, ms);
    if (r > 0) return true;
    if (r == 0) {
      if (deadline.expired()) return false;
      continue;
    }
    if (errno == EINTR) continue;
    throw ConnectionError("poll failed: " + errno_text(errno));
  }
}

void tune_socket(int fd, bool tcp) {
  int size = kSocketBufferBytes;
  ::setsockopt(fd, SOL_SOCKET, SO_SNDBUF, &size, sizeof(size));
  ::setsockopt(fd, SOL_SOCKET, SO_RCVBUF, &size, sizeof(size));
  if (tcp) {
    int one = 1;
    ::setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof(one));
  }
}

struct SocketAddress {
  sockaddr_storage storage{};
  socklen_t length = 0;
  int family = AF_UNIX;
  const sockaddr* get() const { return reinterpret_cast<const sockaddr*>(&storage); }
};

SocketAddress to_sockaddr(const Address& address) {
  SocketAddress out;
  if (address.kind == Address::Kind::kUnix) {
    auto* un = reinterpret_cast<sockaddr_un*>(&out.storage);
    un->sun_family = AF_UNIX;
    if (address.path.empty() || address.path.size() >= sizeof(un->sun_path)) {
      throw std::invalid_argument("unix socket path '" + address.path +
                                  "' is empty or longer than " +
                                  std::to_string(sizeof(un->sun_path) - 1) + " bytes");
    }
    std::memcpy(un->sun_path, address.path.c_str(), address.path.size() + 1);
    out.length = static_cast<socklen_t>(offsetof(sockaddr_un, sun_path) + address.path.size() + 1);
    out.family = AF_UNIX;
    return out;
  }
  const std::string host = address.host == "localhost" ? "127.0.0.1" : address.host;
  if (address.port < 0 || address.port > 65535) {
    throw std::invalid_argument("port " + std::to_string(address.port) + " is outside 0..65535");
  }
  auto* v4 = reinterpret_cast<sockaddr_in*>(&out.storage);
  if (::inet_pton(AF_INET, host.c_str(), &v4->sin_addr) == 1) {
    v4->sin_family = AF_INET;
    v4->sin_port = htons(static_cast<std::uint16_t>(address.port));
    out.length = sizeof(sockaddr_in);
    out.family = AF_INET;
    return out;
  }
  out.storage = {};
  auto* v6 = reinterpret_cast<sockaddr_in6*>(&out.storage);
  if (::inet_pton(AF_INET6, host.c_str(), &v6->sin6_addr) == 1) {
    v6->sin6_family = AF_INET6;
    v6->sin6_port = htons(static_cast<std::uint16_t>(address.port));
    out.length = sizeof(sockaddr_in6);
    out.family = AF_INET6;
    return out;
  }
  throw std::invalid_argument("'" + address.host +
                              "' is not an IPv4 address, an [IPv6] address or localhost");
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// Addresses

std::string Address::text() const {
  if (kind == Kind::kUnix) return "unix:" + path;
  const bool v6 = host.find(':') != std::string::npos;
  return "tcp:" + (v6 ? "[" + host + "]" : host) + ":" + std::to_string(port);
}

Address parse_address(std::string_view text) {
  const auto bad = [&](const std::string& why) {
    return std::invalid_argument("bad address '" + std::string(text) + "': " + why +
                                 " (expected unix:/path or tcp:HOST:PORT)");
  };
  Address a;
  if (text.starts_with("unix:")) {
    a.kind = Address::Kind::kUnix;
    a.path = std::string(text.substr(5));
    if (a.path.empty()) throw bad("empty socket path");
    if (a.path.size() >= sizeof(sockaddr_un{}.sun_path)) {
      throw bad("the socket path is longer than " +
                std::to_string(sizeof(sockaddr_un{}.sun_path) - 1) + " bytes");
    }
    if (a.path.find('\0') != std::string::npos) throw bad("NUL in the socket path");
    return a;
  }
  if (!text.starts_with("tcp:")) throw bad("no 'unix:' or 'tcp:' prefix");
  a.kind = Address::Kind::kTcp;
  std::string_view rest = text.substr(4);
  std::string_view port_text;
  if (rest.starts_with("[")) {
    const std::size_t close = rest.find(']');
    if (close == std::string_view::npos) throw bad("missing ']'");
    a.host = std::string(rest.substr(1, close - 1));
    if (close + 1 >= rest.size() || rest[close + 1] != ':') throw bad("missing ':PORT'");
    port_text = rest.substr(close + 2);
    in6_addr v6{};
    if (::inet_pton(AF_INET6, a.host.c_str(), &v6) != 1) throw bad("not an IPv6 address");
  } else {
    const std::size_t colon = rest.rfind(':');
    if (colon == std::string_view::npos) throw bad("missing ':PORT'");
    a.host = std::string(rest.substr(0, colon));
    port_text = rest.substr(colon + 1);
    in_addr v4{};
    if (a.host != "localhost" && ::inet_pton(AF_INET, a.host.c_str(), &v4) != 1) {
      throw bad("the host must be an IPv4 address, [IPv6] or localhost");
    }
  }
  if (port_text.empty() || port_text.size() > 5 ||
      !std::all_of(port_text.begin(), port_text.end(),
                   [](char c) { return c >= '0' && c <= '9'; })) {
    throw bad("the port must be a number 0..65535");
  }
  int port = 0;
  std::from_chars(port_text.data(), port_text.data() + port_text.size(), port);
  if (port > 65535) throw bad("the port must be a number 0..65535");
  a.port = port;
  return a;
}

bool is_loopback(const Address& address) {
  if (address.kind == Address::Kind::kUnix) return true;
  if (address.host == "localhost") return true;
  in_addr v4{};
  if (::inet_pton(AF_INET, address.host.c_str(), &v4) == 1) {
    return (ntohl(v4.s_addr) >> 24) == 127;
  }
  in6_addr v6{};
  if (::inet_pton(AF_INET6, address.host.c_str(), &v6) == 1) {
    if (IN6_IS_ADDR_LOOPBACK(&v6)) return true;
    if (IN6_IS_ADDR_V4MAPPED(&v6)) return v6.s6_addr[12] == 127;
  }
  return false;
}

// ---------------------------------------------------------------------------------------------
// FrameSocket

FrameSocket::FrameSocket(FrameSocket&& other) noexcept : fd_(std::exchange(other.fd_, -1)) {}

FrameSocket& FrameSocket::operator=(FrameSocket&& other) noexcept {
  if (this != &other) {
    close();
    fd_ = std::exchange(other.fd_, -1);
  }
  return *this;
}

FrameSocket::~FrameSocket() {
  close();
}

void FrameSocket::close() {
  if (fd_ >= 0) {
    ::close(fd_);
    fd_ = -1;
  }
}

FrameSocket FrameSocket::connect(const Address& address, double timeout_s) {
  const SocketAddress sa = to_sockaddr(address);
  const Deadline deadline(timeout_s);
  const bool tcp = address.kind == Address::Kind::kTcp;
  auto delay = std::chrono::milliseconds(5);
  int last_error = 0;
  for (;;) {
    const int fd = ::socket(sa.family, SOCK_STREAM | SOCK_CLOEXEC | SOCK_NONBLOCK, 0);
    if (fd < 0) throw ConnectionError("socket() failed: " + errno_text(errno));
    FrameSocket sock(fd);
    tune_socket(fd, tcp);
    int r;
    do {
      r = ::connect(fd, sa.get(), sa.length);
    } while (r < 0 && errno == EINTR);
    int err = r == 0 ? 0 : errno;
    if (err == EINPROGRESS) {
      if (!wait_for(fd, POLLOUT, deadline)) {
        throw DeadlineExceeded("connect to " + address.text() + ": no connection within " +
                               seconds_text(timeout_s) + " s");
      }
      socklen_t len = sizeof(err);
      if (::getsockopt(fd, SOL_SOCKET, SO_ERROR, &err, &len) < 0) err = errno;
    }
    if (err == 0) return sock;
    // A server that is still starting: no socket file yet, or nobody listening (or, for Unix
    // sockets, a full backlog).
    if (err != ENOENT && err != ECONNREFUSED && err != EAGAIN) {
      throw ConnectionError("connect to " + address.text() + " failed: " + errno_text(err));
    }
    last_error = err;
    sock.close();
    if (deadline.expired()) break;
    const int left_ms = deadline.poll_ms();
    auto sleep = delay;
    if (left_ms >= 0) sleep = std::min(sleep, std::chrono::milliseconds(left_ms));
    std::this_thread::sleep_for(sleep);
    delay = std::min(delay * 2, std::chrono::milliseconds(100));
    if (deadline.expired()) break;
  }
  throw DeadlineExceeded("connect to " + address.text() + ": no server within " +
                         seconds_text(timeout_s) + " s (" + errno_text(last_error) + ")");
}

void FrameSocket::send_frame(std::span<const std::uint8_t> payload, double timeout_s) {
  if (fd_ < 0) throw ConnectionError("send on a closed connection");
  if (payload.empty()) throw std::invalid_argument("send_frame: a frame holds at least 1 byte");
  if (payload.size() > std::numeric_limits<std::uint32_t>::max()) {
    throw std::invalid_argument("send_frame: " + std::to_string(payload.size()) +
                                " bytes do not fit a 4-byte length");
  }
  const Deadline deadline(timeout_s);
  const auto n = static_cast<std::uint32_t>(payload.size());
  std::uint8_t header[4] = {static_cast<std::uint8_t>(n >> 24), static_cast<std::uint8_t>(n >> 16),
                            static_cast<std::uint8_t>(n >> 8), static_cast<std::uint8_t>(n)};
  iovec iov[2];
  iov[0] = {header, sizeof(header)};
  iov[1] = {const_cast<std::uint8_t*>(payload.data()), payload.size()};
  std::size_t first = 0;  // first iovec with bytes left
  const std::size_t total = sizeof(header) + payload.size();
  std::size_t sent = 0;
  while (sent < total) {
    msghdr msg{};
    msg.msg_iov = iov + first;
    msg.msg_iovlen = 2 - first;
    const ssize_t r = ::sendmsg(fd_, &msg, MSG_NOSIGNAL | MSG_DONTWAIT);
    if (r < 0) {
      if (errno == EINTR) continue;
      if (errno == EAGAIN || errno == EWOULDBLOCK) {
        if (!wait_for(fd_, POLLOUT, deadline)) {
          throw DeadlineExceeded("sending a frame: " + std::to_string(sent) + " of " +
                                 std::to_string(total) + " bytes sent within " +
                                 seconds_text(timeout_s) + " s");
        }
        continue;
      }
      if (errno == EPIPE || errno == ECONNRESET) {
        throw ConnectionError("connection closed by the peer after " + std::to_string(sent) +
                              " of " + std::to_string(total) + " bytes sent");
      }
      throw ConnectionError("send failed: " + errno_text(errno));
    }
    auto done = static_cast<std::size_t>(r);
    sent += done;
    while (first < 2 && done >= iov[first].iov_len) {
      done -= iov[first].iov_len;
      iov[first].iov_len = 0;
      ++first;
    }
    if (first < 2 && done > 0) {
      iov[first].iov_base = static_cast<std::uint8_t*>(iov[first].iov_base) + done;
      iov[first].iov_len -= done;
    }
  }
}

namespace {

// Reserves n bytes; a large buffer is backed by transparent huge pages where the kernel offers
// them only on request (THP "madvise"): far fewer page faults for a camera frame.
void reserve_huge(std::vector<std::uint8_t>& v, std::size_t n) {
  v.reserve(n);
  constexpr std::uintptr_t kHuge = std::uintptr_t{2} << 20;
  if (n < 2 * kHuge) return;
  const auto begin = reinterpret_cast<std::uintptr_t>(v.data());
  const std::uintptr_t first = (begin + kHuge - 1) & ~(kHuge - 1);
  const std::uintptr_t last = (begin + n) & ~(kHuge - 1);
  if (last > first) ::madvise(reinterpret_cast<void*>(first), last - first, MADV_HUGEPAGE);
}

enum class ReadStatus { kDone, kClosed, kTimeout };

// Reads exactly `size` bytes into `out`; `got` counts what arrived.
ReadStatus read_exactly(int fd, std::uint8_t* out, std::size_t size, std::size_t& got,
                        const Deadline& deadline) {
  while (got < size) {
    const ssize_t r = ::recv(fd, out + got, size - got, MSG_DONTWAIT);
    if (r > 0) {
      got += static_cast<std::size_t>(r);
      continue;
    }
    if (r == 0) return ReadStatus::kClosed;
    if (errno == EINTR) continue;
    if (errno == EAGAIN || errno == EWOULDBLOCK) {
      if (!wait_for(fd, POLLIN, deadline)) return ReadStatus::kTimeout;
      continue;
    }
    if (errno == ECONNRESET) return ReadStatus::kClosed;
    throw ConnectionError("receive failed: " + errno_text(errno));
  }
  return ReadStatus::kDone;
}

}  // namespace

std::vector<std::uint8_t> FrameSocket::receive_frame(std::size_t max_bytes, double timeout_s) {
  if (fd_ < 0) throw ConnectionError("receive on a closed connection");
  const Deadline deadline(timeout_s);
  std::uint8_t header[4];
  std::size_t got = 0;
  switch (read_exactly(fd_, header, sizeof(header), got, deadline)) {
    case ReadStatus::kDone:
      break;
    case ReadStatus::kClosed:
      if (got == 0) throw ConnectionError("connection closed by the peer");
      throw ConnectionError("connection closed after " + std::to_string(got) +
                            " of 4 bytes of a frame's length");
    case ReadStatus::kTimeout:
      throw DeadlineExceeded("no frame within " + seconds_text(timeout_s) + " s" +
                             (got ? " (" + std::to_string(got) + " of 4 length bytes)" : ""));
  }
  const std::size_t n = (std::size_t{header[0]} << 24) | (std::size_t{header[1]} << 16) |
                        (std::size_t{header[2]} << 8) | std::size_t{header[3]};
  if (n == 0) throw ConnectionError("received a frame of length 0 (a frame holds at least 1 byte)");
  if (n > max_bytes) {
    throw ConnectionError("received a frame of " + std::to_string(n) + " bytes, more than the " +
                          std::to_string(max_bytes) + " bytes allowed");
  }
  std::vector<std::uint8_t> payload;
  reserve_huge(payload, n);
  payload.resize(n);
  got = 0;
  switch (read_exactly(fd_, payload.data(), n, got, deadline)) {
    case ReadStatus::kDone:
      break;
    case ReadStatus::kClosed:
      throw ConnectionError("connection closed after " + std::to_string(got) + " of " +
                            std::to_string(n) + " bytes");
    case ReadStatus::kTimeout:
      throw DeadlineExceeded("frame not complete within " + seconds_text(timeout_s) + " s (" +
                             std::to_string(got) + " of " + std::to_string(n) + " bytes)");
  }
  return payload;
}

// ---------------------------------------------------------------------------------------------
// FrameListener

FrameListener FrameListener::bind(const Address& address, bool allow_non_loopback) {
  if (!allow_non_loopback && !is_loopback(address)) {
    throw std::invalid_argument("refusing to listen on " + address.text() +
                                ": not a loopback address, and the protocol has no "
                                "authentication or encryption (--allow-remote allows it)");
  }
  const SocketAddress sa = to_sockaddr(address);
  const bool tcp = address.kind == Address::Kind::kTcp;
  const int fd = ::socket(sa.family, SOCK_STREAM | SOCK_CLOEXEC | SOCK_NONBLOCK, 0);
  if (fd < 0) throw ConnectionError("socket() failed: " + errno_text(errno));
  FrameListener listener;
  listener.fd_ = fd;
  listener.address_ = address;
  tune_socket(fd, tcp);
  if (tcp) {
    int one = 1;
    ::setsockopt(fd, SOL_SOCKET, SO_REUSEADDR, &one, sizeof(one));
  } else {
    struct stat st {};
    if (::lstat(address.path.c_str(), &st) == 0) {
      if (!S_ISSOCK(st.st_mode)) {
        ::close(std::exchange(listener.fd_, -1));
        throw ConnectionError("cannot listen on " + address.text() +
                              ": the path exists and is not a socket");
      }
      ::unlink(address.path.c_str());  // a stale socket of an earlier server
    }
  }
  if (::bind(fd, sa.get(), sa.length) < 0) {
    const int err = errno;
    ::close(std::exchange(listener.fd_, -1));
    throw ConnectionError("cannot listen on " + address.text() +
                          ": bind failed: " + errno_text(err));
  }
  if (::listen(fd, 64) < 0) {
    const int err = errno;
    ::close(std::exchange(listener.fd_, -1));
    if (!tcp) ::unlink(address.path.c_str());
    throw ConnectionError("cannot listen on " + address.text() + ": " + errno_text(err));
  }
  if (tcp && address.port == 0) {
    sockaddr_storage bound{};
    socklen_t len = sizeof(bound);
    if (::getsockname(fd, reinterpret_cast<sockaddr*>(&bound), &len) == 0) {
      if (bound.ss_family == AF_INET) {
        listener.address_.port = ntohs(reinterpret_cast<sockaddr_in*>(&bound)->sin_port);
      } else if (bound.ss_family == AF_INET6) {
        listener.address_.port = ntohs(reinterpret_cast<sockaddr_in6*>(&bound)->sin6_port);
      }
    }
  }
  return listener;
}

FrameListener::FrameListener(FrameListener&& other) noexcept
    : fd_(std::exchange(other.fd_, -1)), address_(std::move(other.address_)) {}

namespace {

void close_listener(int& fd, const Address& address) {
  if (fd < 0) return;
  if (address.kind == Address::Kind::kUnix) {
    struct stat file {};
    if (::lstat(address.path.c_str(), &file) == 0 && S_ISSOCK(file.st_mode)) {
      ::unlink(address.path.c_str());
    }
  }
  ::close(fd);
  fd = -1;
}

}  // namespace

FrameListener& FrameListener::operator=(FrameListener&& other) noexcept {
  if (this != &other) {
    close_listener(fd_, address_);
    fd_ = std::exchange(other.fd_, -1);
    address_ = std::move(other.address_);
  }
  return *this;
}

FrameListener::~FrameListener() {
  close_listener(fd_, address_);
}

FrameSocket FrameListener::accept(double timeout_s) {
  if (fd_ < 0) throw ConnectionError("accept on a closed listener");
  const Deadline deadline(timeout_s);
  for (;;) {
    const int fd = ::accept4(fd_, nullptr, nullptr, SOCK_CLOEXEC | SOCK_NONBLOCK);
    if (fd >= 0) {
      tune_socket(fd, address_.kind == Address::Kind::kTcp);
      return FrameSocket(fd);
    }
    if (errno == EINTR || errno == ECONNABORTED) continue;
    if (errno == EAGAIN || errno == EWOULDBLOCK) {
      if (!wait_for(fd_, POLLIN, deadline)) {
        throw DeadlineExceeded("no connection to " + address_.text() + " within " +
                               seconds_text(timeout_s) + " s");
      }
      continue;
    }
    throw ConnectionError("accept on " + address_.text() + " failed: " + errno_text(errno));
  }
}

}  // namespace s2sim::policy::remote
