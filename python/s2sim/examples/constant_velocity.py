"""The constant-velocity policy, bit for bit the same as s2sim's built-in ``constant_velocity``.

It drives straight ahead at the current speed. Its point is to be exact: a remote run of this
agent must score identically to ``--policy constant_velocity`` (policy/src/
builtin_constant_velocity.cpp), which checks the whole path (observation -> wire -> agent ->
wire -> scoring) for rounding slips. So the arithmetic copies NAVSIM's and the C++ exactly:
the velocity as float32, the squared speed summed in float32, the square root and the pose
distances in float64, and each distance rounded to float32 (NAVSIM's pose array dtype).

    python3 -m s2sim.serve s2sim.examples.constant_velocity:ConstantVelocityAgent \
        --address unix:/tmp/cv.sock --config num_poses=8 interval=0.5
"""

from __future__ import annotations

from typing import Any, Union

import numpy as np

from s2sim.agent import AbstractAgent, AgentInput, SensorConfig, Trajectory, TrajectorySampling


def _integer(name: str, value: Union[str, int], lo: int, hi: int) -> int:
    """A config integer (the hello's config values are strings)."""
    try:
        number = int(value) if not isinstance(value, bool) else None
    except ValueError:
        number = None
    if number is None or not lo <= number <= hi:
        raise ValueError(f"{name}: expected an integer in {lo}..{hi}, got {value!r}")
    return number


def _number(name: str, value: Union[str, float], lo: float, hi: float) -> float:
    """A config number (string or float)."""
    try:
        number = float(value) if not isinstance(value, bool) else None
    except ValueError:
        number = None
    if number is None or not lo <= number <= hi:
        raise ValueError(f"{name}: expected a number in {lo}..{hi}, got {value!r}")
    return number


def constant_velocity_poses(velocity: np.ndarray, num_poses: int, interval: float) -> np.ndarray:
    """The (num_poses, 3) float32 poses for one current velocity (vx, vy).

    ``x_i = (i + 1) * interval * speed`` is evaluated left to right in float64, as the C++ does;
    numpy's elementwise float64 products are the same IEEE operations.
    """
    vx = np.float32(velocity[0])
    vy = np.float32(velocity[1])
    squared = np.float32(vx * vx + vy * vy)  # float32 arithmetic throughout
    speed = np.sqrt(np.float64(squared))
    steps = np.arange(1, num_poses + 1, dtype=np.float64)
    poses = np.zeros((num_poses, 3), dtype=np.float32)
    poses[:, 0] = (steps * interval) * speed  # float64, rounded to float32 on assignment
    return poses


class ConstantVelocityAgent(AbstractAgent):
    """Straight ahead at the current speed; needs no sensors; cheap, so batches of 32."""

    def __init__(self, num_poses: Union[str, int] = 8, interval: Union[str, float] = 0.5,
                 **unknown: Any) -> None:
        if unknown:
            raise TypeError(f"ConstantVelocityAgent: unknown config key(s) "
                            f"{', '.join(sorted(unknown))} (known: num_poses, interval)")
        self._num_poses = _integer("num_poses", num_poses, 1, 80)
        self._interval = _number("interval", interval, 0.01, 10.0)
        super().__init__(TrajectorySampling(num_poses=self._num_poses,
                                            interval_length=self._interval))

    def name(self) -> str:
        return "constant_velocity"

    def get_sensor_config(self) -> SensorConfig:
        return SensorConfig.build_no_sensors()

    def max_batch(self) -> int:
        return 32

    def compute_trajectory(self, agent_input: AgentInput) -> Trajectory:
        poses = constant_velocity_poses(agent_input.ego_statuses[-1].ego_velocity,
                                        self._num_poses, self._interval)
        return Trajectory(poses=poses, trajectory_sampling=self.trajectory_sampling)

    def compute_trajectories(self, agent_inputs: list[AgentInput]) -> list[Trajectory]:
        """All observations at once: one (B, 2) float32 velocity array, one broadcast product."""
        velocities = np.array([a.ego_statuses[-1].ego_velocity for a in agent_inputs],
                              dtype=np.float32).reshape(-1, 2)
        squared = velocities[:, 0] * velocities[:, 0] + velocities[:, 1] * velocities[:, 1]
        speeds = np.sqrt(squared.astype(np.float64))
        steps = np.arange(1, self._num_poses + 1, dtype=np.float64) * self._interval
        xs = (steps[None, :] * speeds[:, None]).astype(np.float32)
        trajectories: list[Trajectory] = []
        for row in xs:
            poses = np.zeros((self._num_poses, 3), dtype=np.float32)
            poses[:, 0] = row
            trajectories.append(Trajectory(poses=poses,
                                           trajectory_sampling=self.trajectory_sampling))
        return trajectories
