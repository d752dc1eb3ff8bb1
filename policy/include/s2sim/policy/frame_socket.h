#pragma once

// Length-prefixed frames over a stream socket (docs/protocol.md, "Transport and framing"):
// Unix-domain sockets and TCP, loopback only unless allowed explicitly.

#include <cstdint>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace s2sim::policy::remote {

// The peer closed the connection, the socket failed, or connecting failed.
class ConnectionError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A send, receive, connect or accept did not finish within its deadline.
class DeadlineExceeded : public ConnectionError {
 public:
  using ConnectionError::ConnectionError;
};

// "unix:/path" or "tcp:HOST:PORT" (HOST an IPv4 literal, "localhost" or "[v6]").
struct Address {
  enum class Kind { kUnix, kTcp };
  Kind kind = Kind::kUnix;
  std::string path;  // kUnix
  std::string host;  // kTcp, as written (without brackets)
  int port = 0;      // kTcp; 0 = any free port (listeners only)

  std::string text() const;  // back to "unix:..." / "tcp:host:port"
};

// Throws std::invalid_argument with a message naming the text for anything else (a Unix path
// longer than sun_path, a port outside 0..65535, a missing kind).
Address parse_address(std::string_view text);

// True for Unix sockets and TCP hosts 127.0.0.0/8, ::1 and "localhost".
bool is_loopback(const Address& address);

// A connected stream socket carrying frames. Move-only; closes on destruction.
class FrameSocket {
 public:
  FrameSocket() = default;
  explicit FrameSocket(int fd) : fd_(fd) {}
  FrameSocket(FrameSocket&& other) noexcept;
  FrameSocket& operator=(FrameSocket&& other) noexcept;
  FrameSocket(const FrameSocket&) = delete;
  FrameSocket& operator=(const FrameSocket&) = delete;
  ~FrameSocket();

  // Connects within timeout_s (retrying while the path does not exist or the connection is
  // refused, which is what a server that is still starting looks like).
  static FrameSocket connect(const Address& address, double timeout_s);

  // Sends one frame (4-byte big-endian length + payload) within timeout_s.
  void send_frame(std::span<const std::uint8_t> payload, double timeout_s);
  // Receives one frame within timeout_s. A length of 0 or above max_bytes throws ConnectionError
  // naming the length (the stream cannot be resynchronised).
  std::vector<std::uint8_t> receive_frame(std::size_t max_bytes, double timeout_s);

  bool is_open() const { return fd_ >= 0; }
  void close();
  int fd() const { return fd_; }

 private:
  int fd_ = -1;
};

// A listening socket. For Unix sockets the file is created (an existing socket file is replaced)
// and removed on destruction.
class FrameListener {
 public:
  // Throws std::invalid_argument for a non-loopback TCP address unless allow_non_loopback, and
  // ConnectionError when binding fails.
  static FrameListener bind(const Address& address, bool allow_non_loopback = false);
  FrameListener() = default;
  FrameListener(FrameListener&& other) noexcept;
  FrameListener& operator=(FrameListener&& other) noexcept;
  ~FrameListener();

  // Waits up to timeout_s (< 0: forever) for one connection.
  FrameSocket accept(double timeout_s = -1.0);
  // The bound address (with the actual port when 0 was asked for).
  const Address& address() const { return address_; }

 private:
  int fd_ = -1;
  Address address_;
};

}  // namespace s2sim::policy::remote
