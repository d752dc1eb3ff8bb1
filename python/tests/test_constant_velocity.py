"""The constant-velocity example must equal s2sim's built-in to the last bit.

The expected values are computed independently of the agent, with struct round trips for the
float32 roundings, following policy/src/builtin_constant_velocity.cpp line by line.
"""

from __future__ import annotations

import math
import struct

import numpy as np
import pytest

from conftest import make_input
from s2sim import protocol
from s2sim.examples.constant_velocity import ConstantVelocityAgent


def f32(value: float) -> float:
    """Rounds a float64 to the nearest float32 (static_cast<float>)."""
    return struct.unpack("<f", struct.pack("<f", value))[0]


def builtin_xs(vx: float, vy: float, num_poses: int = 8, interval: float = 0.5) -> list[float]:
    """The C++ built-in: float32 velocity, float32 sum of squares, float64 sqrt and distances.

    Python's float64 product of two float32 values is exact and the sum of two float32 values
    rounded once to float32 equals the float32 sum (53 >= 2 * 24 + 2), so this is the C++
    float arithmetic.
    """
    fx, fy = f32(vx), f32(vy)
    squared = f32(f32(fx * fx) + f32(fy * fy))
    speed = math.sqrt(squared)
    return [f32((i + 1) * interval * speed) for i in range(num_poses)]


VELOCITIES = [(3.0, 0.5), (13.37, -0.21), (0.1, 0.2), (29.999, 1e-3), (0.0, 0.0), (-2.5, 7.0)]


@pytest.mark.parametrize("vx, vy", VELOCITIES)
def test_single_matches_builtin(vx: float, vy: float) -> None:
    agent = ConstantVelocityAgent()
    trajectory = agent.compute_trajectory(make_input(vx, vy))
    result = protocol.encode_result(trajectory)
    assert [p[0] for p in result["poses"]] == builtin_xs(vx, vy)
    assert all(p[1] == 0.0 and p[2] == 0.0 for p in result["poses"])
    assert trajectory.poses.dtype == np.float32 and result["interval_s"] == 0.5


def test_known_values() -> None:
    # sqrt(9.25) = 3.0413812651491097; half of it, 1.5206906325745548, rounds to float32 as below.
    xs = [p[0] for p in protocol.encode_result(
        ConstantVelocityAgent().compute_trajectory(make_input(3.0, 0.5)))["poses"]]
    assert xs[0] == 1.520690679550171
    assert xs[7] == 12.165525436401367  # 4 * sqrt(9.25) = 12.165525060596439
    assert xs[0] != 0.5 * math.sqrt(9.25)  # the float32 rounding is really applied


def test_float32_speed_differs_from_float64_speed() -> None:
    # For 13.37 m/s the float32 squared speed changes the result: a float64-only port fails.
    naive = [f32((i + 1) * 0.5 * math.hypot(13.37, -0.21)) for i in range(8)]
    assert builtin_xs(13.37, -0.21) != naive
    got = ConstantVelocityAgent().compute_trajectory(make_input(13.37, -0.21)).poses[:, 0]
    assert got.tolist() == builtin_xs(13.37, -0.21)


def test_batched_equals_single_and_builtin() -> None:
    agent = ConstantVelocityAgent(num_poses="10", interval="0.3")
    inputs = [make_input(vx, vy) for vx, vy in VELOCITIES]
    batched = agent.compute_trajectories(inputs)
    assert len(batched) == len(VELOCITIES)
    for (vx, vy), trajectory, agent_input in zip(VELOCITIES, batched, inputs):
        single = agent.compute_trajectory(agent_input)
        np.testing.assert_array_equal(trajectory.poses, single.poses)
        assert trajectory.poses[:, 0].tolist() == builtin_xs(vx, vy, 10, 0.3)
        assert trajectory.trajectory_sampling.num_poses == 10
        assert trajectory.trajectory_sampling.interval_length == 0.3


def test_string_config_and_its_errors() -> None:
    agent = ConstantVelocityAgent(num_poses="8", interval="0.5")
    assert agent.trajectory_sampling.num_poses == 8
    assert agent.trajectory_sampling.interval_length == 0.5
    assert agent.max_batch() == 32 and agent.name() == "constant_velocity"
    assert agent.get_sensor_config().targets == []
    with pytest.raises(ValueError, match=r"num_poses: expected an integer in 1\.\.80, got '0'"):
        ConstantVelocityAgent(num_poses="0")
    with pytest.raises(ValueError, match=r"interval: expected a number in 0\.01\.\.10\.0"):
        ConstantVelocityAgent(interval="fast")
    with pytest.raises(TypeError, match="unknown config key.*checkpoint"):
        ConstantVelocityAgent(checkpoint="/x")
