"""Policy-side types of the s2sim remote-policy protocol, shaped like NAVSIM's.

A NAVSIM agent (``AbstractAgent``, ``AgentInput``, ``EgoStatus``, ``Cameras``, ``Lidar``,
``SensorConfig``, ``Trajectory``) ports to s2sim by changing imports: the names, fields and
array layouts are NAVSIM's, so model code written against NAVSIM runs unchanged. s2sim's extras
(learning targets rendered by the simulator, privileged objects and map, the checkpoint the
manifest records) are optional fields that NAVSIM code simply does not touch.

Only the standard library and numpy are used here: model modules import these types without
pulling in the wire format or torch.
"""

from __future__ import annotations

import abc
from dataclasses import dataclass, field, fields
from typing import Any, Optional, Union

import numpy as np

#: NAVSIM's camera names, in s2sim's wire order (S2simCamera order in plugin_abi.h).
CAMERA_NAMES: tuple[str, ...] = (
    "cam_f0",
    "cam_l0",
    "cam_l1",
    "cam_l2",
    "cam_r0",
    "cam_r1",
    "cam_r2",
    "cam_b0",
)

#: History frames: 0..3 are t = -1.5, -1.0, -0.5, 0.0 s; 3 is now.
NUM_HISTORY_FRAMES: int = 4
ALL_FRAMES: tuple[int, ...] = (0, 1, 2, 3)

#: Names a policy may put in ``SensorConfig.targets`` (the hello's ``sensors.targets``).
TARGET_NAMES: tuple[str, ...] = ("bev_semantic", "agents", "transfuser_camera", "lidar_histogram")

#: Names a policy may return from ``AbstractAgent.privileged_inputs``.
PRIVILEGED_INPUTS: tuple[str, ...] = ("privileged_objects", "privileged_map")

FrameSelection = Union[bool, list[int]]


@dataclass
class EgoStatus:
    """NAVSIM's EgoStatus of one history frame (float32 arrays, like NAVSIM stores them).

    ``ego_pose`` is relative to the CURRENT rear axle (the last frame's is zero); velocity and
    acceleration are in that frame's own ego frame.
    """

    ego_pose: np.ndarray  # (3,) x, y, heading
    ego_velocity: np.ndarray  # (2,)
    ego_acceleration: np.ndarray  # (2,)
    driving_command: np.ndarray  # (4,) one-hot left, straight, right, unknown


@dataclass
class Camera:
    """NAVSIM's Camera; every field is None when the camera was not asked for at that frame."""

    image: Optional[np.ndarray] = None  # (H, W, 3) uint8
    sensor2lidar_rotation: Optional[np.ndarray] = None  # (3, 3), camera -> ego of that frame
    sensor2lidar_translation: Optional[np.ndarray] = None  # (3,)
    intrinsics: Optional[np.ndarray] = None  # (3, 3)
    distortion: Optional[np.ndarray] = None  # (5,) k1, k2, p1, p2, k3


@dataclass
class Cameras:
    """NAVSIM's Cameras: the eight cameras of one history frame."""

    cam_f0: Camera = field(default_factory=Camera)
    cam_l0: Camera = field(default_factory=Camera)
    cam_l1: Camera = field(default_factory=Camera)
    cam_l2: Camera = field(default_factory=Camera)
    cam_r0: Camera = field(default_factory=Camera)
    cam_r1: Camera = field(default_factory=Camera)
    cam_r2: Camera = field(default_factory=Camera)
    cam_b0: Camera = field(default_factory=Camera)


@dataclass
class Lidar:
    """NAVSIM's Lidar: the merged cloud of one frame, in that frame's ego frame."""

    lidar_pc: Optional[np.ndarray] = None  # (6, N) float32: x, y, z, intensity, ring, lidar_id


@dataclass
class ObjectBox:
    """A privileged object (ground truth), in the current rear-axle frame."""

    token: str
    type: int  # S2simObjectType: 0 vehicle, 1 pedestrian, 2 bicycle, 3 cone, 4 barrier, ...
    x: float
    y: float
    heading: float
    length: float
    width: float
    vx: float
    vy: float


@dataclass
class PrivilegedMap:
    """The route's centreline and red-light stop points, in the current rear-axle frame."""

    centerline_xy: np.ndarray  # (N, 2) float64
    centerline_speed_limit_mps: np.ndarray  # (N,) float64, 0 = unknown
    red_light_stop_xy: np.ndarray  # (M, 2) float64


@dataclass
class AgentInput:
    """NAVSIM's AgentInput plus s2sim's extras (targets, privileged data, scene identity).

    ``targets`` holds only what the policy asked for: ``bev_semantic`` (128, 256) uint8,
    ``agent_states`` (30, 5) float32 and ``agent_labels`` (30,) uint8 and ``num_agents`` (0-d
    int64) for ``agents``, ``transfuser_camera`` (256, 1024, 3) uint8, ``lidar_histogram``
    (256, 256) float32.
    """

    ego_statuses: list[EgoStatus]  # 4, oldest first
    cameras: list[Cameras]  # 4, one per history frame
    lidars: list[Lidar]  # 4
    token: str = ""
    timestamp_us: int = 0
    targets: dict[str, np.ndarray] = field(default_factory=dict)
    objects: Optional[list[ObjectBox]] = None
    map: Optional[PrivilegedMap] = None


