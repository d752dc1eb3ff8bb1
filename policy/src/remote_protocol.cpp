#include "s2sim/policy/remote_protocol.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <iterator>
#include <limits>
#include <utility>

#include <msgpack.hpp>
#include <sys/mman.h>

#include <s2sim/policy/plugin_abi.h>

namespace s2sim::policy::remote {

static_assert(std::endian::native == std::endian::little,
              "the protocol's binary arrays are little-endian; add byte swapping for this target");

namespace {

// ---------------------------------------------------------------------------------------------
// Encoding

// Reserves `n` elements; a large buffer is backed by transparent huge pages where the kernel
// offers them only on request (THP "madvise"): a 1920x1080 image then costs 3 page faults, not
// 1,500, which is most of what a fresh buffer costs.
template <typename T>
void reserve_huge(std::vector<T>& v, std::size_t n) {
  v.reserve(n);
  constexpr std::uintptr_t kHuge = std::uintptr_t{2} << 20;
  const std::size_t bytes = n * sizeof(T);
  if (bytes < 2 * kHuge) return;
  const auto begin = reinterpret_cast<std::uintptr_t>(v.data());
  const std::uintptr_t first = (begin + kHuge - 1) & ~(kHuge - 1);
  const std::uintptr_t last = (begin + bytes) & ~(kHuge - 1);
  if (last > first) ::madvise(reinterpret_cast<void*>(first), last - first, MADV_HUGEPAGE);
}

// A msgpack stream writing straight into the vector the encoder returns (no second copy).
struct ByteStream {
  std::vector<std::uint8_t> bytes;
  void write(const char* data, std::size_t size) {
    const auto* p = reinterpret_cast<const std::uint8_t*>(data);
    // GCC 12 warns about a region of size 0 in the inlined small writes (a false positive).
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wstringop-overflow"
    bytes.insert(bytes.end(), p, p + size);
#pragma GCC diagnostic pop
  }
};

using Packer = msgpack::packer<ByteStream>;

void pack_str(Packer& pk, std::string_view s) {
  pk.pack_str(static_cast<std::uint32_t>(s.size()));
  pk.pack_str_body(s.data(), static_cast<std::uint32_t>(s.size()));
}

void pack_bin(Packer& pk, const void* data, std::size_t size) {
  if (size > std::numeric_limits<std::uint32_t>::max()) {
    throw std::invalid_argument("remote protocol: binary array of " + std::to_string(size) +
                                " bytes is larger than msgpack allows");
  }
  pk.pack_bin(static_cast<std::uint32_t>(size));
  pk.pack_bin_body(static_cast<const char*>(data), static_cast<std::uint32_t>(size));
}

template <typename T>
void pack_bin(Packer& pk, const std::vector<T>& v) {
  pack_bin(pk, v.data(), v.size() * sizeof(T));
}

template <typename T, std::size_t N>
void pack_doubles(Packer& pk, const std::array<T, N>& values) {
  pk.pack_array(static_cast<std::uint32_t>(N));
  for (T v : values) pk.pack_double(static_cast<double>(v));
}

void pack_key(Packer& pk, std::string_view key) {
  pack_str(pk, key);
}

std::vector<std::uint8_t> finish(ByteStream& stream) {
  return std::move(stream.bytes);
}

void require_size(std::size_t actual, std::size_t expected, const std::string& what) {
  if (actual != expected) {
    throw std::invalid_argument("plan: " + what + " has " + std::to_string(actual) +
                                " elements, expected " + std::to_string(expected));
  }
}

void pack_observation(Packer& pk, const Observation& obs, std::uint32_t inputs) {
  const bool with_objects = (inputs & S2SIM_INPUT_PRIVILEGED_OBJECTS) != 0;
  const bool with_map = (inputs & S2SIM_INPUT_PRIVILEGED_MAP) != 0 && obs.map.has_value();
  pk.pack_map(7 + (with_objects ? 1 : 0) + (with_map ? 1 : 0));

  pack_key(pk, "token");
  pack_str(pk, obs.scene_token);
  pack_key(pk, "timestamp_us");
  pk.pack_int64(obs.timestamp_us);

  pack_key(pk, "ego_history");
  pk.pack_array(static_cast<std::uint32_t>(obs.ego_history.size()));
  for (const EgoStatus& e : obs.ego_history) {
    pk.pack_map(3);
    pack_key(pk, "pose");
    pack_doubles(pk, std::array<double, 3>{e.pose.x, e.pose.y, e.pose.heading});
    pack_key(pk, "velocity");
    pack_doubles(pk, std::array<double, 2>{e.vx, e.vy});
    pack_key(pk, "acceleration");
    pack_doubles(pk, std::array<double, 2>{e.ax, e.ay});
  }

  pack_key(pk, "driving_command");
  pk.pack_array(4);
  for (float c : obs.driving_command) pk.pack_float(c);

  const sensors::SensorSuite& s = obs.sensors;
  pack_key(pk, "cameras");
  pk.pack_array(static_cast<std::uint32_t>(s.cameras.size()));
  for (const sensors::RenderedCamera& cam : s.cameras) {
    if (cam.camera < 0 || cam.camera >= static_cast<int>(sensors::kNavsimCameraNames.size())) {
      throw std::invalid_argument("plan: camera index " + std::to_string(cam.camera) +
                                  " is not a NAVSIM camera");
    }
    const std::string name(sensors::kNavsimCameraNames[static_cast<std::size_t>(cam.camera)]);
    if (!cam.calibration) {
      throw std::invalid_argument("plan: camera " + name + " at frame " +
                                  std::to_string(cam.frame) + " has no calibration");
    }
    require_size(cam.image.rgb.size(),
                 static_cast<std::size_t>(std::max(cam.image.width, 0)) *
                     static_cast<std::size_t>(std::max(cam.image.height, 0)) * 3,
                 "camera " + name + " rgb");
    pk.pack_map(8);
    pack_key(pk, "name");
    pack_str(pk, name);
    pack_key(pk, "frame");
    pk.pack_int(cam.frame);
    pack_key(pk, "width");
    pk.pack_int(cam.image.width);
    pack_key(pk, "height");
    pk.pack_int(cam.image.height);
    pack_key(pk, "rgb");
    pack_bin(pk, cam.image.rgb);
    pack_key(pk, "intrinsics");
    pack_doubles(pk, cam.calibration->intrinsics);
    pack_key(pk, "distortion");
    pack_doubles(pk, cam.calibration->distortion);
    pack_key(pk, "camera_to_ego");
    pack_doubles(pk, sensors::camera_to_ego_matrix(*cam.calibration));
  }

  pack_key(pk, "lidars");
  pk.pack_array(static_cast<std::uint32_t>(s.lidars.size()));
  for (const sensors::RenderedLidar& lidar : s.lidars) {
    require_size(lidar.cloud.data.size(), 6 * lidar.cloud.num_points, "lidar points");
    pk.pack_map(3);
    pack_key(pk, "frame");
    pk.pack_int(lidar.frame);
    pack_key(pk, "num_points");
    pk.pack_uint64(lidar.cloud.num_points);
    pack_key(pk, "points");
    pack_bin(pk, lidar.cloud.data);
  }

  pack_key(pk, "targets");
  pk.pack_map((s.bev_semantic ? 1 : 0) + (s.agents ? 3 : 0) + (s.transfuser_camera ? 1 : 0) +
              (s.lidar_histogram ? 1 : 0));
  if (s.bev_semantic) {
    require_size(s.bev_semantic->size(),
                 std::size_t{sensors::kBevTargetRows} * sensors::kBevTargetCols, "bev_semantic");
    pack_key(pk, "bev_semantic");
    pack_bin(pk, *s.bev_semantic);
  }
  if (s.agents) {
    pack_key(pk, "agent_states");
    pack_bin(pk, s.agents->states.data(), sizeof(s.agents->states));
    pack_key(pk, "agent_labels");
    pack_bin(pk, s.agents->labels.data(), sizeof(s.agents->labels));
    pack_key(pk, "num_agents");
    pk.pack_int(s.agents->count);
  }
  if (s.transfuser_camera) {
    require_size(s.transfuser_camera->size(), std::size_t{256} * 1024 * 3, "transfuser_camera");
    pack_key(pk, "transfuser_camera");
    pack_bin(pk, *s.transfuser_camera);
  }
  if (s.lidar_histogram) {
    require_size(s.lidar_histogram->size(),
                 std::size_t{sensors::kLidarHistogramSize} * sensors::kLidarHistogramSize,
                 "lidar_histogram");
    pack_key(pk, "lidar_histogram");
    pack_bin(pk, *s.lidar_histogram);
  }

  if (with_objects) {
    pack_key(pk, "objects");
    pk.pack_array(static_cast<std::uint32_t>(obs.objects.size()));
    for (const ObjectBox& o : obs.objects) {
      pk.pack_map(9);
      pack_key(pk, "token");
      pack_str(pk, o.token);
      pack_key(pk, "type");
      pk.pack_int(o.type);
      const std::pair<const char*, double> fields[] = {
          {"x", o.x},           {"y", o.y},         {"heading", o.heading},
          {"length", o.length}, {"width", o.width}, {"vx", o.vx},
          {"vy", o.vy}};
      for (const auto& [key, value] : fields) {
        pack_key(pk, key);
        pk.pack_double(value);
      }
    }
  }
  if (with_map) {
    const PrivilegedMap& m = *obs.map;
    if (m.centerline_xy.size() % 2 != 0 || m.red_light_stop_xy.size() % 2 != 0) {
      throw std::invalid_argument("plan: map point lists must hold x, y pairs");
    }
    require_size(m.centerline_speed_limit_mps.size(), m.centerline_xy.size() / 2,
                 "map centerline_speed_limit_mps");
    pack_key(pk, "map");
    pk.pack_map(3);
    pack_key(pk, "centerline_xy");
    pack_bin(pk, m.centerline_xy);
    pack_key(pk, "centerline_speed_limit_mps");
    pack_bin(pk, m.centerline_speed_limit_mps);
    pack_key(pk, "red_light_stop_xy");
    pack_bin(pk, m.red_light_stop_xy);
  }
}

std::size_t estimated_size(const Observation& obs) {
  std::size_t n = 1024 + obs.scene_token.size() + obs.objects.size() * 128;
  for (const auto& c : obs.sensors.cameras) n += c.image.rgb.size() + 512;
  for (const auto& l : obs.sensors.lidars) n += l.cloud.data.size() * sizeof(float) + 64;
  if (obs.sensors.bev_semantic) n += obs.sensors.bev_semantic->size() + 32;
  if (obs.sensors.agents) n += sizeof(sensors::AgentTargets) + 64;
  if (obs.sensors.transfuser_camera) n += obs.sensors.transfuser_camera->size() + 32;
  if (obs.sensors.lidar_histogram) n += obs.sensors.lidar_histogram->size() * sizeof(float) + 32;
  if (obs.map) {
    n += (obs.map->centerline_xy.size() + obs.map->centerline_speed_limit_mps.size() +
          obs.map->red_light_stop_xy.size()) *
             sizeof(double) +
         128;
  }
  return n;
}

// ---------------------------------------------------------------------------------------------
// Decoding

// Bounds on what one message may declare, checked by a pre-pass before msgpack allocates.
struct Limits {
  std::size_t max_elements;  // array elements + map pairs in the whole message
  std::size_t max_container;
  std::size_t max_str;
  std::size_t max_bin;
  std::size_t max_depth;
};

constexpr Limits kClientMessageLimits{std::size_t{1} << 24, std::size_t{1} << 24, 1u << 20,
                                      std::size_t{1} << 30, 16};
constexpr Limits kServerMessageLimits{std::size_t{1} << 21, std::size_t{1} << 20, 1u << 20,
                                      std::size_t{1} << 24, 16};

// Counts containers' declared sizes so a hostile frame cannot make msgpack allocate absurdly.
struct CountingVisitor : msgpack::null_visitor {
  const Limits* limits = nullptr;
  std::size_t elements = 0;
  std::size_t depth = 0;
  std::string problem;
  bool count(std::uint32_t n, const char* what) {
    elements += n;
    if (n > limits->max_container) {
      problem = std::string("a ") + what + " of " + std::to_string(n) + " entries exceeds " +
                std::to_string(limits->max_container);
      return false;
    }
    if (elements > limits->max_elements) {
      problem = "more than " + std::to_string(limits->max_elements) + " values";
      return false;
    }
    if (++depth > limits->max_depth) {
      problem = "nested deeper than " + std::to_string(limits->max_depth) + " levels";
      return false;
    }
    return true;
  }
  bool start_array(std::uint32_t n) { return count(n, "list"); }
  bool end_array() {
    --depth;
    return true;
  }
  bool start_map(std::uint32_t n) { return count(n, "map"); }
  bool end_map() {
    --depth;
    return true;
  }
  bool visit_str(const char*, std::uint32_t size) {
    if (size > limits->max_str) {
      problem = "a string of " + std::to_string(size) + " bytes";
      return false;
    }
    return true;
  }
  bool visit_bin(const char*, std::uint32_t size) {
    if (size > limits->max_bin) {
      problem = "a binary array of " + std::to_string(size) + " bytes";
      return false;
    }
    return true;
  }
  bool visit_ext(const char*, std::uint32_t) {
    problem = "a msgpack ext value";
    return false;
  }
  void parse_error(std::size_t, std::size_t error_offset) {
    problem = "invalid msgpack at byte " + std::to_string(error_offset);
  }
  void insufficient_bytes(std::size_t, std::size_t) { problem = "truncated msgpack"; }
};

bool reference_everything(msgpack::type::object_type, std::size_t, void*) {
  return true;
}

// The payload as one msgpack map (referencing the payload's bytes), or ProtocolError.
msgpack::object_handle unpack_map(std::span<const std::uint8_t> payload, const Limits& limits,
                                  const std::string& what) {
  if (payload.empty()) throw ProtocolError(what + ": empty message");
  const char* data = reinterpret_cast<const char*>(payload.data());
  CountingVisitor visitor;
  visitor.limits = &limits;
  std::size_t off = 0;
  bool ok = false;
  try {
    ok = msgpack::parse(data, payload.size(), off, visitor);
  } catch (const std::exception& e) {
    throw ProtocolError(what + ": not a msgpack map (" + e.what() + ")");
  }
  if (!ok) {
    throw ProtocolError(
        what + ": not a msgpack map (" +
        (visitor.problem.empty() ? std::string("invalid msgpack") : visitor.problem) + ")");
  }
  if (off != payload.size()) {
    throw ProtocolError(what + ": " + std::to_string(payload.size() - off) +
                        " trailing bytes after the msgpack map");
  }
  msgpack::object_handle handle;
  try {
    std::size_t off2 = 0;
    bool referenced = false;
    const msgpack::unpack_limit limit(limits.max_container, limits.max_container, limits.max_str,
                                      limits.max_bin, 0, limits.max_depth);
    handle = msgpack::unpack(data, payload.size(), off2, referenced, &reference_everything, nullptr,
                             limit);
  } catch (const std::exception& e) {
    throw ProtocolError(what + ": not a msgpack map (" + e.what() + ")");
  }
  if (handle.get().type != msgpack::type::MAP) {
    throw ProtocolError(what + ": not a msgpack map");
  }
  return handle;
}

const char* type_name(const msgpack::object& o) {
  switch (o.type) {
    case msgpack::type::NIL:
      return "nil";
    case msgpack::type::BOOLEAN:
      return "a boolean";
    case msgpack::type::POSITIVE_INTEGER:
    case msgpack::type::NEGATIVE_INTEGER:
      return "an int";
    case msgpack::type::FLOAT32:
    case msgpack::type::FLOAT64:
      return "a float";
    case msgpack::type::STR:
      return "a str";
    case msgpack::type::BIN:
      return "a bin";
    case msgpack::type::ARRAY:
      return "a list";
    case msgpack::type::MAP:
      return "a map";
    default:
      return "an ext";
  }
}

std::string number_text(double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%g", v);
  return buf;
}

[[noreturn]] void fail(const std::string& path, const std::string& problem) {
  throw ProtocolError(path + ": " + problem);
}

// A map being read; `path` names it in errors ("reply.results[2]").
class MapView {
 public:
  MapView(const msgpack::object& o, std::string path) : path_(std::move(path)) {
    if (o.type != msgpack::type::MAP) fail(path_, std::string(type_name(o)) + ", expected a map");
    map_ = &o.via.map;
  }
  const msgpack::object* find(std::string_view key) const {
    for (std::uint32_t i = 0; i < map_->size; ++i) {
      const msgpack::object& k = map_->ptr[i].key;
      if (k.type == msgpack::type::STR && std::string_view(k.via.str.ptr, k.via.str.size) == key) {
        return &map_->ptr[i].val;
      }
    }
    return nullptr;
  }
  const msgpack::object& get(std::string_view key) const {
    const msgpack::object* o = find(key);
    if (!o) fail(field(key), "missing");
    return *o;
  }
  std::string field(std::string_view key) const { return path_ + "." + std::string(key); }
  const std::string& path() const { return path_; }
  const msgpack::object_map& raw() const { return *map_; }

