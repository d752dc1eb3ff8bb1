name: tiny
target_scenes: 1
logs:
  - map: two_lane_road
    seeds: "1"
    duration_s: 10
