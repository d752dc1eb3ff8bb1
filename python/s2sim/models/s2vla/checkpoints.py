"""Randomly initialised S2-VLA checkpoints (clearly labelled untrained), in s2sim's convention."""

from __future__ import annotations

import torch

from s2sim.agent import Checkpoint
from s2sim.checkpoint import save_checkpoint
from s2sim.models.s2vla.config import S2VLAConfig, named_config
from s2sim.models.s2vla.model import S2VLA


def checkpoint_config(config: S2VLAConfig, trained: bool, note: str) -> dict[str, object]:
    """config.json: ``model`` s2vla, the hyper-parameters under ``s2vla``, the sampling."""
    return {
        "model": "s2vla",
        "s2vla": config.to_dict(),
        "trajectory_sampling": {"num_poses": config.num_poses, "interval_length": config.interval_length},
        "trained": trained,
        "note": note,
    }


def init_checkpoint(out: str, config_name: str = "tiny", ablation: str = "full", seed: int = 0) -> Checkpoint:
    """Writes a RANDOMLY INITIALISED (untrained) checkpoint: for tests and demos only."""
    config = named_config(config_name, ablation)
    torch.manual_seed(seed)
    model = S2VLA(config)
    standin = config.backbone == "internvl3-2b" and not config.internvl_path
    note = (f"random initialisation (torch.manual_seed({seed})), untrained: for tests and demos only"
            + ("; the backbone is a shallow stand-in with InternVL3-2B's interface shapes, not InternVL3-2B"
               if standin else ""))
    return save_checkpoint(out, model.state_dict(), checkpoint_config(config, False, note))