 private:
  const msgpack::object_map* map_ = nullptr;
  std::string path_;
};

std::optional<double> number(const msgpack::object& o) {
  switch (o.type) {
    case msgpack::type::POSITIVE_INTEGER:
      return static_cast<double>(o.via.u64);
    case msgpack::type::NEGATIVE_INTEGER:
      return static_cast<double>(o.via.i64);
    case msgpack::type::FLOAT32:
    case msgpack::type::FLOAT64:
      return o.via.f64;
    default:
      return std::nullopt;
  }
}

double read_double(const msgpack::object& o, const std::string& path) {
  const std::optional<double> v = number(o);
  if (!v) fail(path, std::string(type_name(o)) + ", expected a number");
  return *v;
}

std::int64_t read_int(const msgpack::object& o, const std::string& path, std::int64_t lo,
                      std::int64_t hi) {
  std::int64_t v = 0;
  if (o.type == msgpack::type::POSITIVE_INTEGER) {
    if (o.via.u64 > static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max())) {
      fail(path, std::to_string(o.via.u64) + " is out of range " + std::to_string(lo) + ".." +
                     std::to_string(hi));
    }
    v = static_cast<std::int64_t>(o.via.u64);
  } else if (o.type == msgpack::type::NEGATIVE_INTEGER) {
    v = o.via.i64;
  } else {
    fail(path, std::string(type_name(o)) + ", expected an int");
  }
  if (v < lo || v > hi) {
    fail(path,
         std::to_string(v) + " is out of range " + std::to_string(lo) + ".." + std::to_string(hi));
  }
  return v;
}

std::uint64_t read_uint(const msgpack::object& o, const std::string& path) {
  if (o.type == msgpack::type::POSITIVE_INTEGER) return o.via.u64;
  if (o.type == msgpack::type::NEGATIVE_INTEGER) fail(path, "negative");
  fail(path, std::string(type_name(o)) + ", expected an int");
}

int read_small_int(const msgpack::object& o, const std::string& path, int lo, int hi) {
  return static_cast<int>(read_int(o, path, lo, hi));
}

std::string_view read_str(const msgpack::object& o, const std::string& path) {
  if (o.type != msgpack::type::STR) fail(path, std::string(type_name(o)) + ", expected a str");
  return {o.via.str.ptr, o.via.str.size};
}

const msgpack::object_array& read_array(const msgpack::object& o, const std::string& path) {
  if (o.type != msgpack::type::ARRAY) fail(path, std::string(type_name(o)) + ", expected a list");
  return o.via.array;
}

template <std::size_t N>
std::array<double, N> read_doubles(const msgpack::object& o, const std::string& path) {
  const msgpack::object_array& a = read_array(o, path);
  if (a.size != N) {
    fail(path, std::to_string(a.size) + " numbers, expected " + std::to_string(N));
  }
  std::array<double, N> out{};
  for (std::size_t i = 0; i < N; ++i) {
    out[i] = read_double(a.ptr[i], path + "[" + std::to_string(i) + "]");
  }
  return out;
}

// A bin of exactly `expected_bytes` bytes (when expected_bytes is set).
std::span<const std::uint8_t> read_bin(const msgpack::object& o, const std::string& path,
                                       std::optional<std::size_t> expected_bytes) {
  if (o.type != msgpack::type::BIN) fail(path, std::string(type_name(o)) + ", expected a bin");
  if (expected_bytes && o.via.bin.size != *expected_bytes) {
    fail(path,
         std::to_string(o.via.bin.size) + " bytes, expected " + std::to_string(*expected_bytes));
  }
  return {reinterpret_cast<const std::uint8_t*>(o.via.bin.ptr), o.via.bin.size};
}

// Reads T values from possibly unaligned little-endian bytes, without zero-filling first.
template <typename T>
struct UnalignedIterator {
  using iterator_category = std::forward_iterator_tag;
  using value_type = T;
  using difference_type = std::ptrdiff_t;
  using pointer = const T*;
  using reference = T;
  const std::uint8_t* p = nullptr;
  T operator*() const {
    T v;
    std::memcpy(&v, p, sizeof(T));
    return v;
  }
  UnalignedIterator& operator++() {
    p += sizeof(T);
    return *this;
  }
  UnalignedIterator operator++(int) {
    UnalignedIterator old = *this;
    p += sizeof(T);
    return old;
  }
  bool operator==(const UnalignedIterator&) const = default;
};

template <typename T>
std::vector<T> copy_as(std::span<const std::uint8_t> bytes) {
  std::vector<T> out;
  reserve_huge(out, bytes.size() / sizeof(T));
  if constexpr (sizeof(T) == 1) {
    out.insert(out.end(), bytes.begin(), bytes.end());
  } else {
    out.insert(out.end(), UnalignedIterator<T>{bytes.data()},
               UnalignedIterator<T>{bytes.data() + bytes.size()});
  }
  return out;
}

template <typename T>
std::vector<T> read_bin_vector(const msgpack::object& o, const std::string& path,
                               std::optional<std::size_t> expected_elements) {
  std::optional<std::size_t> expected_bytes;
  if (expected_elements) expected_bytes = *expected_elements * sizeof(T);
  const std::span<const std::uint8_t> bytes = read_bin(o, path, expected_bytes);
  if (bytes.size() % sizeof(T) != 0) {
    fail(path,
         std::to_string(bytes.size()) + " bytes, not a multiple of " + std::to_string(sizeof(T)));
  }
  return copy_as<T>(bytes);
}

std::string read_type(const MapView& m) {
  const msgpack::object* t = m.find("type");
  if (!t) fail(m.path() + ".type", "missing");
  return std::string(read_str(*t, m.path() + ".type"));
}

// The server's `error` message as ServerRefused.
[[noreturn]] void throw_refused(const MapView& m) {
  ServerRefused refused(std::string(read_str(m.get("message"), m.field("message"))));
  if (const msgpack::object* id = m.find("id")) refused.id = read_uint(*id, m.field("id"));
  throw refused;
}

int camera_index(std::string_view name) {
  for (std::size_t i = 0; i < sensors::kNavsimCameraNames.size(); ++i) {
    if (sensors::kNavsimCameraNames[i] == name) return static_cast<int>(i);
  }
  return -1;
}

bool same_calibration(const sensors::CameraCalibration& a, const sensors::CameraCalibration& b) {
  return a.name == b.name && a.width_px == b.width_px && a.height_px == b.height_px &&
         a.intrinsics == b.intrinsics && a.distortion == b.distortion &&
         a.rotation_cam_to_ego == b.rotation_cam_to_ego &&
         a.translation_cam_to_ego_m == b.translation_cam_to_ego_m;
}

Observation read_observation(const msgpack::object& o, const std::string& path,
                             std::deque<sensors::CameraCalibration>& calibrations) {
  const MapView m(o, path);
  Observation obs;
  obs.scene_token = std::string(read_str(m.get("token"), m.field("token")));
  obs.timestamp_us =
      read_int(m.get("timestamp_us"), m.field("timestamp_us"),
               std::numeric_limits<std::int64_t>::min(), std::numeric_limits<std::int64_t>::max());

  {
    const std::string hp = m.field("ego_history");
    const msgpack::object_array& h = read_array(m.get("ego_history"), hp);
    if (h.size != obs.ego_history.size()) {
      fail(hp,
           std::to_string(h.size) + " entries, expected " + std::to_string(obs.ego_history.size()));
    }
    for (std::size_t i = 0; i < obs.ego_history.size(); ++i) {
      const MapView e(h.ptr[i], hp + "[" + std::to_string(i) + "]");
      const auto pose = read_doubles<3>(e.get("pose"), e.field("pose"));
      const auto vel = read_doubles<2>(e.get("velocity"), e.field("velocity"));
      const auto acc = read_doubles<2>(e.get("acceleration"), e.field("acceleration"));
      EgoStatus& s = obs.ego_history[i];
      s.pose = {pose[0], pose[1], pose[2]};
      s.vx = vel[0];
      s.vy = vel[1];
      s.ax = acc[0];
      s.ay = acc[1];
    }
  }
  {
    const auto cmd = read_doubles<4>(m.get("driving_command"), m.field("driving_command"));
    for (std::size_t i = 0; i < 4; ++i) obs.driving_command[i] = static_cast<float>(cmd[i]);
  }

  sensors::SensorSuite& s = obs.sensors;
  {
    const std::string cp = m.field("cameras");
    const msgpack::object_array& cams = read_array(m.get("cameras"), cp);
    s.cameras.reserve(cams.size);
    for (std::uint32_t i = 0; i < cams.size; ++i) {
      const MapView c(cams.ptr[i], cp + "[" + std::to_string(i) + "]");
      const std::string_view name = read_str(c.get("name"), c.field("name"));
      const int index = camera_index(name);
      if (index < 0) fail(c.field("name"), "unknown camera '" + std::string(name) + "'");
      sensors::RenderedCamera cam;
      cam.camera = index;
      cam.frame =
          read_small_int(c.get("frame"), c.field("frame"), 0, sensors::kNumHistoryFrames - 1);
      cam.image.width = read_small_int(c.get("width"), c.field("width"), 1, 1 << 16);
      cam.image.height = read_small_int(c.get("height"), c.field("height"), 1, 1 << 16);
      cam.image.rgb =
          read_bin_vector<std::uint8_t>(c.get("rgb"), c.field("rgb"),
                                        static_cast<std::size_t>(cam.image.width) *
                                            static_cast<std::size_t>(cam.image.height) * 3);
      sensors::CameraCalibration cal;
      cal.name = std::string(name);
      cal.width_px = cam.image.width;
      cal.height_px = cam.image.height;
      cal.intrinsics = read_doubles<9>(c.get("intrinsics"), c.field("intrinsics"));
      cal.distortion = read_doubles<5>(c.get("distortion"), c.field("distortion"));
      const auto t = read_doubles<16>(c.get("camera_to_ego"), c.field("camera_to_ego"));
      cal.rotation_cam_to_ego = {t[0], t[1], t[2], t[4], t[5], t[6], t[8], t[9], t[10]};
      cal.translation_cam_to_ego_m = {t[3], t[7], t[11]};
      const auto existing = std::find_if(calibrations.begin(), calibrations.end(),
                                         [&](const auto& k) { return same_calibration(k, cal); });
      if (existing != calibrations.end()) {
        cam.calibration = &*existing;
      } else {
        calibrations.push_back(std::move(cal));
        cam.calibration = &calibrations.back();
      }
      s.cameras.push_back(std::move(cam));
    }
  }
  {
    const std::string lp = m.field("lidars");
    const msgpack::object_array& lidars = read_array(m.get("lidars"), lp);
    s.lidars.reserve(lidars.size);
    for (std::uint32_t i = 0; i < lidars.size; ++i) {
      const MapView l(lidars.ptr[i], lp + "[" + std::to_string(i) + "]");
      sensors::RenderedLidar lidar;
      lidar.frame =
          read_small_int(l.get("frame"), l.field("frame"), 0, sensors::kNumHistoryFrames - 1);
      lidar.cloud.num_points = read_uint(l.get("num_points"), l.field("num_points"));
      if (lidar.cloud.num_points > (std::size_t{1} << 30)) {
        fail(l.field("num_points"), std::to_string(lidar.cloud.num_points) + " is too many");
      }
      lidar.cloud.data =
          read_bin_vector<float>(l.get("points"), l.field("points"), 6 * lidar.cloud.num_points);
      s.lidars.push_back(std::move(lidar));
    }
  }
  {
    const MapView t(m.get("targets"), m.field("targets"));
    if (const msgpack::object* b = t.find("bev_semantic")) {
      s.bev_semantic = read_bin_vector<std::uint8_t>(
          *b, t.field("bev_semantic"),
          std::size_t{sensors::kBevTargetRows} * sensors::kBevTargetCols);
    }
    const msgpack::object* states = t.find("agent_states");
    const msgpack::object* labels = t.find("agent_labels");
    const msgpack::object* count = t.find("num_agents");
    if (states || labels || count) {
      if (!states) fail(t.field("agent_states"), "missing");
      if (!labels) fail(t.field("agent_labels"), "missing");
      if (!count) fail(t.field("num_agents"), "missing");
      sensors::AgentTargets a;
      const auto sb = read_bin(*states, t.field("agent_states"), sizeof(a.states));
      std::memcpy(a.states.data(), sb.data(), sb.size());
      const auto lb = read_bin(*labels, t.field("agent_labels"), sizeof(a.labels));
      std::memcpy(a.labels.data(), lb.data(), lb.size());
      a.count = read_small_int(*count, t.field("num_agents"), 0, sensors::kMaxAgentTargets);
      s.agents = a;
    }
    if (const msgpack::object* tc = t.find("transfuser_camera")) {
      s.transfuser_camera = read_bin_vector<std::uint8_t>(*tc, t.field("transfuser_camera"),
                                                          std::size_t{256} * 1024 * 3);
    }
    if (const msgpack::object* lh = t.find("lidar_histogram")) {
      s.lidar_histogram = read_bin_vector<float>(
          *lh, t.field("lidar_histogram"),
          std::size_t{sensors::kLidarHistogramSize} * sensors::kLidarHistogramSize);
    }
  }
  if (const msgpack::object* objects = m.find("objects")) {
    const std::string op = m.field("objects");
    const msgpack::object_array& list = read_array(*objects, op);
    obs.objects.reserve(list.size);
    for (std::uint32_t i = 0; i < list.size; ++i) {
      const MapView b(list.ptr[i], op + "[" + std::to_string(i) + "]");
      ObjectBox box;
      box.token = std::string(read_str(b.get("token"), b.field("token")));
      box.type = read_small_int(b.get("type"), b.field("type"), std::numeric_limits<int>::min(),
                                std::numeric_limits<int>::max());
      std::pair<const char*, double*> fields[] = {
          {"x", &box.x},           {"y", &box.y},         {"heading", &box.heading},
          {"length", &box.length}, {"width", &box.width}, {"vx", &box.vx},
          {"vy", &box.vy}};
      for (auto& [key, dst] : fields) *dst = read_double(b.get(key), b.field(key));
      obs.objects.push_back(std::move(box));
    }
  }
  if (const msgpack::object* map = m.find("map")) {
    const MapView mm(*map, m.field("map"));
    PrivilegedMap pm;
    pm.centerline_xy =
        read_bin_vector<double>(mm.get("centerline_xy"), mm.field("centerline_xy"), std::nullopt);
    if (pm.centerline_xy.size() % 2 != 0) {
      fail(mm.field("centerline_xy"), "not a list of x, y pairs");
    }
    pm.centerline_speed_limit_mps = read_bin_vector<double>(mm.get("centerline_speed_limit_mps"),
                                                            mm.field("centerline_speed_limit_mps"),
                                                            pm.centerline_xy.size() / 2);
    pm.red_light_stop_xy = read_bin_vector<double>(mm.get("red_light_stop_xy"),
                                                   mm.field("red_light_stop_xy"), std::nullopt);
    if (pm.red_light_stop_xy.size() % 2 != 0) {
      fail(mm.field("red_light_stop_xy"), "not a list of x, y pairs");
    }
    obs.map = std::move(pm);
  }
  return obs;
}

// One result of a reply; throws ProtocolError naming the field (relative: "results[i]...").
PlanResult read_result(const msgpack::object& o, const std::string& path) {
  const MapView m(o, path);
  PlanResult result;
  if (const msgpack::object* error = m.find("error")) {
    result.error = std::string(read_str(*error, m.field("error")));
    if (result.error.empty()) result.error = "the server gave no reason";
    return result;
  }
  Plan plan;
  const std::string pp = m.field("poses");
  const msgpack::object* poses_obj = m.find("poses");
  if (!poses_obj) fail(pp, "missing");
  if (poses_obj->type != msgpack::type::ARRAY) {
    fail(pp, std::string(type_name(*poses_obj)) + ", expected a list of [x, y, heading]");
  }
  const msgpack::object_array& poses = poses_obj->via.array;
  if (poses.size == 0 || poses.size > static_cast<std::uint32_t>(kMaxPoses)) {
    fail(pp, std::to_string(poses.size) + " poses, expected 1.." + std::to_string(kMaxPoses));
  }
  plan.poses.resize(poses.size);
  for (std::uint32_t j = 0; j < poses.size; ++j) {
    const msgpack::object& p = poses.ptr[j];
    if (p.type != msgpack::type::ARRAY || p.via.array.size != 3) {
      fail(pp + "[" + std::to_string(j) + "]", "not 3 numbers");
    }
    double v[3];
    for (int k = 0; k < 3; ++k) {
      const std::optional<double> x = number(p.via.array.ptr[k]);
      if (!x) fail(pp + "[" + std::to_string(j) + "]", "not 3 numbers");
      if (!std::isfinite(*x)) {
        static const char* kNames[] = {"x", "y", "heading"};
        fail(pp + "[" + std::to_string(j) + "]", std::string("non-finite ") + kNames[k]);
      }
      v[k] = *x;
    }
    plan.poses[j] = {v[0], v[1], v[2]};
  }
  const std::string ip = m.field("interval_s");
  const msgpack::object* interval = m.find("interval_s");
  if (!interval) fail(ip, "missing");
  plan.interval_s = read_double(*interval, ip);
  if (!std::isfinite(plan.interval_s) || plan.interval_s <= 0.0) {
    fail(ip, "must be a finite number > 0, got " + number_text(plan.interval_s));
  }
  if (const msgpack::object* aux_obj = m.find("aux")) {
    const MapView aux(*aux_obj, m.field("aux"));
    if (const msgpack::object* bev = aux.find("bev_semantic")) {
      result.aux.bev_semantic = read_bin_vector<std::uint8_t>(
          *bev, aux.field("bev_semantic"),
          std::size_t{sensors::kBevTargetRows} * sensors::kBevTargetCols);
    }
    if (const msgpack::object* boxes = aux.find("boxes")) {
      const std::string bp = aux.field("boxes");
      const msgpack::object_array& list = read_array(*boxes, bp);
      result.aux.boxes.reserve(list.size);
      for (std::uint32_t k = 0; k < list.size; ++k) {
        const std::string kp = bp + "[" + std::to_string(k) + "]";
        const auto box = read_doubles<5>(list.ptr[k], kp);
        for (double x : box) {
          if (!std::isfinite(x)) fail(kp, "not finite");
        }
        result.aux.boxes.push_back(box);
      }
    }
  }
  result.plan = std::move(plan);
  return result;
}

bool is_hex64(std::string_view s) {
  return s.size() == 64 && std::all_of(s.begin(), s.end(), [](char c) {
           return (c >= '0' && c <= '9') || (c >= 'a' && c <= 'f') || (c >= 'A' && c <= 'F');
         });
}

constexpr std::array<std::string_view, 4> kTargetNames = {"bev_semantic", "agents",
                                                          "transfuser_camera", "lidar_histogram"};

}  // namespace

