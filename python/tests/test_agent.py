"""The NAVSIM-shaped types: SensorConfig selections and the default batching."""

from __future__ import annotations

import numpy as np
import pytest

from conftest import make_input
from s2sim.agent import (
    AbstractAgent,
    AgentInput,
    SensorConfig,
    Trajectory,
    TrajectorySampling,
)


def test_build_all_sensors_and_frame_lists() -> None:
    every = SensorConfig.build_all_sensors()
    assert every.camera_frames("cam_b0") == [0, 1, 2, 3] and every.lidar_frames() == [0, 1, 2, 3]
    current = SensorConfig.build_all_sensors(include=[3])
    assert current.cam_l2 == [3] and current.lidar_pc == [3]
    current.cam_l2.append(0)  # each sensor got its own list
    assert current.cam_r0 == [3]
    none = SensorConfig.build_no_sensors()
    assert none.camera_frames("cam_f0") == [] and none.lidar_frames() == [] and none.targets == []
    assert SensorConfig(cam_f0=[3, 1, 3]).camera_frames("cam_f0") == [1, 3]
    with pytest.raises(ValueError, match="cam_f0: frame 4"):
        SensorConfig(cam_f0=[4]).camera_frames("cam_f0")
    with pytest.raises(ValueError, match="unknown camera 'cam_x'"):
        SensorConfig().camera_frames("cam_x")


class Picky(AbstractAgent):
    """Fails on one token, to check that the default batch loop isolates failures."""

    def name(self) -> str:
        return "picky"

    def get_sensor_config(self) -> SensorConfig:
        return SensorConfig()

    def compute_trajectory(self, agent_input: AgentInput) -> Trajectory:
        if agent_input.token == "bad":
            raise KeyError("bad")
        return Trajectory(np.full((8, 3), agent_input.timestamp_us, dtype=np.float32))


def test_defaults_and_batch_loop() -> None:
    agent = Picky()
    assert agent.trajectory_sampling == TrajectorySampling(8, 0.5)
    assert agent.max_batch() == 1 and agent.privileged_inputs() == [] and agent.checkpoint() is None
    inputs = [make_input(token="ok"), make_input(token="bad"), make_input(token="ok")]
    inputs[2].timestamp_us = 7
    first, failed, third = agent.compute_trajectories(inputs)
    assert isinstance(failed, KeyError)
    assert first.poses[0, 0] == np.float32(1_700_000_000_123_456) and third.poses[0, 0] == 7.0