def _frames_of(selection: FrameSelection, name: str) -> list[int]:
    """NAVSIM's per-sensor selection (True = all four frames) as a sorted list of frames."""
    if isinstance(selection, bool):
        return list(ALL_FRAMES) if selection else []
    if not isinstance(selection, (list, tuple)):
        raise ValueError(f"SensorConfig.{name}: expected a bool or a list of frames")
    frames: set[int] = set()
    for frame in selection:
        if isinstance(frame, bool) or not isinstance(frame, int) or not 0 <= frame < NUM_HISTORY_FRAMES:
            raise ValueError(f"SensorConfig.{name}: frame {frame!r} is not an int in 0..3")
        frames.add(frame)
    return sorted(frames)


@dataclass
class SensorConfig:
    """NAVSIM's SensorConfig: per sensor, True (all four frames), False (none) or frames 0..3.

    ``targets`` are s2sim's rendered learning targets (see ``TARGET_NAMES``).
    """

    cam_f0: FrameSelection = False
    cam_l0: FrameSelection = False
    cam_l1: FrameSelection = False
    cam_l2: FrameSelection = False
    cam_r0: FrameSelection = False
    cam_r1: FrameSelection = False
    cam_r2: FrameSelection = False
    cam_b0: FrameSelection = False
    lidar_pc: FrameSelection = False
    targets: list[str] = field(default_factory=list)

    @classmethod
    def build_all_sensors(cls, include: FrameSelection = True) -> "SensorConfig":
        """Every camera and the LiDAR at ``include`` (NAVSIM's helper of the same name)."""
        kwargs: dict[str, Any] = {
            f.name: (list(include) if isinstance(include, list) else include)
            for f in fields(cls)
            if f.name != "targets"
        }
        return cls(**kwargs)

    @classmethod
    def build_no_sensors(cls) -> "SensorConfig":
        """No sensors: an ego-status-only policy."""
        return cls()

    def camera_frames(self, camera: str) -> list[int]:
        """The frames at which ``camera`` is rendered (validated)."""
        if camera not in CAMERA_NAMES:
            raise ValueError(f"SensorConfig: unknown camera {camera!r}")
        return _frames_of(getattr(self, camera), camera)

    def lidar_frames(self) -> list[int]:
        """The frames at which the LiDAR cloud is sent (validated)."""
        return _frames_of(self.lidar_pc, "lidar_pc")


@dataclass
class TrajectorySampling:
    """How the returned trajectory is sampled: pose i at t = (i + 1) * interval_length."""

    num_poses: int = 8
    interval_length: float = 0.5


@dataclass
class Trajectory:
    """NAVSIM's Trajectory in the current rear-axle frame, plus optional auxiliary outputs.

    ``aux`` may hold ``bev_semantic`` ((128, 256) uint8) and ``boxes`` ((K, 5) x, y, heading,
    length, width), which s2sim draws into replays.
    """

    poses: np.ndarray  # (num_poses, 3) x, y, heading
    trajectory_sampling: TrajectorySampling = field(default_factory=TrajectorySampling)
    aux: dict[str, Any] = field(default_factory=dict)


@dataclass
class Checkpoint:
    """What the weights are: s2sim records path and SHA-256 (64 hex digits) in its manifest."""

    path: str
    sha256: str


class AbstractAgent(abc.ABC):
    """NAVSIM's AbstractAgent, served by ``s2sim.serve``.

    Beyond NAVSIM: ``privileged_inputs`` (ground-truth objects / map), ``max_batch`` with a
    batched ``compute_trajectories`` (the server hands a whole ``plan`` request to it), and
    ``checkpoint`` (recorded in the run's manifest).
    """

    def __init__(self, trajectory_sampling: TrajectorySampling = TrajectorySampling()) -> None:
        self._trajectory_sampling = trajectory_sampling

    @property
    def trajectory_sampling(self) -> TrajectorySampling:
        """The sampling the agent's trajectories use (sent in the server's hello)."""
        return self._trajectory_sampling

    @abc.abstractmethod
    def name(self) -> str:
        """The policy's name, shown in s2sim's tables and manifest."""

    def initialize(self) -> None:
        """Called once before the first plan (load weights here). Default: nothing."""

    @abc.abstractmethod
    def get_sensor_config(self) -> SensorConfig:
        """The cameras, LiDAR frames and targets s2sim must render for every observation."""

    def privileged_inputs(self) -> list[str]:
        """Privileged data to receive: any of ``PRIVILEGED_INPUTS``. Default: none."""
        return []

    def max_batch(self) -> int:
        """The most observations one request may carry (1..1024). Default 1."""
        return 1

    def checkpoint(self) -> Optional[Checkpoint]:
        """The weights' path and SHA-256, or None for a policy without weights."""
        return None

    @abc.abstractmethod
    def compute_trajectory(self, agent_input: AgentInput) -> Trajectory:
        """Plan for one observation."""

    def compute_trajectories(self, agent_inputs: list[AgentInput]) -> list[Trajectory]:
        """Plan for a batch, one result per input in order.

        An element may be an ``Exception`` instead of a Trajectory: that observation alone
        fails (s2sim marks its scene invalid). A batched model overrides this; the default
        loops over ``compute_trajectory`` and turns each raised exception into such an element,
        so one bad observation does not fail its batch-mates.
        """
        results: list[Any] = []
        for agent_input in agent_inputs:
            try:
                results.append(self.compute_trajectory(agent_input))
            except Exception as error:  # noqa: BLE001 - reported per observation
                results.append(error)
        return results
