// The byte stream both binary codecs (scene_codec.cpp, episode_codec.cpp) are built from:
// little-endian varints and raw doubles, and channels of doubles stored as deltas on a grid.
// Private to the scenarios library.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace s2sim::scenarios {

class GridWriter {
 public:
  void byte(std::uint8_t b) { out_.push_back(static_cast<char>(b)); }
  void varint(std::uint64_t v);
  void signed_varint(std::int64_t v);
  void raw_double(double v);
  void string(std::string_view s);
  void strings(const std::vector<std::string>& list);
  // One bit per flag, least significant first, padded to whole bytes with zeros.
  template <typename Flags>
  void bits(const Flags& flags) {
    for (std::size_t b = 0; b < (flags.size() + 7) / 8; ++b) {
      std::uint8_t v = 0;
      for (std::size_t k = 0; k < 8 && 8 * b + k < flags.size(); ++k) {
        if (flags[8 * b + k]) v = static_cast<std::uint8_t>(v | (1u << k));
      }
      byte(v);
    }
  }
  std::string take() { return std::move(out_); }

 private:
  std::string out_;
};

// A channel of doubles on a grid of 1/scale: a value v with llround(v*scale)/scale == v
// (bitwise) is written as the varint (zigzag(q - previous q) << 1); anything else as the varint 1
// followed by its 8 raw bytes, so every double round-trips bit-exactly.
class ChannelWriter {
 public:
  ChannelWriter(GridWriter& w, double scale) : w_(w), scale_(scale) {}
  void put(double v);

 private:
  GridWriter& w_;
  double scale_;
  std::int64_t previous_ = 0;
};

// How a reader's errors name the data, e.g. {"scene data", "bad channel token"}: each format
// keeps the messages it always had.
struct GridWording {
  const char* data = "";
  const char* bad_channel = "";
};

class GridReader {
 public:
  GridReader(std::string_view bytes, const std::string& context, GridWording wording)
      : in_(bytes), context_(context), wording_(wording) {}
  // "<context>: corrupt <data>: <what> (at byte N)".
  [[noreturn]] void fail(const std::string& what) const;
  std::uint8_t byte() {
    if (pos_ >= in_.size()) fail("unexpected end");
    return static_cast<std::uint8_t>(in_[pos_++]);
  }
  std::uint64_t varint();
  std::int64_t signed_varint();
  double raw_double();
  // The next n bytes; the caller has checked n <= bytes_left().
  std::string chars(std::size_t n);
  std::size_t bytes_left() const { return in_.size() - pos_; }
  bool at_end() const { return pos_ == in_.size(); }
  const GridWording& wording() const { return wording_; }

 private:
  std::string_view in_;
  const std::string& context_;
  GridWording wording_;
  std::size_t pos_ = 0;
};

class ChannelReader {
 public:
  ChannelReader(GridReader& r, double scale) : r_(r), scale_(scale) {}
  double get();

 private:
  GridReader& r_;
  double scale_;
  std::int64_t previous_ = 0;
};

}  // namespace s2sim::scenarios
