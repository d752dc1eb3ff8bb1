# navval: the validation split for training (python3 -m s2sim.train --val), about 10 % of
# navtest's size. 15 logs, 3 per map, seeds 5001-5003: disjoint from navmini (1-2), navtest
# (1001-1026) and navtrain (100001-100240), so validation shares no log with either. Generate on
# demand:
#   s2sim scenes generate --split navval
# Bursts, maps and curation as navtest and navtrain, so the three splits are drawn alike.
name: navval
description: 1,200 scenes over 15 logs on five maps (validation; no log shared with navtest)
target_scenes: 1200
scene_spacing_s: 2.0
burst_scenes: 2
warmup_s: 40
difficulty:
  scorer: navsim-v1
  min_human_score: 0.8
  max_constant_velocity_score: 0.8
logs:
  - map: urban_grid
    seeds: "5001-5003"
    duration_s: 100
    demand: {parked_vehicles: 24}
  - map: arterial
    seeds: "5001-5003"
    duration_s: 100
  - map: roundabouts
    seeds: "5001-5003"
    duration_s: 100
  - map: highway
    seeds: "5001-5003"
    duration_s: 100
  - map: lust_city_centre
    seeds: "5001-5003"
    duration_s: 100
