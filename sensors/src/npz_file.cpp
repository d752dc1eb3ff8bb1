#include "s2sim/sensors/npz_file.h"

#include <fstream>
#include <limits>
#include <stdexcept>

#include <zlib.h>

namespace s2sim::sensors {
namespace {

// ZIP's MS-DOS date of 1980-01-01 00:00 (day 1, month 1, year 0 from 1980).
constexpr std::uint16_t kDosDate = (1u << 5) | 1u;
constexpr std::uint16_t kDosTime = 0;

void put16(std::string& out, std::uint32_t v) {
  out.push_back(static_cast<char>(v & 0xff));
  out.push_back(static_cast<char>((v >> 8) & 0xff));
}
void put32(std::string& out, std::uint32_t v) {
  put16(out, v & 0xffff);
  put16(out, v >> 16);
}

struct Member {
  std::string name;
  std::uint32_t crc = 0;
  std::uint32_t compressed_size = 0;
  std::uint32_t size = 0;
  std::uint32_t offset = 0;
};

std::uint32_t checked_u32(std::size_t v, const std::filesystem::path& path) {
  if (v > std::numeric_limits<std::uint32_t>::max()) {
    throw std::runtime_error(path.string() + ": archive member over 4 GiB (no ZIP64 here)");
  }
  return static_cast<std::uint32_t>(v);
}

// Raw deflate (no zlib header, as ZIP stores it) of the concatenation of `parts`.
std::string deflate_raw(std::span<const std::string_view> parts, int level,
                        const std::filesystem::path& path) {
  z_stream z{};
  if (deflateInit2(&z, level, Z_DEFLATED, -MAX_WBITS, 8, Z_DEFAULT_STRATEGY) != Z_OK) {
    throw std::runtime_error(path.string() + ": zlib deflateInit2 failed");
  }
  std::size_t total = 0;
  for (const std::string_view p : parts) total += p.size();
  std::string out(deflateBound(&z, static_cast<uLong>(total)) + 64, '\0');
  z.next_out = reinterpret_cast<Bytef*>(out.data());
  z.avail_out = static_cast<uInt>(out.size());
  int status = Z_OK;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(parts[i].data()));
    z.avail_in = static_cast<uInt>(parts[i].size());
    status = deflate(&z, i + 1 == parts.size() ? Z_FINISH : Z_NO_FLUSH);
    if (status == Z_STREAM_ERROR) break;
  }
  const std::size_t written = z.total_out;
  deflateEnd(&z);
  if (status != Z_STREAM_END) throw std::runtime_error(path.string() + ": zlib deflate failed");
  out.resize(written);
  return out;
}

void local_header(std::string& out, const Member& m) {
  put32(out, 0x04034b50);
  put16(out, 20);  // version needed: 2.0 (deflate)
  put16(out, 0);   // flags
  put16(out, 8);   // method: deflate
  put16(out, kDosTime);
  put16(out, kDosDate);
  put32(out, m.crc);
  put32(out, m.compressed_size);
  put32(out, m.size);
  put16(out, static_cast<std::uint32_t>(m.name.size()));
  put16(out, 0);  // extra field length
  out += m.name;
}

void central_entry(std::string& out, const Member& m) {
  put32(out, 0x02014b50);
  put16(out, 20);  // made by: MS-DOS attributes, spec 2.0
  put16(out, 20);
  put16(out, 0);
  put16(out, 8);
  put16(out, kDosTime);
  put16(out, kDosDate);
  put32(out, m.crc);
  put32(out, m.compressed_size);
  put32(out, m.size);
  put16(out, static_cast<std::uint32_t>(m.name.size()));
  put16(out, 0);  // extra
  put16(out, 0);  // comment
  put16(out, 0);  // disk
  put16(out, 0);  // internal attributes
  put32(out, 0);  // external attributes
  put32(out, m.offset);
  out += m.name;
}

}  // namespace

std::string npy_header(const std::string& descr, std::span<const std::size_t> shape) {
  std::string dims;
  for (const std::size_t d : shape) dims += std::to_string(d) + ", ";
  if (shape.size() > 1) dims.resize(dims.size() - 2);  // "(3,)" keeps its comma, "(3, 4)" not
  if (shape.size() == 1) dims.resize(dims.size() - 1);
  std::string dict =
      "{'descr': '" + descr + "', 'fortran_order': False, 'shape': (" + dims + "), }";
  // magic (6) + version (2) + length (2) + dict + padding + '\n' is a multiple of 64.
  const std::size_t unpadded = 10 + dict.size() + 1;
  dict.append((64 - unpadded % 64) % 64, ' ');
  dict.push_back('\n');
  std::string header("\x93NUMPY\x01\x00", 8);
  put16(header, static_cast<std::uint32_t>(dict.size()));
  return header + dict;
}

void write_npz(const std::filesystem::path& path, std::span<const NpyArray> arrays, int level) {
  std::string archive;
  std::vector<Member> members;
  for (const NpyArray& a : arrays) {
    const std::string header = npy_header(a.descr, a.shape);
    const std::string_view body(reinterpret_cast<const char*>(a.bytes.data()), a.bytes.size());
    Member m;
    m.name = a.name + ".npy";
    uLong crc = crc32(0L, Z_NULL, 0);
    crc =
        crc32(crc, reinterpret_cast<const Bytef*>(header.data()), static_cast<uInt>(header.size()));
    // crc32 takes uInt lengths: feed large bodies in pieces.
    for (std::size_t at = 0; at < body.size(); at += 1u << 30) {
      const std::size_t n = std::min<std::size_t>(body.size() - at, 1u << 30);
      crc = crc32(crc, reinterpret_cast<const Bytef*>(body.data() + at), static_cast<uInt>(n));
    }
    m.crc = static_cast<std::uint32_t>(crc);
    m.size = checked_u32(header.size() + body.size(), path);
    const std::string_view parts[] = {header, body};
    const std::string compressed = deflate_raw(parts, level, path);
    m.compressed_size = checked_u32(compressed.size(), path);
    m.offset = checked_u32(archive.size(), path);
    local_header(archive, m);
    archive += compressed;
    members.push_back(std::move(m));
  }
  const std::uint32_t directory_offset = checked_u32(archive.size(), path);
  for (const Member& m : members) central_entry(archive, m);
  const std::uint32_t directory_size = checked_u32(archive.size() - directory_offset, path);
  put32(archive, 0x06054b50);
  put16(archive, 0);
  put16(archive, 0);
  put16(archive, static_cast<std::uint32_t>(members.size()));
  put16(archive, static_cast<std::uint32_t>(members.size()));
  put32(archive, directory_size);
  put32(archive, directory_offset);
  put16(archive, 0);

  const std::filesystem::path tmp = path.parent_path() / ("." + path.filename().string() + ".tmp");
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out.write(archive.data(), static_cast<std::streamsize>(archive.size()));
    out.flush();
    if (!out) throw std::runtime_error(path.string() + ": cannot write");
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) throw std::runtime_error(path.string() + ": cannot write: " + ec.message());
}

}  // namespace s2sim::sensors
