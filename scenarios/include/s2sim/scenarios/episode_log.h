#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <s2sim/scenarios/scene.h>

namespace s2sim::scenarios {

// A scene's log for a closed-loop episode: the same kind of data as a Scene, for as long as the
// log holds it past t0 (a Scene stops at +5 s). Sample i is at t0 + (i - kCurrentSample) * 0.1 s,
// so sample kCurrentSample is t0 as in Scene and samples 0..65 equal the scene's own samples.
// Every track has exactly `ego.size()` samples.
struct EpisodeObjectTrack {
  std::string token;  // the scene's track token where the object is in the scene
  ObjectType type = ObjectType::kVehicle;
  double length = 0.0;
  double width = 0.0;
  double height = 0.0;
  std::vector<ObjectSample> samples;

  bool operator==(const EpisodeObjectTrack&) const = default;
};

struct EpisodeTrafficLightTrack {
  std::string lane_connector_id;
  std::vector<std::uint8_t> red;  // 1 where red, per sample

  bool operator==(const EpisodeTrafficLightTrack&) const = default;
};

struct EpisodeLog {
  std::string scene_token;
  std::vector<EgoSample> ego;  // the logged ("human") ego
  std::vector<EpisodeObjectTrack> objects;
  std::vector<EpisodeTrafficLightTrack> traffic_lights;

  bool operator==(const EpisodeLog&) const = default;

  int num_samples() const { return static_cast<int>(ego.size()); }
  // Seconds of log after t0.
  double horizon_s() const { return (num_samples() - 1 - kCurrentSample) * kSampleInterval_s; }
};

// The scene's own 6.5 s as an episode log (a 5 s horizon): what an episode runs on when no longer
// log is stored.
EpisodeLog episode_log_of_scene(const Scene& scene);

}  // namespace s2sim::scenarios
