// The .npz writer: NumPy's header bytes, a ZIP that inflates back to the arrays, same bytes twice.
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>
#include <zlib.h>

#include <s2sim/sensors/npz_file.h>

namespace s2sim::sensors {
namespace {

namespace fs = std::filesystem;

std::string read_bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::uint32_t u32(const std::string& b, std::size_t at) {
  std::uint32_t v = 0;
  for (int i = 3; i >= 0; --i) v = (v << 8) | static_cast<std::uint8_t>(b[at + i]);
  return v;
}
std::uint32_t u16(const std::string& b, std::size_t at) {
  return static_cast<std::uint8_t>(b[at]) | (static_cast<std::uint8_t>(b[at + 1]) << 8);
}

TEST(NpyHeader, IsNumpysFormat10HeaderPaddedTo128Bytes) {
  const std::size_t one[] = {3};
  const std::string h = npy_header("<f4", one);
  ASSERT_EQ(h.size(), 128u);
  EXPECT_EQ(h.substr(0, 8), std::string("\x93NUMPY\x01\x00", 8));
  EXPECT_EQ(u16(h, 8), 118u);
  const std::string dict = "{'descr': '<f4', 'fortran_order': False, 'shape': (3,), }";
  EXPECT_EQ(h.substr(10, dict.size() + 1), dict + " ");
  EXPECT_EQ(h.back(), '\n');
  const std::size_t three[] = {2, 30, 5};
  EXPECT_EQ(npy_header("<f4", three).substr(10, 64),
            "{'descr': '<f4', 'fortran_order': False, 'shape': (2, 30, 5), } ");
  EXPECT_EQ(npy_header("|u1", {}).substr(10, 56),
            "{'descr': '|u1', 'fortran_order': False, 'shape': (), } ");
}

TEST(WriteNpz, MembersInflateToHeaderAndDataAndTheBytesRepeat) {
  const fs::path dir = fs::path(::testing::TempDir()) / "npz_file_test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  NpyArray a{"values", "<f4", {2, 2}, {}};
  const float v[4] = {1.5f, -2.0f, 0.25f, 1e6f};
  a.bytes.resize(sizeof v);
  std::memcpy(a.bytes.data(), v, sizeof v);
  NpyArray b{"labels", "|u1", {5}, {0, 1, 1, 0, 1}};
  const NpyArray arrays[] = {a, b};
  write_npz(dir / "x.npz", arrays);
  write_npz(dir / "y.npz", arrays);
  std::string zip = read_bytes(dir / "x.npz");
  EXPECT_EQ(zip, read_bytes(dir / "y.npz"));
  EXPECT_FALSE(fs::exists(dir / ".x.npz.tmp"));

  // First member: local header, name, raw deflate of header + data.
  ASSERT_EQ(u32(zip, 0), 0x04034b50u);
  EXPECT_EQ(u16(zip, 8), 8u);  // deflate
  const std::uint32_t compressed = u32(zip, 18), size = u32(zip, 22);
  EXPECT_EQ(size, 128u + 16u);
  EXPECT_EQ(zip.substr(30, u16(zip, 26)), "values.npy");
  std::string plain(size, '\0');
  z_stream z{};
  ASSERT_EQ(inflateInit2(&z, -MAX_WBITS), Z_OK);
  z.next_in = reinterpret_cast<Bytef*>(zip.data() + 30 + 10);
  z.avail_in = compressed;
  z.next_out = reinterpret_cast<Bytef*>(plain.data());
  z.avail_out = size;
  EXPECT_EQ(inflate(&z, Z_FINISH), Z_STREAM_END);
  inflateEnd(&z);
  const std::size_t shape[] = {2, 2};
  EXPECT_EQ(plain.substr(0, 128), npy_header("<f4", shape));
  float back[4];
  std::memcpy(back, plain.data() + 128, sizeof back);
  EXPECT_EQ(back[1], -2.0f);
  EXPECT_EQ(back[3], 1e6f);
  EXPECT_EQ(u32(zip, 14), crc32(0, reinterpret_cast<const Bytef*>(plain.data()), size));

  // End of central directory: two entries.
  const std::size_t end = zip.size() - 22;
  ASSERT_EQ(u32(zip, end), 0x06054b50u);
  EXPECT_EQ(u16(zip, end + 10), 2u);
}

}  // namespace
}  // namespace s2sim::sensors
