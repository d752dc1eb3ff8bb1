// The episode log's binary form (docs/formats.md, "Episode store").

#include <stdexcept>

#include <s2sim/scenarios/episode_store.h>
#include <s2sim/sim/input_error.h>

#include "grid_stream.h"
#include "sample_channels.h"

namespace s2sim::scenarios {
namespace {

constexpr char kMagic[4] = {'S', '2', 'E', 'P'};
constexpr std::uint64_t kCodecVersion = 1;
constexpr std::uint64_t kMaxCount = 1u << 20;
constexpr std::uint64_t kMaxStringBytes = 1u << 16;
// 24 h at 10 Hz: far beyond any log, small enough that a corrupt count cannot exhaust memory.
constexpr std::uint64_t kMaxSamples = 864'000;

constexpr GridWording kWording = {.data = "episode data", .bad_channel = "bad channel tag"};

// The episode format's own checks on top of the shared stream: counts against fixed limits,
// bitmaps as long as the episode.
class Reader : public GridReader {
 public:
  Reader(std::string_view bytes, const std::string& context)
      : GridReader(bytes, context, kWording) {}
  std::uint64_t count(std::uint64_t limit, const char* what) {
    const std::uint64_t n = varint();
    if (n > limit) fail(std::string("implausible ") + what);
    return n;
  }
  std::string string() {
    const std::uint64_t n = count(kMaxStringBytes, "string length");
    if (bytes_left() < n) fail("unexpected end");
    return chars(n);
  }
  std::vector<std::uint8_t> bits(std::size_t n) {
    std::vector<std::uint8_t> flags(n, 0);
    for (std::size_t b = 0; b < (n + 7) / 8; ++b) {
      const std::uint8_t v = byte();
      for (std::size_t k = 0; k < 8 && 8 * b + k < n; ++k) flags[8 * b + k] = (v >> k) & 1u;
    }
    return flags;
  }
};

}  // namespace

std::string encode_episode_log(const EpisodeLog& e) {
  GridWriter w;
  for (const char c : kMagic) w.byte(static_cast<std::uint8_t>(c));
  w.varint(kCodecVersion);
  w.string(e.scene_token);
  const std::size_t n = e.ego.size();
  w.varint(n);
  write_ego_samples(w, e.ego);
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
    write_object_samples(w, t.samples);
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
  read_ego_samples(r, e.ego);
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
    for (std::size_t i = 0; i < n; ++i) t.samples[i].present = present[i] != 0;
    read_object_samples(r, t.samples);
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
