"""NAVSIM's Ego-Status MLP baseline (navsim/agents/ego_status_mlp_agent.py), as an s2sim agent.

The model sees only the current frame's ego status: velocity (2), acceleration (2) and the
driving command one-hot (4), in that order (not TransFuser's), and regresses the trajectory:
Linear(8, 512), ReLU, Linear(512, 512), ReLU, Linear(512, 512), ReLU, Linear(512, num_poses * 3),
reshaped to (num_poses, 3). With 8 poses that is 542,232 parameters. The layers live in
``_mlp`` as in NAVSIM, so a NAVSIM state dict (with its ``agent.`` prefix) loads unchanged.

Serve a checkpoint to s2sim (``--policy-config checkpoint=PATH`` reaches the agent through the
protocol hello)::

    agent = EgoStatusMLPAgent(checkpoint="path/to/ckpt")

Write a RANDOMLY INITIALISED, UNTRAINED checkpoint (for tests and demos only; it drives
nowhere sensible)::

    python3 -m s2sim.models.ego_status_mlp init --out DIR [--seed N]
"""

from __future__ import annotations

import argparse
import sys
from typing import Any, Optional, Sequence

import numpy as np
import torch
from torch import nn

from s2sim.agent import (
    AbstractAgent,
    AgentInput,
    Checkpoint,
    SensorConfig,
    Trajectory,
    TrajectorySampling,
)
from s2sim.checkpoint import CheckpointError, config_path_of, load_checkpoint, require, save_checkpoint

MODEL_NAME = "ego_status_mlp"
INPUT_DIM = 8
DEFAULT_HIDDEN_LAYER_DIM = 512  # navsim/planning/script/config/common/agent/ego_status_mlp_agent.yaml


class EgoStatusMLP(nn.Module):
    """NAVSIM's Ego-Status MLP: ``forward(ego_status [B, 8] float32) -> poses [B, num_poses, 3]``."""

    def __init__(self, num_poses: int = 8, hidden_layer_dim: int = DEFAULT_HIDDEN_LAYER_DIM) -> None:
        super().__init__()
        if num_poses < 1 or hidden_layer_dim < 1:
            raise ValueError(f"EgoStatusMLP: num_poses {num_poses} and hidden_layer_dim {hidden_layer_dim} must be >= 1")
        self.num_poses = num_poses
        self.hidden_layer_dim = hidden_layer_dim
        self._mlp = nn.Sequential(
            nn.Linear(INPUT_DIM, hidden_layer_dim),
            nn.ReLU(),
            nn.Linear(hidden_layer_dim, hidden_layer_dim),
            nn.ReLU(),
            nn.Linear(hidden_layer_dim, hidden_layer_dim),
            nn.ReLU(),
            nn.Linear(hidden_layer_dim, num_poses * 3),
        )

    def forward(self, ego_status: torch.Tensor) -> torch.Tensor:
        poses = self._mlp(ego_status.to(torch.float32))
        return poses.reshape(-1, self.num_poses, 3)

    def config(self, interval_length: float = 0.5) -> dict[str, Any]:
        """The checkpoint's config.json for this model."""
        return {
            "model": MODEL_NAME,
            "input_dim": INPUT_DIM,
            "hidden_layer_dim": self.hidden_layer_dim,
            "trajectory_sampling": {"num_poses": self.num_poses, "interval_length": interval_length},
        }


def ego_status_features(agent_input: AgentInput) -> np.ndarray:
    """The model's (8,) float32 input: NAVSIM's EgoStatusFeatureBuilder on the current frame."""
    if not agent_input.ego_statuses:
        raise ValueError("AgentInput has no ego_statuses")
    now = agent_input.ego_statuses[-1]
    parts = []
    for name, value in (
        ("ego_velocity", now.ego_velocity),
        ("ego_acceleration", now.ego_acceleration),
        ("driving_command", now.driving_command),
    ):
        array = np.asarray(value, dtype=np.float32).reshape(-1)
        expected = 4 if name == "driving_command" else 2
        if array.shape != (expected,):
            raise ValueError(f"EgoStatus.{name}: expected {expected} values, got shape {np.shape(value)}")
        parts.append(array)
    return np.concatenate(parts)


def model_from_checkpoint(path: str) -> tuple[EgoStatusMLP, TrajectorySampling, Checkpoint]:
    """Builds the model a checkpoint describes and loads its weights (eval mode)."""
    state_dict, config, checkpoint = load_checkpoint(path)
    config_path = config_path_of(path)
    if config["model"] != MODEL_NAME:
        raise CheckpointError(f"{config_path}: model is '{config['model']}', expected '{MODEL_NAME}'")
    input_dim = require(config, "input_dim", config_path, int)
    if input_dim != INPUT_DIM:
        raise CheckpointError(f"{config_path}: input_dim is {input_dim}, NAVSIM's Ego-Status MLP takes {INPUT_DIM}")
    hidden = require(config, "hidden_layer_dim", config_path, int)
    num_poses = config["trajectory_sampling"]["num_poses"]
    interval = float(config["trajectory_sampling"]["interval_length"])
    model = EgoStatusMLP(num_poses=num_poses, hidden_layer_dim=hidden)
    # NAVSIM's Lightning checkpoints prefix the agent's parameters with "agent.".
    state_dict = {(k[len("agent."):] if k.startswith("agent.") else k): v for k, v in state_dict.items()}
    try:
        model.load_state_dict(state_dict)
    except RuntimeError as error:
        raise CheckpointError(f"{checkpoint.path}: weights do not fit the config: {error}") from error
    model.eval()
    return model, TrajectorySampling(num_poses=num_poses, interval_length=interval), checkpoint


