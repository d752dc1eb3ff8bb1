"""S2-VLA's training objective, part by part.

L_total = lambda_plan L_plan + lambda_agent L_agent + lambda_map L_map, with
L_plan = L1(Y_hat, Y_gt) + lambda_smooth (SmoothL1(a, 0) + SmoothL1(j, 0)) and
L_agent = lambda_reg L1(matched boxes) + lambda_cls BCE(labels). Choices where the paper is silent:
every L1 / SmoothL1 is a mean over its elements; acceleration and jerk are finite differences of
the predicted x, y at the trajectory interval, starting from the current pose (0, 0); the map CE is
the per-pixel weighted negative log-likelihood averaged over pixels; the matching cost is
lambda_reg * box L1 (summed over the 5 box values) + lambda_cls * BCE(logit, 1); matched boxes'
L1 is averaged over the 5 values and the ground-truth boxes, BCE over all 30 queries.
The text-decoding baseline's only loss is the token cross-entropy of its answer.
"""

from __future__ import annotations

import torch
import torch.nn.functional as F

from s2sim.models.s2vla.config import S2VLAConfig
from s2sim.models.matching import linear_sum_assignment


def trajectory_l1(poses: torch.Tensor, target: torch.Tensor) -> torch.Tensor:
    return (poses - target).abs().mean()


def smoothness(poses: torch.Tensor, interval_s: float) -> torch.Tensor:
    """SmoothL1 of the acceleration (m/s^2) and jerk (m/s^3) of the x, y path from the origin."""
    xy = torch.cat([torch.zeros_like(poses[:, :1, :2]), poses[..., :2]], dim=1)
    velocity = xy.diff(dim=1) / interval_s
    acceleration = velocity.diff(dim=1) / interval_s
    jerk = acceleration.diff(dim=1) / interval_s
    return (F.smooth_l1_loss(acceleration, torch.zeros_like(acceleration))
            + F.smooth_l1_loss(jerk, torch.zeros_like(jerk)))


def map_cross_entropy(logits: torch.Tensor, target: torch.Tensor, class_weights: torch.Tensor) -> torch.Tensor:
    """Weighted CE: mean over pixels of -omega_c log p_c at each pixel's true class c."""
    nll = F.cross_entropy(logits, target.long(), reduction="none")
    return (class_weights.to(logits.dtype)[target.long()] * nll).mean()


def match_agents(boxes: torch.Tensor, logits: torch.Tensor, target_boxes: torch.Tensor,
                 lambda_reg: float, lambda_cls: float) -> tuple[torch.Tensor, torch.Tensor]:
    """Hungarian matching of one sample's queries (Q, 5) to its K ground-truth boxes (K, 5)."""
    with torch.no_grad():
        l1 = (boxes[:, None, :] - target_boxes[None, :, :]).abs().sum(-1)
        cls = F.softplus(-logits)[:, None].expand_as(l1)  # BCE(logit, 1)
        cost = (lambda_reg * l1 + lambda_cls * cls).double().cpu().numpy()
    rows, cols = linear_sum_assignment(cost)
    return torch.from_numpy(rows).to(boxes.device), torch.from_numpy(cols).to(boxes.device)


def agent_losses(boxes: torch.Tensor, logits: torch.Tensor, target_states: torch.Tensor,
                 target_valid: torch.Tensor, config: S2VLAConfig) -> tuple[torch.Tensor, torch.Tensor]:
    """(L1 of matched boxes, BCE of labels), averaged over the batch."""
    l1_terms = []
    bce_terms = []
    for b in range(boxes.shape[0]):
        gt = target_states[b][target_valid[b] > 0.5]
        labels = torch.zeros_like(logits[b])
        if gt.shape[0]:
            rows, cols = match_agents(boxes[b], logits[b], gt, config.lambda_reg, config.lambda_cls)
            labels[rows] = 1.0
            l1_terms.append((boxes[b][rows] - gt[cols]).abs().mean())
        else:
            l1_terms.append(boxes[b].sum() * 0.0)
        bce_terms.append(F.binary_cross_entropy_with_logits(logits[b], labels))
    return torch.stack(l1_terms).mean(), torch.stack(bce_terms).mean()


def text_cross_entropy(logits: torch.Tensor, target_ids: torch.Tensor, target_mask: torch.Tensor) -> torch.Tensor:
    """Token CE of the answer; ``logits[:, i]`` predicts ``target_ids[:, i]``."""
    losses = F.cross_entropy(logits.transpose(1, 2), target_ids, reduction="none")
    mask = target_mask.to(losses.dtype)
    return (losses * mask).sum() / mask.sum().clamp(min=1.0)
