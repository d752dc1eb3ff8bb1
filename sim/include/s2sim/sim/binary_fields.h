#pragma once

#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

// Fixed-size fields as the host writes them (little-endian on every supported machine) and
// length-prefixed strings and arrays: the layout of s2sim's binary cache files (compiled maps,
// the PDM-Closed reference cache). A reader never reads past its input: a short or implausible
// field turns ok() false and yields zeros/empties, so a damaged file is one check at the end.
namespace s2sim::sim {

class BinaryWriter {
 public:
  template <typename T>
  void pod(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    out_.append(reinterpret_cast<const char*>(&v), sizeof v);
  }
  void str(std::string_view s) {  // u32 length
    pod(static_cast<std::uint32_t>(s.size()));
    out_ += s;
  }
  void str64(std::string_view s) {  // u64 length
    pod(static_cast<std::uint64_t>(s.size()));
    out_ += s;
  }
  template <typename T>
  void pods(const std::vector<T>& v) {  // u64 count
    pod(static_cast<std::uint64_t>(v.size()));
    for (const T& x : v) pod(x);
  }
  std::string take() { return std::move(out_); }

 private:
  std::string out_;
};

class BinaryReader {
 public:
  explicit BinaryReader(std::string_view in) : in_(in) {}
  bool ok() const { return ok_; }
  bool at_end() const { return pos_ == in_.size(); }
  template <typename T>
  T pod() {
    T v{};
    if (!ok_ || in_.size() - pos_ < sizeof v) {
      ok_ = false;
      return v;
    }
    std::memcpy(&v, in_.data() + pos_, sizeof v);
    pos_ += sizeof v;
    return v;
  }
  // A u32 count of items of at least `min_item_bytes` each; 0 (and not ok) if they cannot fit.
  std::uint32_t count(std::size_t min_item_bytes) {
    const auto n = pod<std::uint32_t>();
    if (static_cast<std::uint64_t>(n) * min_item_bytes > in_.size() - pos_) ok_ = false;
    return ok_ ? n : 0;
  }
  std::string str() {
    const std::uint32_t n = count(1);
    if (!ok_) return {};
    std::string s(in_.substr(pos_, n));
    pos_ += n;
    return s;
  }
  // A u64-length field as a view into the input (no copy: index states are tens of MB).
  std::string_view view64() {
    const auto n = pod<std::uint64_t>();
    if (!ok_ || n > in_.size() - pos_) {
      ok_ = false;
      return {};
    }
    const std::string_view s = in_.substr(pos_, static_cast<std::size_t>(n));
    pos_ += static_cast<std::size_t>(n);
    return s;
  }
  template <typename T>
  std::vector<T> pods() {
    const auto n = pod<std::uint64_t>();
    if (!ok_ || n > (in_.size() - pos_) / sizeof(T)) {
      ok_ = false;
      return {};
    }
    std::vector<T> v(static_cast<std::size_t>(n));
    for (T& x : v) x = pod<T>();
    return v;
  }

 private:
  std::string_view in_;
  std::size_t pos_ = 0;
  bool ok_ = true;
};

}  // namespace s2sim::sim