// ---------------------------------------------------------------------------------------------

std::vector<std::uint8_t> encode_client_hello(const ClientHello& hello) {
  ByteStream out;
  Packer pk(out);
  pk.pack_map(4);
  pack_key(pk, "type");
  pack_str(pk, "hello");
  pack_key(pk, "protocol");
  pk.pack_int(hello.protocol);
  pack_key(pk, "client");
  pack_str(pk, hello.client);
  pack_key(pk, "config");
  pk.pack_map(static_cast<std::uint32_t>(hello.config.size()));
  for (const auto& [k, v] : hello.config) {
    pack_str(pk, k);
    pack_str(pk, v);
  }
  return finish(out);
}

std::vector<std::uint8_t> encode_plan(std::uint64_t id, std::span<const Observation* const> batch,
                                      std::uint32_t inputs) {
  ByteStream out;
  std::size_t estimate = 64;
  for (const Observation* obs : batch) {
    if (!obs) throw std::invalid_argument("encode_plan: null observation");
    estimate += estimated_size(*obs);
  }
  reserve_huge(out.bytes, estimate);
  Packer pk(out);
  pk.pack_map(3);
  pack_key(pk, "type");
  pack_str(pk, "plan");
  pack_key(pk, "id");
  pk.pack_uint64(id);
  pack_key(pk, "observations");
  pk.pack_array(static_cast<std::uint32_t>(batch.size()));
  for (const Observation* obs : batch) pack_observation(pk, *obs, inputs);
  return finish(out);
}

