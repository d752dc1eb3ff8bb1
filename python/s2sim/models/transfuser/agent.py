"""TransfuserAgent: serves a TransFuser checkpoint (full or mini) to s2sim.

Config (string values, as ``--policy-config`` sends them): ``checkpoint=PATH`` (required) and
``inputs=targets|sensors``. With ``targets`` (the default) s2sim renders the stitched camera and
the LiDAR histogram itself (about 1 MB per observation on the wire); with ``sensors`` it sends
cam_l0, cam_f0, cam_r0 and the cloud of the current frame, as NAVSIM's agent asks for, and the
features are built here (about 20 MB per observation). Both give the same features.
"""

from __future__ import annotations

from typing import Any, Optional

import numpy as np
import torch

from s2sim.agent import AbstractAgent, AgentInput, Checkpoint, SensorConfig, Trajectory, TrajectorySampling
from s2sim.checkpoint import CheckpointError, config_path_of, load_checkpoint
from s2sim.models.transfuser.config import MODEL_NAME, TransfuserConfig, config_from_dict
from s2sim.models.transfuser.features import transfuser_features
from s2sim.models.transfuser.model import TransfuserModel

NAVSIM_PREFIX = "agent._transfuser_model."
INPUT_MODES = ("targets", "sensors")


def model_from_checkpoint(path: str) -> tuple[TransfuserModel, TrajectorySampling, Checkpoint]:
    """Builds the model a checkpoint describes and loads its weights (eval mode)."""
    state_dict, config, checkpoint = load_checkpoint(path)
    config_path = config_path_of(path)
    if config["model"] != MODEL_NAME:
        raise CheckpointError(f"{config_path}: model is '{config['model']}', expected '{MODEL_NAME}'")
    try:
        model_config: TransfuserConfig = config_from_dict(config)
    except (ValueError, TypeError) as error:
        raise CheckpointError(f"{config_path}: {error}") from error
    model = TransfuserModel(model_config)
    state_dict = {(k[len(NAVSIM_PREFIX):] if k.startswith(NAVSIM_PREFIX) else k): v for k, v in state_dict.items()}
    try:
        model.load_state_dict(state_dict)
    except RuntimeError as error:
        raise CheckpointError(f"{checkpoint.path}: weights do not fit the config: {error}") from error
    model.eval()
    sampling = TrajectorySampling(num_poses=model_config.num_poses, interval_length=model_config.interval_length)
    return model, sampling, checkpoint


class TransfuserAgent(AbstractAgent):
    """NAVSIM's TransFuser as an s2sim agent; batches of up to 8 observations in one forward."""

    def __init__(self, checkpoint: Optional[str] = None, **config: Any) -> None:
        if isinstance(checkpoint, dict):  # the hello's whole config map, passed positionally
            config = {**checkpoint, **config}
            checkpoint = config.pop("checkpoint", None)
        inputs = config.pop("inputs", "targets")
        if config:
            raise ValueError(f"transfuser: unknown config key(s) {sorted(config)} (known: checkpoint, inputs)")
        if inputs not in INPUT_MODES:
            raise ValueError(f"transfuser: inputs={inputs!r}, expected one of {', '.join(INPUT_MODES)}")
        if not checkpoint:
            raise ValueError("transfuser: needs checkpoint=PATH (a checkpoint folder or its model.pt)")
        torch.set_num_threads(1)
        self._inputs = inputs
        self._model, sampling, self._checkpoint = model_from_checkpoint(str(checkpoint))
        super().__init__(trajectory_sampling=sampling)

    def name(self) -> str:
        return MODEL_NAME if self._model.config.size == "full" else f"{MODEL_NAME}-{self._model.config.size}"

    def get_sensor_config(self) -> SensorConfig:
        if self._inputs == "targets":
            return SensorConfig(targets=["transfuser_camera", "lidar_histogram"])
        return SensorConfig(cam_f0=[3], cam_l0=[3], cam_r0=[3], lidar_pc=[3])

    def max_batch(self) -> int:
        return 8

    def checkpoint(self) -> Optional[Checkpoint]:
        return self._checkpoint

    @property
    def model(self) -> TransfuserModel:
        return self._model

    def forward(self, features: list[dict[str, np.ndarray]]) -> dict[str, np.ndarray]:
        """The model's outputs for stacked features (numpy in, numpy out)."""
        stacked = [torch.from_numpy(np.stack([f[key] for f in features])) for key in ("camera_feature", "lidar_feature", "status_feature")]
        with torch.no_grad():
            out = self._model.forward_features(*stacked)
        return {key: value.numpy() for key, value in out.items()}

    def _trajectory(self, out: dict[str, np.ndarray], row: int) -> Trajectory:
        boxes = out["agent_states"][row][out["agent_labels"][row] > 0.0]
        aux = {"bev_semantic": out["bev_semantic_map"][row].argmax(axis=0).astype(np.uint8), "boxes": boxes.astype(np.float64)}
        return Trajectory(poses=out["trajectory"][row], trajectory_sampling=self.trajectory_sampling, aux=aux)

    def compute_trajectory(self, agent_input: AgentInput) -> Trajectory:
        return self._trajectory(self.forward([transfuser_features(agent_input)]), 0)

    def compute_trajectories(self, agent_inputs: list[AgentInput]) -> list[Trajectory]:
        """One forward for the whole batch; an input that cannot be featurised fails alone."""
        results: list[Any] = [None] * len(agent_inputs)
        features: list[dict[str, np.ndarray]] = []
        good: list[int] = []
        for i, agent_input in enumerate(agent_inputs):
            try:
                features.append(transfuser_features(agent_input))
                good.append(i)
            except Exception as error:  # noqa: BLE001 - reported per observation
                results[i] = error
        if features:
            out = self.forward(features)
            for row, i in enumerate(good):
                results[i] = self._trajectory(out, row)
        return results
