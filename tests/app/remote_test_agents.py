"""Policy servers that fail on purpose, for tests/app/remote_eval_cli_test.cpp.

Each is the exact constant-velocity agent (so a run that recovers scores like the built-in) that
breaks its own process at a moment chosen through the environment, which s2sim's started server
inherits. The environment, unlike the server command, is not part of the run's manifest, so a
run can be resumed with the failure switched off.
"""

from __future__ import annotations

import os
import signal
import time
from pathlib import Path

from s2sim.agent import AgentInput, Trajectory
from s2sim.examples.constant_velocity import ConstantVelocityAgent


class _Saboteur(ConstantVelocityAgent):
    def max_batch(self) -> int:
        return 1  # one scene per request, so "the N-th request" is one scene

    def compute_trajectories(self, agent_inputs: list[AgentInput]) -> list[Trajectory]:
        for agent_input in agent_inputs:
            self.sabotage(agent_input)
        return super().compute_trajectories(agent_inputs)

    def sabotage(self, agent_input: AgentInput) -> None:
        raise NotImplementedError


class KillOnceAgent(_Saboteur):
    """SIGKILLs itself on the first plan if S2SIM_TEST_MARKER names a file that does not exist yet
    (creating it first, so the restarted server behaves)."""

    def sabotage(self, agent_input: AgentInput) -> None:
        marker = os.environ.get("S2SIM_TEST_MARKER")
        if marker and not Path(marker).exists():
            Path(marker).touch()
            os.kill(os.getpid(), signal.SIGKILL)


class KillOnTokenAgent(_Saboteur):
    """SIGKILLs itself whenever it is asked to plan the scene S2SIM_TEST_KILL_TOKEN."""

    def sabotage(self, agent_input: AgentInput) -> None:
        if agent_input.token == os.environ.get("S2SIM_TEST_KILL_TOKEN", "-"):
            os.kill(os.getpid(), signal.SIGKILL)


class HangOnceAgent(_Saboteur):
    """Sleeps for an hour on the first plan if S2SIM_TEST_MARKER does not exist yet."""

    def sabotage(self, agent_input: AgentInput) -> None:
        marker = os.environ.get("S2SIM_TEST_MARKER")
        if marker and not Path(marker).exists():
            Path(marker).touch()
            time.sleep(3600)


class AuxAgent(ConstantVelocityAgent):
    """Constant velocity that also reports auxiliary outputs: one detected box 10 m ahead and a
    BEV prediction with its first 16 rows set to class 1."""

    def compute_trajectories(self, agent_inputs: list[AgentInput]) -> list[Trajectory]:
        import numpy as np

        trajectories = super().compute_trajectories(agent_inputs)
        for trajectory in trajectories:
            bev = np.zeros((128, 256), dtype=np.uint8)
            bev[:16, :] = 1
            trajectory.aux = {"boxes": [[10.0, 0.0, 0.0, 4.5, 2.0]], "bev_semantic": bev}
        return trajectories
