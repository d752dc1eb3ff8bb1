#include "grid_stream.h"

#include <bit>
#include <cmath>

#include <s2sim/sim/input_error.h>

namespace s2sim::scenarios {

void GridWriter::varint(std::uint64_t v) {
  while (v >= 0x80) {
    byte(static_cast<std::uint8_t>(v | 0x80));
    v >>= 7;
  }
  byte(static_cast<std::uint8_t>(v));
}

void GridWriter::signed_varint(std::int64_t v) {
  varint((static_cast<std::uint64_t>(v) << 1) ^ static_cast<std::uint64_t>(v >> 63));
}

void GridWriter::raw_double(double v) {
  const auto bits = std::bit_cast<std::uint64_t>(v);
  for (int i = 0; i < 8; ++i) byte(static_cast<std::uint8_t>(bits >> (8 * i)));
}

void GridWriter::string(std::string_view s) {
  varint(s.size());
  out_.append(s);
}

void GridWriter::strings(const std::vector<std::string>& list) {
  varint(list.size());
  for (const auto& s : list) string(s);
}

void ChannelWriter::put(double v) {
  const double scaled = v * scale_;
  if (std::isfinite(scaled) && std::fabs(scaled) < 4.0e15) {
    const std::int64_t q = std::llround(scaled);
    const double back = static_cast<double>(q) / scale_;
    if (std::bit_cast<std::uint64_t>(back) == std::bit_cast<std::uint64_t>(v)) {
      const std::int64_t delta = q - previous_;
      const std::uint64_t zz =
          (static_cast<std::uint64_t>(delta) << 1) ^ static_cast<std::uint64_t>(delta >> 63);
      w_.varint(zz << 1);
      previous_ = q;
      return;
    }
  }
  w_.varint(1);
  w_.raw_double(v);
}

void GridReader::fail(const std::string& what) const {
  throw InputError(context_ + ": corrupt " + wording_.data + ": " + what + " (at byte " +
                   std::to_string(pos_) + ")");
}

std::uint64_t GridReader::varint() {
  std::uint64_t v = 0;
  for (int shift = 0; shift < 64; shift += 7) {
    const std::uint8_t b = byte();
    v |= static_cast<std::uint64_t>(b & 0x7f) << shift;
    if ((b & 0x80) == 0) return v;
  }
  fail("varint too long");
}

std::int64_t GridReader::signed_varint() {
  const std::uint64_t z = varint();
  return static_cast<std::int64_t>((z >> 1) ^ (~(z & 1) + 1));
}

double GridReader::raw_double() {
  std::uint64_t bits = 0;
  for (int i = 0; i < 8; ++i) bits |= static_cast<std::uint64_t>(byte()) << (8 * i);
  return std::bit_cast<double>(bits);
}

std::string GridReader::chars(std::size_t n) {
  std::string s(in_.substr(pos_, n));
  pos_ += n;
  return s;
}

double ChannelReader::get() {
  const std::uint64_t token = r_.varint();
  if (token == 1) return r_.raw_double();
  if (token & 1) r_.fail(r_.wording().bad_channel);
  const std::uint64_t zz = token >> 1;
  const auto delta = static_cast<std::int64_t>((zz >> 1) ^ (~(zz & 1) + 1));
  previous_ += delta;
  return static_cast<double>(previous_) / scale_;
}

}  // namespace s2sim::scenarios