namespace {

// A message that is nothing but its type (shutdown, bye).
std::vector<std::uint8_t> encode_type_only(const char* type) {
  ByteStream out;
  Packer pk(out);
  pk.pack_map(1);
  pack_key(pk, "type");
  pack_str(pk, type);
  return finish(out);
}

}  // namespace

std::vector<std::uint8_t> encode_shutdown() {
  return encode_type_only("shutdown");
}

std::vector<std::uint8_t> encode_server_hello(const ServerHello& hello) {
  ByteStream out;
  Packer pk(out);
  const bool checkpoint = !hello.checkpoint_path.empty() || !hello.checkpoint_sha256.empty();
  pk.pack_map(7 + (checkpoint ? 1 : 0));
  pack_key(pk, "type");
  pack_str(pk, "hello");
  pack_key(pk, "protocol");
  pk.pack_int(hello.protocol);
  pack_key(pk, "policy");
  pack_str(pk, hello.policy);

  const sensors::SensorRequest& r = hello.sensors;
  pack_key(pk, "sensors");
  pk.pack_map(3);
  pack_key(pk, "cameras");
  pk.pack_map(static_cast<std::uint32_t>(std::count_if(
      r.camera_frames.begin(), r.camera_frames.end(), [](auto m) { return m != 0; })));
  const auto pack_frames = [&](std::uint8_t mask) {
    pk.pack_array(static_cast<std::uint32_t>(std::popcount(static_cast<unsigned>(mask & 0xf))));
    for (int f = 0; f < sensors::kNumHistoryFrames; ++f) {
      if (mask & (1u << f)) pk.pack_int(f);
    }
  };
  for (std::size_t c = 0; c < r.camera_frames.size(); ++c) {
    if (r.camera_frames[c] == 0) continue;
    pack_str(pk, sensors::kNavsimCameraNames[c]);
    pack_frames(r.camera_frames[c]);
  }
  pack_key(pk, "lidar");
  pack_frames(r.lidar_frames);
  pack_key(pk, "targets");
  const bool flags[] = {r.bev_semantic, r.agents, r.transfuser_camera, r.lidar_histogram};
  pk.pack_array(static_cast<std::uint32_t>(std::count(std::begin(flags), std::end(flags), true)));
  for (std::size_t i = 0; i < kTargetNames.size(); ++i) {
    if (flags[i]) pack_str(pk, kTargetNames[i]);
  }

  pack_key(pk, "inputs");
  const bool objects = (hello.inputs & S2SIM_INPUT_PRIVILEGED_OBJECTS) != 0;
  const bool map = (hello.inputs & S2SIM_INPUT_PRIVILEGED_MAP) != 0;
  pk.pack_array((objects ? 1 : 0) + (map ? 1 : 0));
  if (objects) pack_str(pk, "privileged_objects");
  if (map) pack_str(pk, "privileged_map");
  pack_key(pk, "max_batch");
  pk.pack_int(hello.max_batch);
  pack_key(pk, "sampling");
  pk.pack_map(2);
  pack_key(pk, "num_poses");
  pk.pack_int(hello.sampling.num_poses);
  pack_key(pk, "interval_s");
  pk.pack_double(hello.sampling.interval_s);
  if (checkpoint) {
    pack_key(pk, "checkpoint");
    pk.pack_map(2);
    pack_key(pk, "path");
    pack_str(pk, hello.checkpoint_path);
    pack_key(pk, "sha256");
    pack_str(pk, hello.checkpoint_sha256);
  }
  return finish(out);
}

