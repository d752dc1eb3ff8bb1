#include <chrono>
#include <cstring>
#include <fstream>
#include <future>
#include <string>
#include <thread>
#include <vector>

#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/un.h>
#include <unistd.h>

#include <s2sim/policy/frame_socket.h>

namespace s2sim::policy::remote {
namespace {

using Bytes = std::vector<std::uint8_t>;
using Clock = std::chrono::steady_clock;

std::string socket_path(const std::string& name) {
  return "/tmp/s2sim_wire_" + std::to_string(::getpid()) + "_" + name + ".sock";
}

double seconds_since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

Bytes pattern(std::size_t n) {
  Bytes v(n);
  std::uint32_t x = 12345;
  for (auto& b : v) {
    x = x * 1664525u + 1013904223u;
    b = static_cast<std::uint8_t>(x >> 24);
  }
  return v;
}

// Writes raw bytes to a socket (to break the framing on purpose).
void write_raw(int fd, const std::vector<std::uint8_t>& bytes) {
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t r = ::send(fd, bytes.data() + done, bytes.size() - done, MSG_NOSIGNAL);
    ASSERT_GT(r, 0) << std::strerror(errno);
    done += static_cast<std::size_t>(r);
  }
}

template <typename E, typename Fn>
std::string error_of(Fn&& fn) {
  try {
    fn();
  } catch (const E& e) {
    return e.what();
  }
  ADD_FAILURE() << "no exception of the expected type";
  return "";
}

// A listener and a connected pair of sockets.
struct Pair {
  FrameListener listener;
  FrameSocket client;
  FrameSocket server;
};

Pair connected_pair(const std::string& address) {
  Pair p;
  p.listener = FrameListener::bind(parse_address(address));
  auto accepted = std::async(std::launch::async, [&] { return p.listener.accept(5.0); });
  p.client = FrameSocket::connect(p.listener.address(), 5.0);
  p.server = accepted.get();
  return p;
}

// ---------------------------------------------------------------------------------------------
// Addresses

TEST(FrameSocket, ParsesAddresses) {
  const Address u = parse_address("unix:/tmp/policy.sock");
  EXPECT_EQ(u.kind, Address::Kind::kUnix);
  EXPECT_EQ(u.path, "/tmp/policy.sock");
  EXPECT_EQ(u.text(), "unix:/tmp/policy.sock");
  EXPECT_TRUE(is_loopback(u));

  const Address t = parse_address("tcp:127.0.0.1:5555");
  EXPECT_EQ(t.kind, Address::Kind::kTcp);
  EXPECT_EQ(t.host, "127.0.0.1");
  EXPECT_EQ(t.port, 5555);
  EXPECT_EQ(t.text(), "tcp:127.0.0.1:5555");
  EXPECT_TRUE(is_loopback(t));

  const Address v6 = parse_address("tcp:[::1]:0");
  EXPECT_EQ(v6.host, "::1");
  EXPECT_EQ(v6.port, 0);
  EXPECT_EQ(v6.text(), "tcp:[::1]:0");
  EXPECT_TRUE(is_loopback(v6));

  EXPECT_TRUE(is_loopback(parse_address("tcp:localhost:80")));
  EXPECT_TRUE(is_loopback(parse_address("tcp:127.8.9.10:80")));
  EXPECT_FALSE(is_loopback(parse_address("tcp:0.0.0.0:80")));
  EXPECT_FALSE(is_loopback(parse_address("tcp:192.168.1.5:80")));
  EXPECT_FALSE(is_loopback(parse_address("tcp:[::]:80")));
  EXPECT_FALSE(is_loopback(parse_address("tcp:[2001:db8::1]:80")));
  EXPECT_EQ(parse_address("tcp:[2001:db8::1]:80").text(), "tcp:[2001:db8::1]:80");
}

TEST(FrameSocket, RefusesBadAddresses) {
  const auto message = [](const std::string& text) {
    return error_of<std::invalid_argument>([&] { parse_address(text); });
  };
  EXPECT_EQ(message("/tmp/x.sock"),
            "bad address '/tmp/x.sock': no 'unix:' or 'tcp:' prefix (expected unix:/path or "
            "tcp:HOST:PORT)");
  EXPECT_NE(message("unix:").find("empty socket path"), std::string::npos);
  EXPECT_NE(message("unix:/" + std::string(200, 'a')).find("longer than 107 bytes"),
            std::string::npos);
  EXPECT_NE(message("tcp:127.0.0.1:65536").find("'tcp:127.0.0.1:65536'"), std::string::npos);
  EXPECT_NE(message("tcp:127.0.0.1:65536").find("the port must be a number 0..65535"),
            std::string::npos);
  EXPECT_NE(message("tcp:127.0.0.1").find("missing ':PORT'"), std::string::npos);
  EXPECT_NE(message("tcp:127.0.0.1:-1").find("the port"), std::string::npos);
  EXPECT_NE(message("tcp:example.com:80").find("IPv4 address"), std::string::npos);
  EXPECT_NE(message("tcp:[::1:80").find("missing ']'"), std::string::npos);
  EXPECT_NE(message("tcp:[nope]:80").find("not an IPv6 address"), std::string::npos);
}

// ---------------------------------------------------------------------------------------------
// Frames

void round_trip_10mb(const std::string& address) {
  Pair p = connected_pair(address);
  const Bytes big = pattern(10u << 20);
  // The server echoes every frame until the client closes.
  std::thread echo([&] {
    try {
      for (;;) p.server.send_frame(p.server.receive_frame(64u << 20, 10.0), 10.0);
    } catch (const ConnectionError&) {
    }
  });
  p.client.send_frame(big, 10.0);
  const Bytes back = p.client.receive_frame(64u << 20, 10.0);
  EXPECT_TRUE(back == big);
  const Bytes small = {0x80};
  p.client.send_frame(small, 10.0);
  EXPECT_EQ(p.client.receive_frame(16, 10.0), small);
  p.client.close();
  echo.join();
}

TEST(FrameSocket, UnixRoundTripOf10MegabyteFrame) {
  round_trip_10mb("unix:" + socket_path("rt"));
}

TEST(FrameSocket, TcpLoopbackRoundTripOf10MegabyteFrame) {
  round_trip_10mb("tcp:127.0.0.1:0");
}

TEST(FrameSocket, FramingIsABigEndianLengthThenThePayload) {
  Pair p = connected_pair("unix:" + socket_path("framing"));
  const Bytes payload = {0x81, 0xa1, 'a', 0x01};
  p.client.send_frame(payload, 1.0);
  std::uint8_t raw[8] = {};
  std::size_t got = 0;
  while (got < 8) {
    const ssize_t r = ::recv(p.server.fd(), raw + got, 8 - got, 0);
    ASSERT_GT(r, 0);
    got += static_cast<std::size_t>(r);
  }
  EXPECT_EQ(Bytes(raw, raw + 8), (Bytes{0, 0, 0, 4, 0x81, 0xa1, 'a', 0x01}));
  // And the other way round: two frames written in one go are read as two.
  write_raw(p.server.fd(), {0, 0, 0, 1, 0x42, 0, 0, 0, 2, 0x43, 0x44});
  EXPECT_EQ(p.client.receive_frame(16, 1.0), (Bytes{0x42}));
  EXPECT_EQ(p.client.receive_frame(16, 1.0), (Bytes{0x43, 0x44}));
}

TEST(FrameSocket, ReceiveDeadlineWhenThePeerIsSilent) {
  Pair p = connected_pair("unix:" + socket_path("silent"));
  const auto start = Clock::now();
  const std::string e = error_of<DeadlineExceeded>([&] { p.client.receive_frame(1024, 0.3); });
  const double elapsed = seconds_since(start);
  EXPECT_EQ(e, "no frame within 0.3 s");
  EXPECT_GE(elapsed, 0.29);
  EXPECT_LT(elapsed, 1.0);
  // A frame that starts but does not finish in time.
  write_raw(p.server.fd(), {0, 0, 0, 10, 1, 2, 3});
  EXPECT_EQ(error_of<DeadlineExceeded>([&] { p.client.receive_frame(1024, 0.2); }),
            "frame not complete within 0.2 s (3 of 10 bytes)");
}

TEST(FrameSocket, OversizedLengthIsRefusedBeforeAllocating) {
  Pair p = connected_pair("unix:" + socket_path("oversized"));
  write_raw(p.server.fd(), {0xff, 0xff, 0xff, 0xff, 0x00});
  // 4 GiB would not be allocated before the check: the error is immediate and no bad_alloc.
  const auto start = Clock::now();
  EXPECT_EQ(error_of<ConnectionError>([&] { p.client.receive_frame(64u << 20, 5.0); }),
            "received a frame of 4294967295 bytes, more than the 67108864 bytes allowed");
  EXPECT_LT(seconds_since(start), 0.5);
}

TEST(FrameSocket, ZeroLengthIsAnError) {
  Pair p = connected_pair("unix:" + socket_path("zero"));
  write_raw(p.server.fd(), {0, 0, 0, 0});
  EXPECT_EQ(error_of<ConnectionError>([&] { p.client.receive_frame(1024, 5.0); }),
            "received a frame of length 0 (a frame holds at least 1 byte)");
  EXPECT_THROW(p.client.send_frame({}, 1.0), std::invalid_argument);
}

TEST(FrameSocket, PeerClosingMidFrameIsAConnectionError) {
  Pair p = connected_pair("unix:" + socket_path("midframe"));
  Bytes partial = {0, 0, 0, 100};
  partial.resize(4 + 40, 0x11);
  write_raw(p.server.fd(), partial);
  p.server.close();
  const std::string e = error_of<ConnectionError>([&] { p.client.receive_frame(1024, 5.0); });
  EXPECT_EQ(e, "connection closed after 40 of 100 bytes");
}

TEST(FrameSocket, PeerClosingMidLengthOrBetweenFrames) {
  {
    Pair p = connected_pair("unix:" + socket_path("midlength"));
    write_raw(p.server.fd(), {0, 0});
    p.server.close();
    EXPECT_EQ(error_of<ConnectionError>([&] { p.client.receive_frame(1024, 5.0); }),
              "connection closed after 2 of 4 bytes of a frame's length");
  }
  {
    Pair p = connected_pair("tcp:127.0.0.1:0");
    p.server.close();
    const std::string e = error_of<ConnectionError>([&] { p.client.receive_frame(1024, 5.0); });
    EXPECT_EQ(e, "connection closed by the peer");
  }
}

TEST(FrameSocket, SendingToADeadPeerIsAConnectionErrorNotSigpipe) {
  for (const char* address : {"unix", "tcp"}) {
    Pair p = connected_pair(std::string(address) == "unix" ? "unix:" + socket_path("deadpeer")
                                                           : std::string("tcp:127.0.0.1:0"));
    p.server.close();
    const Bytes frame = pattern(1u << 20);
    // The first send may still land in the socket buffer; one of the next ones fails.
    const std::string e = error_of<ConnectionError>([&] {
      for (int i = 0; i < 100; ++i) p.client.send_frame(frame, 5.0);
    });
    EXPECT_NE(e.find("connection closed by the peer"), std::string::npos) << address << ": " << e;
  }
}

TEST(FrameSocket, SendDeadlineWhenThePeerDoesNotRead) {
  Pair p = connected_pair("unix:" + socket_path("noread"));
  const Bytes big = pattern(64u << 20);
  const auto start = Clock::now();
  const std::string e = error_of<DeadlineExceeded>([&] { p.client.send_frame(big, 0.3); });
  EXPECT_NE(e.find("sending a frame: "), std::string::npos) << e;
  EXPECT_NE(e.find(" of 67108868 bytes sent within 0.3 s"), std::string::npos) << e;
  EXPECT_GE(seconds_since(start), 0.29);
  EXPECT_LT(seconds_since(start), 2.0);
}

TEST(FrameSocket, ClosedSocketsRefuseToWork) {
  FrameSocket s;
  EXPECT_FALSE(s.is_open());
  const Bytes one = {1};
  EXPECT_EQ(error_of<ConnectionError>([&] { s.send_frame(one, 1.0); }),
            "send on a closed connection");
  EXPECT_EQ(error_of<ConnectionError>([&] { s.receive_frame(10, 1.0); }),
            "receive on a closed connection");
}

TEST(FrameSocket, EveryDescriptorIsCloseOnExec) {
  Pair p = connected_pair("unix:" + socket_path("cloexec"));
  EXPECT_TRUE(::fcntl(p.client.fd(), F_GETFD) & FD_CLOEXEC);
  EXPECT_TRUE(::fcntl(p.server.fd(), F_GETFD) & FD_CLOEXEC);
  Pair t = connected_pair("tcp:127.0.0.1:0");
  EXPECT_TRUE(::fcntl(t.client.fd(), F_GETFD) & FD_CLOEXEC);
  EXPECT_TRUE(::fcntl(t.server.fd(), F_GETFD) & FD_CLOEXEC);
}

TEST(FrameSocket, MovingTransfersTheDescriptor) {
  Pair p = connected_pair("unix:" + socket_path("move"));
  const int fd = p.client.fd();
  FrameSocket moved(std::move(p.client));
  EXPECT_EQ(moved.fd(), fd);
  EXPECT_FALSE(p.client.is_open());
  FrameSocket assigned;
  assigned = std::move(moved);
  EXPECT_EQ(assigned.fd(), fd);
  const Bytes one = {7};
  assigned.send_frame(one, 1.0);
  EXPECT_EQ(p.server.receive_frame(10, 1.0), one);
}

// ---------------------------------------------------------------------------------------------
// Listening and connecting

TEST(FrameSocket, NonLoopbackBindNeedsTheFlag) {
  const Address any = parse_address("tcp:0.0.0.0:0");
  const std::string e = error_of<std::invalid_argument>([&] { FrameListener::bind(any); });
  EXPECT_EQ(e,
            "refusing to listen on tcp:0.0.0.0:0: not a loopback address, and the protocol has no "
            "authentication or encryption (--allow-remote allows it)");
  FrameListener open = FrameListener::bind(any, true);
  EXPECT_GT(open.address().port, 0);
  EXPECT_EQ(open.address().host, "0.0.0.0");
  // Reachable over loopback, too.
  auto accepted = std::async(std::launch::async, [&] { return open.accept(5.0); });
  FrameSocket c = FrameSocket::connect(
      parse_address("tcp:127.0.0.1:" + std::to_string(open.address().port)), 5.0);
  FrameSocket s = accepted.get();
  const Bytes hi = {'h', 'i'};
  c.send_frame(hi, 1.0);
  EXPECT_EQ(s.receive_frame(10, 1.0), hi);
}

TEST(FrameSocket, TcpPortZeroReportsTheActualPort) {
  FrameListener a = FrameListener::bind(parse_address("tcp:127.0.0.1:0"));
  FrameListener b = FrameListener::bind(parse_address("tcp:localhost:0"));
  EXPECT_GT(a.address().port, 0);
  EXPECT_GT(b.address().port, 0);
  EXPECT_NE(a.address().port, b.address().port);
  EXPECT_EQ(a.address().text(), "tcp:127.0.0.1:" + std::to_string(a.address().port));
  // A port in use cannot be bound twice.
  const std::string e = error_of<ConnectionError>([&] { FrameListener::bind(a.address()); });
  EXPECT_NE(e.find("cannot listen on " + a.address().text() + ": bind failed"), std::string::npos)
      << e;
}

TEST(FrameSocket, ConnectToAMissingUnixPathTimesOut) {
  const Address missing = parse_address("unix:" + socket_path("missing"));
  const auto start = Clock::now();
  const std::string e = error_of<DeadlineExceeded>([&] { FrameSocket::connect(missing, 0.3); });
  EXPECT_EQ(
      e, "connect to " + missing.text() + ": no server within 0.3 s (No such file or directory)");
  EXPECT_GE(seconds_since(start), 0.29);
  EXPECT_LT(seconds_since(start), 1.5);
}

TEST(FrameSocket, ConnectRefusedOnTcpTimesOut) {
  int port = 0;
  {
    FrameListener l = FrameListener::bind(parse_address("tcp:127.0.0.1:0"));
    port = l.address().port;
  }
  const Address closed = parse_address("tcp:127.0.0.1:" + std::to_string(port));
  const std::string e = error_of<DeadlineExceeded>([&] { FrameSocket::connect(closed, 0.2); });
  EXPECT_EQ(e, "connect to " + closed.text() + ": no server within 0.2 s (Connection refused)");
}

TEST(FrameSocket, ConnectWaitsForAServerThatIsStillStarting) {
  const Address address = parse_address("unix:" + socket_path("late"));
  std::thread server([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    FrameListener l = FrameListener::bind(address);
    FrameSocket s = l.accept(5.0);
    s.send_frame(Bytes{9}, 1.0);
    s.receive_frame(10, 5.0);  // until the client closes
  });
  const auto start = Clock::now();
  FrameSocket c = FrameSocket::connect(address, 5.0);
  EXPECT_GE(seconds_since(start), 0.25);
  EXPECT_EQ(c.receive_frame(10, 5.0), Bytes{9});
  c.send_frame(Bytes{1}, 1.0);
  server.join();
}

TEST(FrameSocket, AcceptDeadline) {
  FrameListener l = FrameListener::bind(parse_address("unix:" + socket_path("accept")));
  const auto start = Clock::now();
  const std::string e = error_of<DeadlineExceeded>([&] { l.accept(0.2); });
  EXPECT_EQ(e, "no connection to " + l.address().text() + " within 0.2 s");
  EXPECT_GE(seconds_since(start), 0.19);
}

TEST(FrameSocket, StaleUnixSocketFileIsReplacedAndRemovedAtTheEnd) {
  const std::string path = socket_path("stale");
  // What a crashed server leaves behind: a socket file nobody listens on.
  {
    const int fd = ::socket(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0);
    sockaddr_un sa{};
    sa.sun_family = AF_UNIX;
    std::strncpy(sa.sun_path, path.c_str(), sizeof(sa.sun_path) - 1);
    ASSERT_EQ(::bind(fd, reinterpret_cast<sockaddr*>(&sa), sizeof(sa)), 0) << std::strerror(errno);
    ::close(fd);
  }
  struct stat st {};
  ASSERT_EQ(::lstat(path.c_str(), &st), 0);
  EXPECT_EQ(
      error_of<DeadlineExceeded>([&] { FrameSocket::connect(parse_address("unix:" + path), 0.1); }),
      "connect to unix:" + path + ": no server within 0.1 s (Connection refused)");
  {
    FrameListener l = FrameListener::bind(parse_address("unix:" + path));
    auto accepted = std::async(std::launch::async, [&] { return l.accept(5.0); });
    FrameSocket c = FrameSocket::connect(l.address(), 5.0);
    FrameSocket s = accepted.get();
    c.send_frame(Bytes{3}, 1.0);
    EXPECT_EQ(s.receive_frame(10, 1.0), Bytes{3});
    // Moving the listener keeps the file; only the last owner removes it.
    FrameListener moved(std::move(l));
    EXPECT_EQ(::lstat(path.c_str(), &st), 0);
  }
  EXPECT_NE(::lstat(path.c_str(), &st), 0);
  EXPECT_EQ(errno, ENOENT);
}

TEST(FrameSocket, RefusesToReplaceAFileThatIsNotASocket) {
  const std::string path = socket_path("regular");
  { std::ofstream(path) << "keep me"; }
  const std::string e =
      error_of<ConnectionError>([&] { FrameListener::bind(parse_address("unix:" + path)); });
  EXPECT_EQ(e, "cannot listen on unix:" + path + ": the path exists and is not a socket");
  std::ifstream in(path);
  std::string content;
  std::getline(in, content);
  EXPECT_EQ(content, "keep me");
  ::unlink(path.c_str());
}

}  // namespace
}  // namespace s2sim::policy::remote
