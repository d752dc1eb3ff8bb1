? name: demand_all
description: every demand kea seed list
target_scenes: 50
scene_spacing_s: 1.5
burst_scenes: 3
warmup_s: 20
filters:
  min_ego_travtynanel_name: t/i