std::vector<std::uint8_t> encode_reply(const Reply& reply) {
  ByteStream out;
  out.bytes.reserve(64 + reply.results.size() * 1024);
  Packer pk(out);
  pk.pack_map(3);
  pack_key(pk, "type");
  pack_str(pk, "reply");
  pack_key(pk, "id");
  pk.pack_uint64(reply.id);
  pack_key(pk, "results");
  pk.pack_array(static_cast<std::uint32_t>(reply.results.size()));
  for (const PlanResult& r : reply.results) {
    if (!r.plan) {
      pk.pack_map(1);
      pack_key(pk, "error");
      pack_str(pk, r.error.empty() ? std::string_view("no plan") : std::string_view(r.error));
      continue;
    }
    const bool aux = !r.aux.bev_semantic.empty() || !r.aux.boxes.empty();
    pk.pack_map(2 + (aux ? 1 : 0));
    pack_key(pk, "poses");
    pk.pack_array(static_cast<std::uint32_t>(r.plan->poses.size()));
    for (const sim::Pose2& p : r.plan->poses) {
      pack_doubles(pk, std::array<double, 3>{p.x, p.y, p.heading});
    }
    pack_key(pk, "interval_s");
    pk.pack_double(r.plan->interval_s);
    if (aux) {
      pack_key(pk, "aux");
      pk.pack_map((r.aux.bev_semantic.empty() ? 0 : 1) + (r.aux.boxes.empty() ? 0 : 1));
      if (!r.aux.bev_semantic.empty()) {
        pack_key(pk, "bev_semantic");
        pack_bin(pk, r.aux.bev_semantic);
      }
      if (!r.aux.boxes.empty()) {
        pack_key(pk, "boxes");
        pk.pack_array(static_cast<std::uint32_t>(r.aux.boxes.size()));
        for (const auto& box : r.aux.boxes) pack_doubles(pk, box);
      }
    }
  }
  return finish(out);
}

