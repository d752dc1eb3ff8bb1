#pragma once

#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include <s2sim/maps/map_polygon.h>

// Little-endian-as-written binary fields of the compiled-map cache (map data and query indices).
// A Reader never reads past its input: a short input turns ok() false and yields zeros.
namespace s2sim::maps::detail {

class Writer {
 public:
  template <typename T>
  void pod(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    out_.append(reinterpret_cast<const char*>(&v), sizeof v);
  }
  void str(const std::string& s) {
    pod(static_cast<std::uint32_t>(s.size()));
    out_ += s;
  }
  void points(const std::vector<Point2>& v) {
    pod(static_cast<std::uint32_t>(v.size()));
    for (const Point2& p : v) pod(p.x), pod(p.y);
  }
  void indices(const std::vector<std::uint32_t>& v) {
    pod(static_cast<std::uint32_t>(v.size()));
    for (std::uint32_t i : v) pod(i);
  }
  template <typename T>
  void pods(const std::vector<T>& v) {
    pod(static_cast<std::uint64_t>(v.size()));
    for (const T& x : v) pod(x);
  }
  void str64(std::string_view s) {
    pod(static_cast<std::uint64_t>(s.size()));
    out_ += s;
  }
  std::string take() { return std::move(out_); }

 private:
  std::string out_;
};

class Reader {
 public:
  explicit Reader(std::string_view in) : in_(in) {}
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
  std::vector<Point2> points() {
    std::vector<Point2> v(count(16));
    for (Point2& p : v) p.x = pod<double>(), p.y = pod<double>();
    return v;
  }
  std::vector<std::uint32_t> indices() {
    std::vector<std::uint32_t> v(count(4));
    for (std::uint32_t& i : v) i = pod<std::uint32_t>();
    return v;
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

}  // namespace s2sim::maps::detail
