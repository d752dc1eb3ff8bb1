"""NAVSIM's TransFuser loss: trajectory L1, Hungarian-matched agent BCE and box L1, BEV CE.

``total = 10 * trajectory + 10 * agent_class + 1 * agent_box + 10 * bev_semantic`` (weights from
the config). The agent matching follows NAVSIM's ``_agent_loss``: per sample, the 30 predicted
queries are matched one-to-one to the 30 target slots (valid boxes and empty slots alike) by
``agent_class_weight * BCE(logit, label) + agent_box_weight * label * L1(xy)``; the box loss sums
L1 over (x, y, heading, length, width) of matched valid boxes and divides by the number of valid
boxes in the batch (at least 1); the class loss is the mean BCE over all matched pairs.
"""

from __future__ import annotations

import numpy as np
import torch
from torch.nn import functional as F

from s2sim.models.transfuser.config import TransfuserConfig
from s2sim.models.matching import linear_sum_assignment


@torch.no_grad()
def matching_cost(
    gt_states: torch.Tensor, gt_valid: torch.Tensor, pred_states: torch.Tensor, pred_logits: torch.Tensor, config: TransfuserConfig
) -> torch.Tensor:
    """(B, num_predictions, num_targets) matching costs."""
    labels = gt_valid.float()[:, None, :].expand(-1, pred_logits.shape[1], -1)
    logits = pred_logits.detach()[:, :, None].expand_as(labels)
    class_cost = F.binary_cross_entropy_with_logits(logits, labels, reduction="none")
    distance = (pred_states.detach()[:, :, None, :2] - gt_states[:, None, :, :2]).abs().sum(-1)
    box_cost = gt_valid.float()[:, None, :] * distance
    return config.agent_class_weight * class_cost + config.agent_box_weight * box_cost


def match_agents(
    gt_states: torch.Tensor, gt_valid: torch.Tensor, pred_states: torch.Tensor, pred_logits: torch.Tensor, config: TransfuserConfig
) -> list[tuple[np.ndarray, np.ndarray]]:
    """Per sample, ``(prediction indices, target indices)`` of the minimum-cost matching."""
    cost = matching_cost(gt_states, gt_valid, pred_states, pred_logits, config).cpu().numpy()
    return [linear_sum_assignment(c) for c in cost]


def agent_losses(
    gt_states: torch.Tensor, gt_valid: torch.Tensor, pred_states: torch.Tensor, pred_logits: torch.Tensor, config: TransfuserConfig
) -> tuple[torch.Tensor, torch.Tensor]:
    """``(class BCE, box L1)`` after matching."""
    matching = match_agents(gt_states, gt_valid, pred_states, pred_logits, config)
    batch = torch.cat([torch.full((len(p),), b, dtype=torch.int64) for b, (p, _) in enumerate(matching)])
    pred_index = torch.cat([torch.as_tensor(p, dtype=torch.int64) for p, _ in matching])
    gt_index = torch.cat([torch.as_tensor(g, dtype=torch.int64) for _, g in matching])
    labels = gt_valid[batch, gt_index].float()
    num_valid = max(float(gt_valid.float().sum()), 1.0)
    box = (F.l1_loss(pred_states[batch, pred_index], gt_states[batch, gt_index], reduction="none").sum(-1) * labels).sum()
    box = box / num_valid
    bce = F.binary_cross_entropy_with_logits(pred_logits[batch, pred_index], labels, reduction="none").mean()
    return bce, box


def transfuser_loss(
    targets: dict[str, torch.Tensor], predictions: dict[str, torch.Tensor], config: TransfuserConfig
) -> dict[str, torch.Tensor]:
    """The weighted sum as ``total`` and its unweighted parts, all scalars."""
    trajectory = F.l1_loss(predictions["trajectory"], targets["trajectory"])
    agent_class, agent_box = agent_losses(
        targets["agent_states"], targets["agent_labels"], predictions["agent_states"], predictions["agent_labels"], config
    )
    bev = F.cross_entropy(predictions["bev_semantic_map"], targets["bev_semantic_map"].long())
    total = (
        config.trajectory_weight * trajectory
        + config.agent_class_weight * agent_class
        + config.agent_box_weight * agent_box
        + config.bev_semantic_weight * bev
    )
    return {"total": total, "trajectory": trajectory, "agent_class": agent_class, "agent_box": agent_box, "bev_semantic": bev}