std::vector<std::uint8_t> encode_error(const std::string& message,
                                       std::optional<std::uint64_t> id) {
  ByteStream out;
  Packer pk(out);
  pk.pack_map(id ? 3 : 2);
  pack_key(pk, "type");
  pack_str(pk, "error");
  pack_key(pk, "message");
  pack_str(pk, message);
  if (id) {
    pack_key(pk, "id");
    pk.pack_uint64(*id);
  }
  return finish(out);
}

std::vector<std::uint8_t> encode_bye() {
  return encode_type_only("bye");
}

std::string message_type(std::span<const std::uint8_t> payload) {
  const msgpack::object_handle h = unpack_map(payload, kClientMessageLimits, "message");
  return read_type(MapView(h.get(), "message"));
}

ClientHello decode_client_hello(std::span<const std::uint8_t> payload) {
  const msgpack::object_handle h = unpack_map(payload, kServerMessageLimits, "hello");
  const MapView m(h.get(), "hello");
  const std::string type = read_type(m);
  if (type != "hello") fail("hello.type", "'" + type + "', expected 'hello'");
  ClientHello hello;
  hello.protocol = read_small_int(m.get("protocol"), m.field("protocol"),
                                  std::numeric_limits<int>::min(), std::numeric_limits<int>::max());
  hello.client = std::string(read_str(m.get("client"), m.field("client")));
  const MapView config(m.get("config"), m.field("config"));
  for (std::uint32_t i = 0; i < config.raw().size; ++i) {
    const auto& kv = config.raw().ptr[i];
    const std::string key(read_str(kv.key, config.path() + " key"));
    hello.config[key] = std::string(read_str(kv.val, config.field(key)));
  }
  return hello;
}

