# nuPlan's eight 1920x1080 cameras (NAVSIM's order). Format and sources: docs/sensors.md
# ("Rig format", "Where the nuplan rig's values come from"). Only cam_f0 is measured; the other
# seven reuse its K and distortion and have estimated yaw and mounts (rotations built from yaw,
# pitch 2.27 deg down (cam_f0's), roll 0).
name: nuplan
description: >-
  nuPlan / NAVSIM camera rig on a Chrysler Pacifica. cam_f0 is nuPlan's calibration (via py123d);
  cam_l0/r0 yaw is derived from TransFuser's continuous l0|f0|r0 panorama; l1, l2, r1, r2, b0
  and all mounts except cam_f0's are estimates.
cameras:
  # cam_f0: measured: nuPlan CAM_F0 (py123d camera_parameters.py @ d94bfbe7)
  - name: cam_f0
    width: 1920
    height: 1080
    intrinsics: [[1545.0, 0.0, 960.0], [0.0, 1545.0, 560.0], [0.0, 0.0, 1.0]]
    distortion: [-0.356123, 0.172545, -0.00213, 0.000464, -0.05231]
    rotation_cam_to_ego: [[-0.00395669, -0.03969443, 0.99920403], [-0.99971496, -0.02336898, -0.00488707], [0.02354437, -0.99893856, -0.03959065]]
    translation_cam_to_ego_m: [1.66433035, -0.00132379618, 1.57190200]
  # cam_l0: estimated: yaw derived from TransFuser's l0|f0|r0 stitch, see docs/sensors.md (yaw +51.25 deg, pitch 2.27 deg down)
  - name: cam_l0
    width: 1920
    height: 1080
    intrinsics: [[1545.0, 0.0, 960.0], [0.0, 1545.0, 560.0], [0.0, 0.0, 1.0]]
    distortion: [-0.356123, 0.172545, -0.00213, 0.000464, -0.05231]
    rotation_cam_to_ego: [[0.779884483093, -0.024791958758, 0.625432291948], [-0.625923472184, -0.030890140409, 0.779272485203], [0.0, -0.999215271104, -0.039608610093]]
    translation_cam_to_ego_m: [1.55, 0.45, 1.60]
  # cam_l1: estimated (yaw +94.00 deg, pitch 2.27 deg down)
  - name: cam_l1
    width: 1920
    height: 1080
    intrinsics: [[1545.0, 0.0, 960.0], [0.0, 1545.0, 560.0], [0.0, 0.0, 1.0]]
    distortion: [-0.356123, 0.172545, -0.00213, 0.000464, -0.05231]
    rotation_cam_to_ego: [[0.99756405026, 0.00276295697, -0.069701733823], [0.069756473744, -0.03951212551, 0.996781232923], [0.0, -0.999215271104, -0.039608610093]]
    translation_cam_to_ego_m: [0.95, 0.90, 1.75]
  # cam_l2: estimated (yaw +137.00 deg, pitch 2.27 deg down)
  - name: cam_l2
    width: 1920
    height: 1080
    intrinsics: [[1545.0, 0.0, 960.0], [0.0, 1545.0, 560.0], [0.0, 0.0, 1.0]]
    distortion: [-0.356123, 0.172545, -0.00213, 0.000464, -0.05231]
    rotation_cam_to_ego: [[0.681998360062, 0.028967903608, -0.730779787236], [0.731353701619, -0.027013007128, 0.681463176242], [0.0, -0.999215271104, -0.039608610093]]
    translation_cam_to_ego_m: [-0.30, 0.90, 1.75]
  # cam_r0: estimated: mirror of cam_l0 (yaw -51.25 deg, pitch 2.27 deg down)
  - name: cam_r0
    width: 1920
    height: 1080
    intrinsics: [[1545.0, 0.0, 960.0], [0.0, 1545.0, 560.0], [0.0, 0.0, 1.0]]
    distortion: [-0.356123, 0.172545, -0.00213, 0.000464, -0.05231]
    rotation_cam_to_ego: [[-0.779884483093, -0.024791958758, 0.625432291948], [-0.625923472184, 0.030890140409, -0.779272485203], [0.0, -0.999215271104, -0.039608610093]]
    translation_cam_to_ego_m: [1.55, -0.45, 1.60]
  # cam_r1: estimated: mirror of cam_l1 (yaw -94.00 deg, pitch 2.27 deg down)
  - name: cam_r1
    width: 1920
    height: 1080
    intrinsics: [[1545.0, 0.0, 960.0], [0.0, 1545.0, 560.0], [0.0, 0.0, 1.0]]
    distortion: [-0.356123, 0.172545, -0.00213, 0.000464, -0.05231]
    rotation_cam_to_ego: [[-0.99756405026, 0.00276295697, -0.069701733823], [0.069756473744, 0.03951212551, -0.996781232923], [0.0, -0.999215271104, -0.039608610093]]
    translation_cam_to_ego_m: [0.95, -0.90, 1.75]
  # cam_r2: estimated: mirror of cam_l2 (yaw -137.00 deg, pitch 2.27 deg down)
  - name: cam_r2
    width: 1920
    height: 1080
    intrinsics: [[1545.0, 0.0, 960.0], [0.0, 1545.0, 560.0], [0.0, 0.0, 1.0]]
    distortion: [-0.356123, 0.172545, -0.00213, 0.000464, -0.05231]
    rotation_cam_to_ego: [[-0.681998360062, 0.028967903608, -0.730779787236], [0.731353701619, 0.027013007128, -0.681463176242], [0.0, -0.999215271104, -0.039608610093]]
    translation_cam_to_ego_m: [-0.30, -0.90, 1.75]
  # cam_b0: estimated (yaw +180.00 deg, pitch 2.27 deg down)
  - name: cam_b0
    width: 1920
    height: 1080
    intrinsics: [[1545.0, 0.0, 960.0], [0.0, 1545.0, 560.0], [0.0, 0.0, 1.0]]
    distortion: [-0.356123, 0.172545, -0.00213, 0.000464, -0.05231]
    rotation_cam_to_ego: [[0.0, 0.039608610093, -0.999215271104], [1.0, 0.0, 0.0], [0.0, -0.999215271104, -0.039608610093]]
    translation_cam_to_ego_m: [-1.00, 0.0, 1.65]
