// The episode log's binary form (docs/formats.md, "Episode store").

#include <bit>
#include <cmath>
#include <cstring>

#include <s2sim/scenarios/episode_store.h>
#include <s2sim/sim/input_error.h>

namespace s2sim::scenarios {
namespace {

constexpr char kMagic[4] = {'S', '2', 'E', 'P'};
constexpr std::uint64_t kCodecVersion = 1;
// The scene store's grid (scene_codec.h), steps per unit.
constexpr double kPositionScale = 1e4;
constexpr double kHeadingScale = 1e6;
constexpr double kRateScale = 1e4;
constexpr std::uint64_t kMaxCount = 1u << 20;
constexpr std::uint64_t kMaxStringBytes = 1u << 16;
// 24 h at 10 Hz: far beyond any log, small enough that a corrupt count cannot exhaust memory.
constexpr std::uint64_t kMaxSamples = 864'000;

class Writer {
 public:
  void byte(std::uint8_t b) { out_.push_back(static_cast<char>(b)); }
  void varint(std::uint64_t v) {
    while (v >= 0x80) {
      byte(static_cast<std::uint8_t>(v | 0x80));
      v >>= 7;
    }
    byte(static_cast<std::uint8_t>(v));
  }
  void raw_double(double v) {
    const auto bits = std::bit_cast<std::uint64_t>(v);
    for (int i = 0; i < 8; ++i) byte(static_cast<std::uint8_t>(bits >> (8 * i)));
  }
  void string(std::string_view s) {
    varint(s.size());
    out_.append(s);
  }
  template <typename Flag>
  void bits(const std::vector<Flag>& flags) {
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

// Doubles on a grid of 1/scale as zigzag varint deltas (shifted left by one); an off-grid value
// as the varint 1 and its 8 raw bytes, so every double round-trips bit-exactly.
class ChannelWriter {
 public:
  ChannelWriter(Writer& w, double scale) : w_(w), scale_(scale) {}
  void put(double v) {
    const double scaled = v * scale_;
    if (std::isfinite(scaled) && std::fabs(scaled) < 4.0e15) {
      const std::int64_t q = std::llround(scaled);
      if (std::bit_cast<std::uint64_t>(static_cast<double>(q) / scale_) ==
          std::bit_cast<std::uint64_t>(v)) {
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

 private:
  Writer& w_;
  double scale_;
  std::int64_t previous_ = 0;
};

class Reader {
 public:
  Reader(std::string_view bytes, const std::string& context) : in_(bytes), context_(context) {}
  [[noreturn]] void fail(const std::string& what) const {
    throw InputError(context_ + ": corrupt episode data: " + what + " (at byte " +
                     std::to_string(pos_) + ")");
  }
  std::uint8_t byte() {
    if (pos_ >= in_.size()) fail("unexpected end");
    return static_cast<std::uint8_t>(in_[pos_++]);
  }
  std::uint64_t varint() {
    std::uint64_t v = 0;
    for (int shift = 0; shift < 64; shift += 7) {
      const std::uint8_t b = byte();
      v |= static_cast<std::uint64_t>(b & 0x7f) << shift;
      if ((b & 0x80) == 0) return v;
    }
    fail("varint too long");
  }
  std::uint64_t count(std::uint64_t limit, const char* what) {
    const std::uint64_t n = varint();
    if (n > limit) fail(std::string("implausible ") + what);
    return n;
  }
  double raw_double() {
    std::uint64_t bits = 0;
    for (int i = 0; i < 8; ++i) bits |= static_cast<std::uint64_t>(byte()) << (8 * i);
    return std::bit_cast<double>(bits);
  }
  std::string string() {
    const std::uint64_t n = count(kMaxStringBytes, "string length");
    if (in_.size() - pos_ < n) fail("unexpected end");
    std::string s(in_.substr(pos_, n));
    pos_ += n;
    return s;
  }
  std::vector<std::uint8_t> bits(std::size_t n) {
    std::vector<std::uint8_t> flags(n, 0);
    for (std::size_t b = 0; b < (n + 7) / 8; ++b) {
      const std::uint8_t v = byte();
      for (std::size_t k = 0; k < 8 && 8 * b + k < n; ++k) flags[8 * b + k] = (v >> k) & 1u;
    }
    return flags;
  }
  bool at_end() const { return pos_ == in_.size(); }

 private:
  std::string_view in_;
  const std::string& context_;
  std::size_t pos_ = 0;
};

class ChannelReader {
 public:
  ChannelReader(Reader& r, double scale) : r_(r), scale_(scale) {}
  double get() {
    const std::uint64_t v = r_.varint();
    if (v == 1) return r_.raw_double();
    if (v & 1) r_.fail("bad channel tag");
    const std::uint64_t zz = v >> 1;
    const auto delta = static_cast<std::int64_t>((zz >> 1) ^ (~(zz & 1) + 1));
    previous_ += delta;
    return static_cast<double>(previous_) / scale_;
  }

 private:
  Reader& r_;
  double scale_;
  std::int64_t previous_ = 0;
};

}  // namespace

std::string encode_episode_log(const EpisodeLog& e) {
  Writer w;
  for (const char c : kMagic) w.byte(static_cast<std::uint8_t>(c));
  w.varint(kCodecVersion);
  w.string(e.scene_token);
  const std::size_t n = e.ego.size();
  w.varint(n);
  {
    ChannelWriter x(w, kPositionScale), y(w, kPositionScale), h(w, kHeadingScale),
        vx(w, kRateScale), vy(w, kRateScale), ax(w, kRateScale), ay(w, kRateScale);
    for (const EgoSample& s : e.ego) {
      x.put(s.x);
      y.put(s.y);
      h.put(s.heading);
      vx.put(s.vx);
      vy.put(s.vy);
      ax.put(s.ax);
      ay.put(s.ay);
    }
  }
  w.varint(e.objects.size());
  for (const EpisodeObjectTrack& t : e.objects) {
    if (t.samples.size() != n) {
      throw std::invalid_argument("encode_episode_log: track " + t.token + " has " +
                                  std::to_string(t.samples.size()) + " samples, the ego " +
                                  std::to_string(n));
    }
    w.string(t.token);
    w.byte(static_cast<std::uint8_t>(t.type));
    w.raw_double(t.length);
    w.raw_double(t.width);
    w.raw_double(t.height);
    std::vector<std::uint8_t> present;
    for (const ObjectSample& s : t.samples) present.push_back(s.present ? 1 : 0);
    w.bits(present);
    ChannelWriter x(w, kPositionScale), y(w, kPositionScale), h(w, kHeadingScale),
        vx(w, kRateScale), vy(w, kRateScale);
    for (const ObjectSample& s : t.samples) {
      if (!s.present) continue;
      x.put(s.x);
      y.put(s.y);
      h.put(s.heading);
      vx.put(s.vx);
      vy.put(s.vy);
    }
  }
  w.varint(e.traffic_lights.size());
  for (const EpisodeTrafficLightTrack& t : e.traffic_lights) {
    if (t.red.size() != n) {
      throw std::invalid_argument("encode_episode_log: light " + t.lane_connector_id +
                                  " has the wrong number of samples");
    }
    w.string(t.lane_connector_id);
    w.bits(t.red);
  }
  return w.take();
}

EpisodeLog decode_episode_log(std::string_view bytes, const std::string& context) {
  Reader r(bytes, context);
  for (const char c : kMagic) {
    if (r.byte() != static_cast<std::uint8_t>(c)) r.fail("not an episode log");
  }
  const std::uint64_t version = r.varint();
  if (version != kCodecVersion) r.fail("unknown episode codec version " + std::to_string(version));
  EpisodeLog e;
  e.scene_token = r.string();
  const auto n = static_cast<std::size_t>(r.count(kMaxSamples, "sample count"));
  if (n < static_cast<std::size_t>(kNumSamples)) r.fail("fewer than 66 samples");
  e.ego.resize(n);
  {
    ChannelReader x(r, kPositionScale), y(r, kPositionScale), h(r, kHeadingScale),
        vx(r, kRateScale), vy(r, kRateScale), ax(r, kRateScale), ay(r, kRateScale);
    for (EgoSample& s : e.ego) {
      s.x = x.get();
      s.y = y.get();
      s.heading = h.get();
      s.vx = vx.get();
      s.vy = vy.get();
      s.ax = ax.get();
      s.ay = ay.get();
    }
  }
  const std::uint64_t objects = r.count(kMaxCount, "object count");
  for (std::uint64_t k = 0; k < objects; ++k) {
    EpisodeObjectTrack t;
    t.token = r.string();
    const std::uint8_t type = r.byte();
    if (type >= static_cast<std::uint8_t>(ObjectType::kNumTypes)) r.fail("bad object type");
    t.type = static_cast<ObjectType>(type);
    t.length = r.raw_double();
    t.width = r.raw_double();
    t.height = r.raw_double();
    const std::vector<std::uint8_t> present = r.bits(n);
    t.samples.resize(n);
    ChannelReader x(r, kPositionScale), y(r, kPositionScale), h(r, kHeadingScale),
        vx(r, kRateScale), vy(r, kRateScale);
    for (std::size_t i = 0; i < n; ++i) {
      if (!present[i]) continue;
      ObjectSample& s = t.samples[i];
      s.present = true;
      s.x = x.get();
      s.y = y.get();
      s.heading = h.get();
      s.vx = vx.get();
      s.vy = vy.get();
    }
    e.objects.push_back(std::move(t));
  }
  const std::uint64_t lights = r.count(kMaxCount, "traffic light count");
  for (std::uint64_t k = 0; k < lights; ++k) {
    EpisodeTrafficLightTrack t;
    t.lane_connector_id = r.string();
    t.red = r.bits(n);
    e.traffic_lights.push_back(std::move(t));
  }
  if (!r.at_end()) r.fail("trailing bytes");
  return e;
}

}  // namespace s2sim::scenarios
