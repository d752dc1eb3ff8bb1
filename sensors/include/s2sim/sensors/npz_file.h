#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

namespace s2sim::sensors {

// One array of a NumPy .npz archive: `bytes` in C order, little-endian, as `descr` says
// ("<f4", "|u1", "<U64", ...).
struct NpyArray {
  std::string name;  // the key np.load gives it (the member is "<name>.npy")
  std::string descr;
  std::vector<std::size_t> shape;
  std::vector<std::uint8_t> bytes;
};

// The .npy (format 1.0) header of an array: magic, version, the dict, padded with spaces to a
// multiple of 64 bytes, as NumPy writes it.
std::string npy_header(const std::string& descr, std::span<const std::size_t> shape);

// Writes the arrays as np.savez_compressed does: a ZIP archive of deflated .npy members (zlib,
// `level` 6 like Python's zipfile), in the given order, every timestamp 1980-01-01 so that the
// same arrays give the same bytes. Written to a hidden temporary beside `path` and renamed, so a
// reader sees either no file or the whole archive. Throws std::runtime_error naming the file.
void write_npz(const std::filesystem::path& path, std::span<const NpyArray> arrays, int level = 6);

}  // namespace s2sim::sensors
