"""AgentInput (and training targets) -> S2-VLA samples, and samples -> a padded batch.

Inputs: the current frame's CAM_F0 image, tiled (``tiling``); the four history frames' ego
status as a 28-vector, per frame (x, y, heading, vx, vy, ax, ay), oldest first, for the ego MLP
token; and the prompt (poses and driving command as text, ``prompt``). Targets, all optional:
``trajectory`` (8, 3) poses, s2sim's ``bev_semantic`` (128, 256), ``agent_states`` (30, 5) and
``agent_labels`` (30,) (the grids and boxes s2sim renders as learning targets, docs/sensors.md).
"""

from __future__ import annotations

from typing import Any, Optional, Sequence

import numpy as np
import torch

from s2sim.agent import NUM_HISTORY_FRAMES, AgentInput
from s2sim.models.s2vla.config import S2VLAConfig
from s2sim.models.s2vla.model import pad_left, pad_right
from s2sim.models.s2vla.prompt import prompt_text, trajectory_text
from s2sim.models.s2vla.tiling import dynamic_tiles, num_patches

Sample = dict[str, torch.Tensor]


def ego_history(agent_input: AgentInput) -> tuple[np.ndarray, np.ndarray]:
    """((4, 3) poses, (28,) float32 ego MLP input) of the history frames, oldest first."""
    statuses = agent_input.ego_statuses
    if len(statuses) != NUM_HISTORY_FRAMES:
        raise ValueError(f"S2-VLA needs {NUM_HISTORY_FRAMES} ego_statuses, got {len(statuses)}")
    rows = []
    for i, status in enumerate(statuses):
        parts = []
        for name, size in (("ego_pose", 3), ("ego_velocity", 2), ("ego_acceleration", 2)):
            value = np.asarray(getattr(status, name), dtype=np.float32).reshape(-1)
            if value.shape != (size,):
                raise ValueError(f"ego_statuses[{i}].{name}: expected {size} values, got shape "
                                 f"{np.shape(getattr(status, name))}")
            parts.append(value)
        rows.append(np.concatenate(parts))
    table = np.stack(rows)
    return table[:, :3].copy(), table.reshape(-1)


def sample_from_input(agent_input: AgentInput, config: S2VLAConfig, tokenizer: Any,
                      trajectory: Optional[np.ndarray] = None) -> Sample:
    """One sample; ``trajectory`` (the human's poses) adds the planning (and text) target."""
    camera = agent_input.cameras[-1].cam_f0 if agent_input.cameras else None
    image = None if camera is None else camera.image
    if image is None:
        raise ValueError("S2-VLA needs the CAM_F0 image of the current frame (frame 3)")
    height, width = np.shape(image)[:2]
    patches = num_patches(width, height, config.min_tiles, config.max_tiles)
    if patches != config.num_patches:
        raise ValueError(f"CAM_F0 {width}x{height} tiles into {patches} patches, S2-VLA needs "
                         f"{config.num_patches}: send CAM_F0 at 16:9 with more than 802,816 pixels (e.g. 1920x1080)")
    poses, history = ego_history(agent_input)
    text = prompt_text(poses, agent_input.ego_statuses[-1].driving_command, patches * config.tokens_per_tile)
    sample: Sample = {
        "pixel_values": dynamic_tiles(image, config.min_tiles, config.max_tiles, config.image_size),
        "input_ids": torch.tensor(tokenizer.encode(text), dtype=torch.long),
        "ego_history": torch.from_numpy(history.copy()),
    }
    if trajectory is not None:
        poses_gt = np.asarray(trajectory, dtype=np.float32)
        if poses_gt.shape != (config.num_poses, 3):
            raise ValueError(f"trajectory target: expected ({config.num_poses}, 3), got {poses_gt.shape}")
        sample["trajectory"] = torch.from_numpy(poses_gt)
        sample["target_ids"] = torch.tensor(tokenizer.encode(trajectory_text(poses_gt)) + [tokenizer.eos_id],
                                            dtype=torch.long)
    targets = agent_input.targets
    if "bev_semantic" in targets:
        sample["bev_semantic"] = torch.from_numpy(np.array(targets["bev_semantic"], dtype=np.int64))
    if "agent_states" in targets and "agent_labels" in targets:
        sample["agent_states"] = torch.from_numpy(np.array(targets["agent_states"], dtype=np.float32))
        sample["agent_labels"] = torch.from_numpy(np.array(targets["agent_labels"], dtype=np.float32))
    return sample


def collate(samples: Sequence[Sample], pad_id: int) -> dict[str, torch.Tensor]:
    """Stacks samples; the prompt is left-padded (so action queries follow it directly), the
    text answer right-padded, each with its mask."""
    if not samples:
        raise ValueError("collate: no samples")
    batch: dict[str, torch.Tensor] = {}
    batch["input_ids"], batch["attention_mask"] = pad_left([s["input_ids"] for s in samples], pad_id)
    if all("target_ids" in s for s in samples):
        batch["target_ids"], batch["target_mask"] = pad_right([s["target_ids"] for s in samples], pad_id)
    for key in ("pixel_values", "ego_history", "trajectory", "bev_semantic", "agent_states", "agent_labels"):
        if all(key in s for s in samples):
            batch[key] = torch.stack([s[key] for s in samples])
    return batch
