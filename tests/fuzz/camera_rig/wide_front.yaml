# One wide front camera: 1920x1080, 120 deg horizontal FOV (fx = fy = 960 / tan(60 deg)),
# principal point at the image centre, no distortion, looking straight ahead (no pitch) from
# cam_f0's nuPlan mount. Format: docs/sensors.md ("Rig format").
name: wide_front
description: >-
  One undistorted 1920x1080 front camera with a 120 deg horizontal field of view (about 88.5 deg
  vertical) at nuPlan's cam_f0 mount, level with the ground.
cameras:
  - name: cam_f0
    width: 1920
    height: 1080
    intrinsics: [[554.256258422, 0.0, 960.0], [0.0, 554.256258422, 540.0], [0.0, 0.0, 1.0]]
    distortion: [0.0, 0.0, 0.0, 0.0, 0.0]
    rotation_cam_to_ego: [[0.0, 0.0, 1.0], [-1.0, 0.0, 0.0], [0.0, -1.0, 0.0]]
    translation_cam_to_ego_m: [1.66433035, -0.00132379618, 1.57190200]