PlanRequest decode_plan(std::span<const std::uint8_t> payload) {
  const msgpack::object_handle h = unpack_map(payload, kClientMessageLimits, "plan");
  const MapView m(h.get(), "plan");
  const std::string type = read_type(m);
  if (type != "plan") fail("plan.type", "'" + type + "', expected 'plan'");
  PlanRequest request;
  request.id = read_uint(m.get("id"), m.field("id"));
  const msgpack::object_array& list = read_array(m.get("observations"), m.field("observations"));
  if (list.size == 0 || list.size > static_cast<std::uint32_t>(kMaxBatch)) {
    fail(m.field("observations"),
         std::to_string(list.size) + " observations, expected 1.." + std::to_string(kMaxBatch));
  }
  request.observations.reserve(list.size);
  for (std::uint32_t i = 0; i < list.size; ++i) {
    request.observations.push_back(read_observation(
        list.ptr[i], "plan.observations[" + std::to_string(i) + "]", request.calibrations));
  }
  return request;
}

ServerHello decode_server_hello(std::span<const std::uint8_t> payload) {
  const msgpack::object_handle h = unpack_map(payload, kServerMessageLimits, "hello");
  const MapView m(h.get(), "hello");
  const std::string type = read_type(m);
  if (type == "error") throw_refused(m);
  if (type != "hello") fail("hello.type", "'" + type + "', expected 'hello'");
  ServerHello hello;
  const std::int64_t protocol =
      read_int(m.get("protocol"), m.field("protocol"), std::numeric_limits<std::int64_t>::min(),
               std::numeric_limits<std::int64_t>::max());
  if (protocol != kProtocolVersion) {
    throw ProtocolError("server speaks protocol " + std::to_string(protocol) + "; s2sim speaks " +
                        std::to_string(kProtocolVersion));
  }
  hello.protocol = kProtocolVersion;
  hello.policy = std::string(read_str(m.get("policy"), m.field("policy")));

  const MapView s(m.get("sensors"), m.field("sensors"));
  const auto read_frames = [](const msgpack::object& o, const std::string& path) {
    const msgpack::object_array& a = read_array(o, path);
    std::uint8_t mask = 0;
    for (std::uint32_t i = 0; i < a.size; ++i) {
      const int f = read_small_int(a.ptr[i], path + "[" + std::to_string(i) + "]", 0,
                                   sensors::kNumHistoryFrames - 1);
      mask = static_cast<std::uint8_t>(mask | (1u << f));
    }
    return mask;
  };
  if (const msgpack::object* cams = s.find("cameras")) {
    const MapView c(*cams, s.field("cameras"));
    for (std::uint32_t i = 0; i < c.raw().size; ++i) {
      const auto& kv = c.raw().ptr[i];
      const std::string name(read_str(kv.key, c.path() + " key"));
      const int index = camera_index(name);
      if (index < 0) fail(c.path(), "unknown camera '" + name + "'");
      hello.sensors.camera_frames[static_cast<std::size_t>(index)] |=
          read_frames(kv.val, c.field(name));
    }
  }
  if (const msgpack::object* lidar = s.find("lidar")) {
    hello.sensors.lidar_frames = read_frames(*lidar, s.field("lidar"));
  }
  if (const msgpack::object* targets = s.find("targets")) {
    const std::string tp = s.field("targets");
    const msgpack::object_array& a = read_array(*targets, tp);
    for (std::uint32_t i = 0; i < a.size; ++i) {
      const std::string_view name = read_str(a.ptr[i], tp + "[" + std::to_string(i) + "]");
      if (name == "bev_semantic") {
        hello.sensors.bev_semantic = true;
      } else if (name == "agents") {
        hello.sensors.agents = true;
      } else if (name == "transfuser_camera") {
        hello.sensors.transfuser_camera = true;
      } else if (name == "lidar_histogram") {
        hello.sensors.lidar_histogram = true;
      } else {
        fail(tp, "unknown target '" + std::string(name) + "'");
      }
    }
  }

  {
    const std::string ip = m.field("inputs");
    const msgpack::object_array& a = read_array(m.get("inputs"), ip);
    for (std::uint32_t i = 0; i < a.size; ++i) {
      const std::string_view name = read_str(a.ptr[i], ip + "[" + std::to_string(i) + "]");
      if (name == "privileged_objects") {
        hello.inputs |= S2SIM_INPUT_PRIVILEGED_OBJECTS;
      } else if (name == "privileged_map") {
        hello.inputs |= S2SIM_INPUT_PRIVILEGED_MAP;
      } else {
        fail(ip, "unknown input '" + std::string(name) + "'");
      }
    }
  }
  hello.max_batch = read_small_int(m.get("max_batch"), m.field("max_batch"), 1, kMaxBatch);
  const MapView sampling(m.get("sampling"), m.field("sampling"));
  hello.sampling.num_poses =
      read_small_int(sampling.get("num_poses"), sampling.field("num_poses"), 1, kMaxPoses);
  hello.sampling.interval_s = read_double(sampling.get("interval_s"), sampling.field("interval_s"));
  if (!std::isfinite(hello.sampling.interval_s) || hello.sampling.interval_s <= 0.0) {
    fail(sampling.field("interval_s"),
         "must be a finite number > 0, got " + number_text(hello.sampling.interval_s));
  }
  if (const msgpack::object* cp = m.find("checkpoint")) {
    const MapView c(*cp, m.field("checkpoint"));
    if (const msgpack::object* p = c.find("path")) {
      hello.checkpoint_path = std::string(read_str(*p, c.field("path")));
    }
    if (const msgpack::object* sha = c.find("sha256")) {
      std::string digest(read_str(*sha, c.field("sha256")));
      if (!is_hex64(digest)) {
        fail(c.field("sha256"), "'" + digest.substr(0, 80) + "' is not 64 hex digits");
      }
      std::transform(digest.begin(), digest.end(), digest.begin(), [](char ch) {
        return static_cast<char>(ch >= 'A' && ch <= 'F' ? ch - 'A' + 'a' : ch);
      });
      hello.checkpoint_sha256 = std::move(digest);
    }
  }
  return hello;
}

