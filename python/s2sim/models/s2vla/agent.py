"""S2-VLA served to s2sim: an AbstractAgent that reads CAM_F0, the ego history and the command.

    python3 -m s2sim.serve s2sim.models.s2vla.agent:S2VLAAgent --config checkpoint=DIR

The agent asks for CAM_F0 at the current frame only (frame 3, 1920x1080 gives the 9 patches
the model needs) and returns the 8 poses; with the auxiliary heads it also returns the BEV map
(argmax, (128, 256) uint8) and the boxes whose confidence exceeds 0.5 in ``Trajectory.aux``,
which s2sim draws into replays.
"""

from __future__ import annotations

from typing import Any, Optional

import numpy as np
import torch

from s2sim.agent import AbstractAgent, AgentInput, Checkpoint, SensorConfig, Trajectory, TrajectorySampling
from s2sim.checkpoint import CheckpointError, config_path_of, load_checkpoint
from s2sim.models.s2vla.config import S2VLAConfig
from s2sim.models.s2vla.features import collate, sample_from_input
from s2sim.models.s2vla.model import S2VLA

MODEL_NAME = "s2vla"


def model_from_checkpoint(path: str) -> tuple[S2VLA, TrajectorySampling, Checkpoint]:
    """Builds the S2-VLA a checkpoint describes and loads its weights (eval mode)."""
    state_dict, config, checkpoint = load_checkpoint(path)
    config_path = config_path_of(path)
    if config["model"] != MODEL_NAME:
        raise CheckpointError(f"{config_path}: model is '{config['model']}', expected '{MODEL_NAME}'")
    if not isinstance(config.get("s2vla"), dict):
        raise CheckpointError(f"{config_path}: missing key 's2vla' (the model's hyper-parameters)")
    try:
        model = S2VLA(S2VLAConfig.from_dict(config["s2vla"]))
    except (TypeError, ValueError) as error:
        raise CheckpointError(f"{config_path}: {error}") from error
    try:
        model.load_state_dict(state_dict)
    except RuntimeError as error:
        raise CheckpointError(f"{checkpoint.path}: weights do not fit the config: {error}") from error
    model.eval()
    sampling = TrajectorySampling(num_poses=int(config["trajectory_sampling"]["num_poses"]),
                                  interval_length=float(config["trajectory_sampling"]["interval_length"]))
    return model, sampling, checkpoint


class S2VLAAgent(AbstractAgent):
    """Serves an S2-VLA checkpoint. Config: ``checkpoint=PATH`` (required), ``threads=N`` (torch
    CPU threads, default 1)."""

    def __init__(self, checkpoint: Optional[str] = None, **config: Any) -> None:
        if isinstance(checkpoint, dict):  # the hello's whole config map, passed positionally
            config = {**checkpoint, **config}
            checkpoint = config.pop("checkpoint", None)
        threads = int(config.pop("threads", 1))
        if config:
            raise ValueError(f"s2vla: unknown config key(s) {sorted(config)} (known: checkpoint, threads)")
        if not checkpoint:
            raise ValueError("s2vla: needs checkpoint=PATH (a checkpoint folder or its model.pt)")
        torch.set_num_threads(threads)
        self._model, sampling, self._checkpoint = model_from_checkpoint(str(checkpoint))
        super().__init__(trajectory_sampling=sampling)

    def name(self) -> str:
        return MODEL_NAME

    def get_sensor_config(self) -> SensorConfig:
        return SensorConfig(cam_f0=[3])

    def max_batch(self) -> int:
        return 4

    def checkpoint(self) -> Optional[Checkpoint]:
        return self._checkpoint

    @property
    def model(self) -> S2VLA:
        return self._model

    def compute_trajectory(self, agent_input: AgentInput) -> Trajectory:
        result = self.compute_trajectories([agent_input])[0]
        if isinstance(result, Exception):
            raise result
        return result

    def compute_trajectories(self, agent_inputs: list[AgentInput]) -> list[Any]:
        """One forward for the batch; an input that cannot be featurised fails alone."""
        results: list[Any] = [None] * len(agent_inputs)
        samples = []
        good: list[int] = []
        for i, agent_input in enumerate(agent_inputs):
            try:
                samples.append(sample_from_input(agent_input, self._model.config, self._model.tokenizer))
                good.append(i)
            except Exception as error:  # noqa: BLE001 - reported per observation
                results[i] = error
        if not samples:
            return results
        with torch.no_grad():
            out = self._model(collate(samples, self._model.tokenizer.pad_id))
        poses = out["trajectory"].float().numpy().astype(np.float32)
        for row, i in enumerate(good):
            aux: dict[str, Any] = {}
            if "bev_semantic" in out:
                aux["bev_semantic"] = out["bev_semantic"][row].argmax(dim=0).to(torch.uint8).numpy()
                keep = torch.sigmoid(out["agent_labels"][row]) > 0.5
                aux["boxes"] = out["agent_states"][row][keep].numpy().astype(np.float64)
            results[i] = Trajectory(poses=poses[row], trajectory_sampling=self.trajectory_sampling, aux=aux)
        return results
