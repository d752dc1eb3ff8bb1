name: demand_all
description: every demand key and a seed list
target_scenes: 50
scene_spacing_s: 1.5
burst_scenes: 3
warmup_s: 20
filters:
  min_ego_travel_m: 1.0
logs:
  - map: t_junction
    seeds: [1, 2, 5]
    duration_s: 60
    demand:
      vehicles_per_hour: 0
      pacifica_share: 0.25
      bicycles_per_hour: 60
      pedestrians_per_hour: 400
      parked_vehicles: 6
      roadside_objects: 12
      closed_lanes: 1
