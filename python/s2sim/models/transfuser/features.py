"""TransFuser's inputs from an AgentInput, as NAVSIM's ``TransfuserFeatureBuilder`` makes them.

* camera (3, 256, 1024) float32 in [0, 1]: ``l0[28:-28, 416:-416] | f0[28:-28] | r0[28:-28,
  416:-416]`` of the current frame (a 4096 x 1024 strip), resized to 1024 x 256 with OpenCV's
  INTER_LINEAR, divided by 255, no mean/std normalisation;
* lidar (1, 256, 256) float32: points of the current frame with 0.2 < z < 100 m, binned by
  ``np.histogramdd`` over ``linspace(-32, 32, 257)`` in x (axis 1) and y (axis 2), clipped at 5
  and divided by 5;
* status (8,) float32: driving command (4), velocity (2), acceleration (2) of the current frame.

s2sim can render the first two itself (targets ``transfuser_camera`` and ``lidar_histogram``,
docs/sensors.md, built by the same rules in C++); when they are in ``agent_input.targets`` they
are used, otherwise they are built here from the raw cameras and cloud. Only numpy is used.
"""

from __future__ import annotations

import numpy as np

from s2sim.agent import AgentInput

CAMERA_SHAPE = (256, 1024, 3)
LIDAR_SHAPE = (256, 256)
SOURCE_IMAGE_SHAPE = (1080, 1920, 3)
MAX_HEIGHT_LIDAR_M = 100.0
LIDAR_SPLIT_HEIGHT_M = 0.2
HIST_MAX_PER_PIXEL = 5.0
LIDAR_RANGE_M = 32.0
PIXELS_PER_METER = 4


def _image(agent_input: AgentInput, name: str) -> np.ndarray:
    image = getattr(agent_input.cameras[-1], name).image
    if image is None:
        raise ValueError(f"TransFuser needs {name} at the current frame (frame 3), which the observation lacks")
    image = np.asarray(image)
    if image.shape != SOURCE_IMAGE_SHAPE or image.dtype != np.uint8:
        raise ValueError(f"TransFuser's stitching needs {name} as 1080 x 1920 x 3 uint8, got {image.shape} {image.dtype}")
    return image


def downscale_by_4_linear(image: np.ndarray) -> np.ndarray:
    """OpenCV's INTER_LINEAR resize of a uint8 image to exactly a quarter of each side.

    With the half-pixel mapping ``src = 4 * dst + 1.5`` every output pixel is the mean of the 2 x 2
    pixels at rows/columns 4k+1 and 4k+2, which OpenCV's fixed-point path rounds half up.
    """
    if image.shape[0] % 4 or image.shape[1] % 4:
        raise ValueError(f"downscale_by_4_linear: {image.shape[:2]} is not divisible by 4")
    rows = image[1::4].astype(np.uint32) + image[2::4]
    quads = rows[:, 1::4] + rows[:, 2::4]
    return ((quads + 2) // 4).astype(np.uint8)


def stitched_camera(agent_input: AgentInput) -> np.ndarray:
    """The (256, 1024, 3) uint8 stitched l0 | f0 | r0 image of the current frame."""
    l0 = _image(agent_input, "cam_l0")[28:-28, 416:-416]
    f0 = _image(agent_input, "cam_f0")[28:-28]
    r0 = _image(agent_input, "cam_r0")[28:-28, 416:-416]
    return downscale_by_4_linear(np.concatenate([l0, f0, r0], axis=1))


def lidar_histogram(lidar_pc: np.ndarray) -> np.ndarray:
    """The (256, 256) float32 histogram of a (6, N) cloud (rows x, y, z, ...), [x bin][y bin]."""
    cloud = np.asarray(lidar_pc, dtype=np.float32)
    if cloud.ndim != 2 or cloud.shape[0] < 3:
        raise ValueError(f"lidar_pc: expected (6, N), got shape {cloud.shape}")
    points = cloud[:3].T
    points = points[points[:, 2] < MAX_HEIGHT_LIDAR_M]
    # NAVSIM compares the float32 z with a Python float: numpy does it in float32.
    above = points[points[:, 2] > np.float32(LIDAR_SPLIT_HEIGHT_M)]
    edges = np.linspace(-LIDAR_RANGE_M, LIDAR_RANGE_M, int(2 * LIDAR_RANGE_M) * PIXELS_PER_METER + 1)
    hist = np.histogramdd(above[:, :2], bins=(edges, edges))[0]
    return (np.minimum(hist, HIST_MAX_PER_PIXEL) / HIST_MAX_PER_PIXEL).astype(np.float32)


def _target(agent_input: AgentInput, name: str, shape: tuple[int, ...]) -> np.ndarray | None:
    value = agent_input.targets.get(name)
    if value is None:
        return None
    array = np.asarray(value)
    if array.shape != shape:
        raise ValueError(f"target {name}: expected shape {shape}, got {array.shape}")
    return array


def camera_uint8(agent_input: AgentInput) -> np.ndarray:
    """The simulator's ``transfuser_camera`` target if present, else the stitch of the cameras."""
    target = _target(agent_input, "transfuser_camera", CAMERA_SHAPE)
    return target.astype(np.uint8) if target is not None else stitched_camera(agent_input)


def lidar_feature(agent_input: AgentInput) -> np.ndarray:
    """(256, 256) float32: the ``lidar_histogram`` target if present, else built from the cloud."""
    target = _target(agent_input, "lidar_histogram", LIDAR_SHAPE)
    if target is not None:
        return target.astype(np.float32)
    cloud = agent_input.lidars[-1].lidar_pc
    if cloud is None:
        raise ValueError("TransFuser needs lidar_pc at the current frame (frame 3), which the observation lacks")
    return lidar_histogram(cloud)


def ego_status_vector(agent_input: AgentInput) -> np.ndarray:
    """(8,) float32 velocity, acceleration, command: s2sim's ``ego_status`` (Ego-MLP order)."""
    if not agent_input.ego_statuses:
        raise ValueError("AgentInput has no ego_statuses")
    now = agent_input.ego_statuses[-1]
    parts = [np.asarray(v, dtype=np.float32).reshape(-1) for v in (now.ego_velocity, now.ego_acceleration, now.driving_command)]
    if [p.shape[0] for p in parts] != [2, 2, 4]:
        raise ValueError(f"EgoStatus: expected 2 + 2 + 4 values, got {[p.shape[0] for p in parts]}")
    return np.concatenate(parts)


def transfuser_features(agent_input: AgentInput) -> dict[str, np.ndarray]:
    """NAVSIM's feature dict: ``camera_feature``, ``lidar_feature``, ``status_feature``."""
    status = ego_status_vector(agent_input)
    return {
        "camera_feature": np.ascontiguousarray(camera_uint8(agent_input).transpose(2, 0, 1), dtype=np.float32) / 255.0,
        "lidar_feature": lidar_feature(agent_input)[None],
        "status_feature": np.concatenate([status[4:8], status[0:4]]),
    }


def sample_inputs(agent_input: AgentInput) -> dict[str, np.ndarray]:
    """The sample format's input arrays (docs/models.md) for one observation."""
    return {
        "transfuser_camera": camera_uint8(agent_input),
        "lidar_histogram": lidar_feature(agent_input),
        "ego_status": ego_status_vector(agent_input),
    }