Reply decode_reply(std::span<const std::uint8_t> payload, std::uint64_t expected_id,
                   std::span<const std::string> tokens) {
  const msgpack::object_handle h = unpack_map(payload, kServerMessageLimits, "reply");
  const MapView m(h.get(), "reply");
  const std::string type = read_type(m);
  Reply reply;
  reply.id = expected_id;
  if (type == "error") {
    const std::string message(read_str(m.get("message"), m.field("message")));
    const msgpack::object* id = m.find("id");
    if (!id) {
      throw ProtocolError("server error without a request id while waiting for reply " +
                          std::to_string(expected_id) + ": " + message);
    }
    const std::uint64_t got = read_uint(*id, m.field("id"));
    if (got != expected_id) {
      throw ProtocolError("server error for request " + std::to_string(got) +
                          " while waiting for reply " + std::to_string(expected_id) + ": " +
                          message);
    }
    reply.results.resize(tokens.size());
    for (PlanResult& r : reply.results)
      r.error = message.empty() ? "the server gave no reason" : message;
    return reply;
  }
  if (type != "reply") fail("reply.type", "'" + type + "', expected 'reply'");
  const std::uint64_t id = read_uint(m.get("id"), m.field("id"));
  if (id != expected_id) {
    fail("reply.id", std::to_string(id) + ", expected " + std::to_string(expected_id));
  }
  const msgpack::object_array& results = read_array(m.get("results"), m.field("results"));
  if (results.size != tokens.size()) {
    fail("reply.results", std::to_string(results.size) + " results for " +
                              std::to_string(tokens.size()) + " observations");
  }
  reply.results.reserve(results.size);
  for (std::uint32_t i = 0; i < results.size; ++i) {
    try {
      reply.results.push_back(read_result(results.ptr[i], "results[" + std::to_string(i) + "]"));
    } catch (const ProtocolError& e) {
      PlanResult bad;
      bad.error = "reply for scene " + tokens[i] + ": " + e.what();
      reply.results.push_back(std::move(bad));
    }
  }
  return reply;
}

void decode_bye(std::span<const std::uint8_t> payload) {
  const msgpack::object_handle h = unpack_map(payload, kServerMessageLimits, "bye");
  const std::string type = read_type(MapView(h.get(), "bye"));
  if (type != "bye") fail("bye.type", "'" + type + "', expected 'bye'");
}

}  // namespace s2sim::policy::remote
