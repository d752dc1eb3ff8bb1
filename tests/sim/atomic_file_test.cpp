// write_file_atomically on what is not a plain file: devices, links, FIFOs, sockets and the
// shell's descriptor names are written through, never replaced; an output that is an input is
// refused before anything is written.

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>

#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <sys/un.h>
#include <unistd.h>

#include <s2sim/sim/atomic_file.h>
#include <s2sim/sim/input_error.h>

namespace {

namespace fs = std::filesystem;
using s2sim::sim::refuse_output_over_input;
using s2sim::sim::write_file_atomically;

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

class AtomicFile : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("s2sim-atomic-" + std::string(info->name()) + "-" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(AtomicFile, ARegularFileIsReplacedAndKeepsItsPermissions) {
  const fs::path f = dir_ / "out.json";
  std::ofstream(f) << "old contents, longer than the new";
  ASSERT_EQ(::chmod(f.c_str(), 0600), 0);
  write_file_atomically(f.string(), "new\n");
  EXPECT_EQ(read_text(f), "new\n");
  struct stat st {};
  ASSERT_EQ(::stat(f.c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 07777, 0600u);
  // No temporary file is left beside it.
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_), fs::directory_iterator()), 1);
}

TEST_F(AtomicFile, DevNullStaysACharacterDevice) {
  write_file_atomically("/dev/null", "discarded\n");
  struct stat st {};
  ASSERT_EQ(::lstat("/dev/null", &st), 0);
  EXPECT_TRUE(S_ISCHR(st.st_mode));
  EXPECT_EQ(st.st_rdev, makedev(1, 3));
}

TEST_F(AtomicFile, DevFullReportsTheWriteError) {
  try {
    write_file_atomically("/dev/full", "x");
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), "/dev/full: write failed: No space left on device");
  }
}

TEST_F(AtomicFile, ASymlinkStaysALinkAndItsTargetGetsTheContent) {
  fs::create_directories(dir_ / "real");
  std::ofstream(dir_ / "real" / "target.json") << "old";
  // Relative links, one to another: each is resolved from its own folder.
  fs::create_symlink("real/target.json", dir_ / "first");
  fs::create_symlink("first", dir_ / "second");
  write_file_atomically((dir_ / "second").string(), "through two links\n");
  EXPECT_TRUE(fs::is_symlink(dir_ / "second"));
  EXPECT_TRUE(fs::is_symlink(dir_ / "first"));
  EXPECT_EQ(fs::read_symlink(dir_ / "second"), "first");
  EXPECT_EQ(read_text(dir_ / "real" / "target.json"), "through two links\n");
}

TEST_F(AtomicFile, ADanglingSymlinkCreatesItsTarget) {
  fs::create_symlink("missing.json", dir_ / "link");
  write_file_atomically((dir_ / "link").string(), "created\n");
  EXPECT_TRUE(fs::is_symlink(dir_ / "link"));
  EXPECT_EQ(read_text(dir_ / "missing.json"), "created\n");
}

TEST_F(AtomicFile, ALinkLoopIsAnErrorNamingThePath) {
  fs::create_symlink("loop", dir_ / "loop");
  const std::string path = (dir_ / "loop").string();
  try {
    write_file_atomically(path, "x");
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()),
              path + ": cannot resolve the symbolic link: Too many levels of symbolic links");
  }
  EXPECT_TRUE(fs::is_symlink(dir_ / "loop"));
}

TEST_F(AtomicFile, AFifoReadByAThreadReceivesTheContent) {
  const fs::path fifo = dir_ / "pipe";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  std::string received;
  std::thread reader([&] { received = read_text(fifo); });
  const std::string text(100000, 'p');  // more than a pipe buffer: the writer must wait
  write_file_atomically(fifo.string(), text);
  reader.join();
  EXPECT_EQ(received.size(), text.size());
  EXPECT_EQ(received, text);
  EXPECT_EQ(fs::status(fifo).type(), fs::file_type::fifo);
}

TEST_F(AtomicFile, AUnixSocketIsConnectedToAndWritten) {
  const fs::path socket_path = dir_ / "sock";
  const int listener = ::socket(AF_UNIX, SOCK_STREAM, 0);
  ASSERT_GE(listener, 0);
  sockaddr_un address{};
  address.sun_family = AF_UNIX;
  std::snprintf(address.sun_path, sizeof address.sun_path, "%s", socket_path.c_str());
  ASSERT_EQ(::bind(listener, reinterpret_cast<sockaddr*>(&address), sizeof address), 0);
  ASSERT_EQ(::listen(listener, 1), 0);
  std::string received;
  std::thread server([&] {
    const int c = ::accept(listener, nullptr, nullptr);
    char buffer[256];
    for (ssize_t n; (n = ::read(c, buffer, sizeof buffer)) > 0;) received.append(buffer, n);
    ::close(c);
  });
  write_file_atomically(socket_path.string(), "over the socket\n");
  server.join();
  ::close(listener);
  EXPECT_EQ(received, "over the socket\n");
  EXPECT_EQ(fs::status(socket_path).type(), fs::file_type::socket);
}

TEST_F(AtomicFile, DevFdNamesWriteToTheOpenDescriptor) {
  // As `>> log`: the descriptor's file offset is kept, so what was there stays.
  const fs::path log = dir_ / "log.txt";
  std::ofstream(log) << "first line\n";
  const int fd = ::open(log.c_str(), O_WRONLY | O_APPEND);
  ASSERT_GE(fd, 0);
  write_file_atomically("/dev/fd/" + std::to_string(fd), "second line\n");
  ::close(fd);
  EXPECT_EQ(read_text(log), "first line\nsecond line\n");
}

TEST_F(AtomicFile, AnOutputThatIsTheInputIsRefusedNamingBoth) {
  const fs::path input = dir_ / "case.json";
  std::ofstream(input) << "{}";
  fs::create_symlink("case.json", dir_ / "alias.json");
  const std::string out = (dir_ / "alias.json").string();
  try {
    refuse_output_over_input("--output", out, "--input", input.string());
    FAIL() << "not refused";
  } catch (const s2sim::InputError& e) {
    EXPECT_EQ(std::string(e.what()), "--output " + out + ": is the same file as --input " +
                                         input.string() + " (writing it would destroy the input)");
  }
  EXPECT_EQ(read_text(input), "{}");
  // Another file, a missing output and a device are no conflict.
  std::ofstream(dir_ / "other.json") << "{}";
  EXPECT_NO_THROW(
      refuse_output_over_input("-o", (dir_ / "other.json").string(), "-i", input.string()));
  EXPECT_NO_THROW(
      refuse_output_over_input("-o", (dir_ / "new.json").string(), "-i", input.string()));
  EXPECT_NO_THROW(refuse_output_over_input("-o", "/dev/null", "-i", "/dev/null"));
}

}  // namespace
