#include "s2sim/scenarios/episode_log.h"

namespace s2sim::scenarios {

EpisodeLog episode_log_of_scene(const Scene& scene) {
  EpisodeLog log;
  log.scene_token = scene.token;
  log.ego.assign(scene.ego.begin(), scene.ego.end());
  log.objects.reserve(scene.objects.size());
  for (const ObjectTrack& t : scene.objects) {
    log.objects.push_back({t.token, t.type, t.length, t.width, t.height,
                           std::vector<ObjectSample>(t.samples.begin(), t.samples.end())});
  }
  log.traffic_lights.reserve(scene.traffic_lights.size());
  for (const TrafficLightTrack& t : scene.traffic_lights) {
    log.traffic_lights.push_back(
        {t.lane_connector_id, std::vector<std::uint8_t>(t.red.begin(), t.red.end())});
  }
  return log;
}

}  // namespace s2sim::scenarios
