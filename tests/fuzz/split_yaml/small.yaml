# A small split over the test maps (tests/data/maps), the fuzz harness's map search path.
name: fuzzsplit
description: two logs on two test maps
target_scenes: 20
scene_spacing_s: 2.0
burst_scenes: 2
warmup_s: 40
difficulty:
  scorer: navsim-v1
  min_human_score: 0.8
  max_constant_velocity_score: 0.8
logs:
  - map: grid3
    seeds: "1-2"
    duration_s: 100
    demand: {parked_vehicles: 4}
  - map: straight
    seeds: "3"
    duration_s: 50
