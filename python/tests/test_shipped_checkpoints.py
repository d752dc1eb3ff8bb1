"""The trained checkpoints shipped in policy/checkpoints/: intact, labelled with their training
data, and driving like a model trained on navtrain (a random one plans nowhere near these)."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np

from conftest import make_input
from s2sim.agent import AgentInput
from s2sim.checkpoint import load_checkpoint
from s2sim.models.ego_status_mlp import EgoStatusMLPAgent
from s2sim.models.transfuser.agent import TransfuserAgent

SHIPPED = Path(__file__).parents[2] / "policy" / "checkpoints"
NAVTRAIN_HASH = "57d385f0b2ef7c4a608a5410aeb88fe45e2008b6734618511718637887130c5a"
TRANSFUSER_MINI_SHA256 = "afbba361959011d1"


def steady_input(speed_mps: float, command: int, with_sensors: bool = False) -> AgentInput:
    """An input at a steady speed with one driving command for every history frame."""
    agent_input = make_input(vx=speed_mps, vy=0.0, with_sensors=with_sensors)
    for status in agent_input.ego_statuses:
        status.driving_command[:] = 0.0
        status.driving_command[command] = 1.0
        status.ego_acceleration[:] = 0.0
    return agent_input


def plan(agent: EgoStatusMLPAgent, speed_mps: float, command: int) -> np.ndarray:
    return agent.compute_trajectory(steady_input(speed_mps, command)).poses


def test_ego_mlp_navtrain_is_the_recorded_training_run() -> None:
    folder = SHIPPED / "ego_mlp_navtrain"
    _, config, checkpoint = load_checkpoint(folder)  # checks model.pt against sha256
    assert checkpoint.sha256.startswith("600cd7010bfbe957")
    assert config["trained"] is True
    training = config["training"]
    assert (training["split_hash"], training["samples"], training["steps"]) == (NAVTRAIN_HASH, 100000, 31240)
    summary = json.loads((folder / "summary.json").read_text())
    assert summary["checkpoint_sha256"] == checkpoint.sha256


def test_ego_mlp_navtrain_follows_speed_and_command() -> None:
    agent = EgoStatusMLPAgent(checkpoint=str(SHIPPED / "ego_mlp_navtrain"))
    straight = plan(agent, 10.0, command=1)
    assert 4.5 < straight[0, 0] < 5.5  # 0.5 s at 10 m/s
    assert 35.0 < straight[-1, 0] < 45.0 and abs(straight[-1, 1]) < 1.5  # 4 s on, in its lane
    left = plan(agent, 10.0, command=0)
    assert left[-1, 1] > 3.0 and left[-1, 2] > 0.3  # turns left
    assert plan(agent, 5.0, command=1)[-1, 0] < straight[-1, 0] - 10.0


def test_transfuser_mini_navtrain_is_the_recorded_training_run() -> None:
    folder = SHIPPED / "transfuser_mini_navtrain"
    _, config, checkpoint = load_checkpoint(folder)
    assert checkpoint.sha256.startswith(TRANSFUSER_MINI_SHA256)
    assert (config["model"], config["size"], config["trained"]) == ("transfuser", "mini", True)
    training = config["training"]
    assert (training["split_hash"], training["every"], training["samples"], training["steps"]) == (
        NAVTRAIN_HASH, 3, 33334, 4000)
    summary = json.loads((folder / "summary.json").read_text())
    assert summary["checkpoint_sha256"] == checkpoint.sha256


def test_transfuser_mini_navtrain_follows_its_speed_on_a_blank_scene() -> None:
    """A grey camera and an empty LiDAR leave the ego status: the plan keeps the speed it is
    given (an untrained network's poses do not depend on it)."""
    agent = TransfuserAgent(checkpoint=str(SHIPPED / "transfuser_mini_navtrain"))

    def blank_plan(speed_mps: float) -> np.ndarray:
        agent_input = steady_input(speed_mps, command=1, with_sensors=True)
        agent_input.targets["transfuser_camera"][:] = 128
        agent_input.targets["lidar_histogram"][:] = 0.0
        return agent.compute_trajectory(agent_input).poses

    stopped, slow, fast = blank_plan(0.0), blank_plan(5.0), blank_plan(10.0)
    assert abs(stopped[-1, 0]) < 3.0
    assert 2.0 < slow[0, 0] < 3.2 and 4.2 < fast[0, 0] < 5.8  # 0.5 s at 5 and 10 m/s
    assert fast[-1, 0] > slow[-1, 0] + 10.0 and abs(fast[-1, 1]) < 2.0