class EgoStatusMLPAgent(AbstractAgent):
    """Serves an Ego-Status MLP checkpoint: no sensors, batches of up to 64 in one forward.

    Config (string values, as s2sim's ``--policy-config`` sends them): ``checkpoint=PATH`` (a
    checkpoint folder or its model.pt; required).
    """

    def __init__(self, checkpoint: Optional[str] = None, **config: Any) -> None:
        if isinstance(checkpoint, dict):  # the hello's whole config map, passed positionally
            config = {**checkpoint, **config}
            checkpoint = config.pop("checkpoint", None)
        if config:
            raise ValueError(f"ego_status_mlp: unknown config key(s) {sorted(config)} (known: checkpoint)")
        if not checkpoint:
            raise ValueError("ego_status_mlp: needs checkpoint=PATH (a checkpoint folder or its model.pt)")
        torch.set_num_threads(1)
        self._model, sampling, self._checkpoint = model_from_checkpoint(str(checkpoint))
        super().__init__(trajectory_sampling=sampling)

    def name(self) -> str:
        return MODEL_NAME

    def get_sensor_config(self) -> SensorConfig:
        return SensorConfig.build_no_sensors()

    def max_batch(self) -> int:
        return 64

    def checkpoint(self) -> Optional[Checkpoint]:
        return self._checkpoint

    @property
    def model(self) -> EgoStatusMLP:
        return self._model

    def _forward(self, features: np.ndarray) -> np.ndarray:
        with torch.no_grad():
            return self._model(torch.from_numpy(features)).numpy()

    def compute_trajectory(self, agent_input: AgentInput) -> Trajectory:
        poses = self._forward(ego_status_features(agent_input)[None, :])[0]
        return Trajectory(poses=poses, trajectory_sampling=self.trajectory_sampling)

    def compute_trajectories(self, agent_inputs: list[AgentInput]) -> list[Trajectory]:
        """One forward for the whole batch; an input that cannot be featurised fails alone."""
        results: list[Any] = [None] * len(agent_inputs)
        rows: list[np.ndarray] = []
        good: list[int] = []
        for i, agent_input in enumerate(agent_inputs):
            try:
                rows.append(ego_status_features(agent_input))
                good.append(i)
            except Exception as error:  # noqa: BLE001 - reported per observation
                results[i] = error
        if rows:
            poses = self._forward(np.stack(rows))
            for row, i in enumerate(good):
                results[i] = Trajectory(poses=poses[row], trajectory_sampling=self.trajectory_sampling)
        return results


class TrainableEgoStatusMLP(EgoStatusMLP):
    """The training contract (docs/models.md) on the same parameters and state-dict keys.

    ``forward(batch)`` reads the sample format's ``ego_status`` and returns ``{"trajectory"}``; a
    plain tensor still goes through ``EgoStatusMLP.forward`` (so tracing works unchanged).
    ``loss`` is NAVSIM's: L1 between the predicted and the human's poses.
    """

    def forward(self, batch: Any) -> Any:  # type: ignore[override]
        if isinstance(batch, torch.Tensor):
            return super().forward(batch)
        return {"trajectory": super().forward(batch["ego_status"])}

    def loss(self, batch: dict[str, torch.Tensor], out: dict[str, torch.Tensor]) -> dict[str, torch.Tensor]:
        l1 = torch.nn.functional.l1_loss(out["trajectory"], batch["trajectory"].float())
        return {"total": l1, "trajectory": l1}

    def checkpoint_config(self) -> dict[str, Any]:
        return self.config()


def build_model(config: dict[str, Any]) -> TrainableEgoStatusMLP:
    """A training config's model section: ``{"name": "ego_mlp", "hidden_layer_dim": 512, "num_poses": 8}``."""
    values = dict(config)
    values.pop("name", None)
    hidden = int(values.pop("hidden_layer_dim", DEFAULT_HIDDEN_LAYER_DIM))
    num_poses = int(values.pop("num_poses", 8))
    if values:
        raise ValueError(f"ego_mlp: unknown model key(s) {sorted(values)} (known: hidden_layer_dim, num_poses)")
    return TrainableEgoStatusMLP(num_poses=num_poses, hidden_layer_dim=hidden)


def init_checkpoint(out: str, seed: int = 0, num_poses: int = 8, interval_length: float = 0.5) -> Checkpoint:
    """Writes a RANDOMLY INITIALISED (untrained) checkpoint: for tests and demos only."""
    torch.manual_seed(seed)
    model = EgoStatusMLP(num_poses=num_poses)
    config = model.config(interval_length)
    config["trained"] = False
    config["note"] = f"random initialisation (torch.manual_seed({seed})), untrained: for tests and demos only"
    return save_checkpoint(out, model.state_dict(), config)


def main(argv: Optional[Sequence[str]] = None) -> int:
    parser = argparse.ArgumentParser(prog="python3 -m s2sim.models.ego_status_mlp", description=__doc__.split("\n")[0])
    sub = parser.add_subparsers(dest="command", required=True)
    init = sub.add_parser("init", help="write a random-init, UNTRAINED checkpoint (tests and demos only)")
    init.add_argument("--out", required=True, help="checkpoint folder to write")
    init.add_argument("--seed", type=int, default=0)
    init.add_argument("--num-poses", type=int, default=8)
    init.add_argument("--interval", type=float, default=0.5)
    args = parser.parse_args(argv)
    checkpoint = init_checkpoint(args.out, args.seed, args.num_poses, args.interval)
    print(f"wrote an untrained (random-init) checkpoint: {checkpoint.path} sha256 {checkpoint.sha256}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
