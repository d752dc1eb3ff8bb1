"""LoRA on the language model's attention projections, and freezing the backbone.

The paper's second training stage freezes the VLM backbone and trains LoRA adapters (rank 8,
alpha 16) with the S2-VLA modules. Which projections get adapters it does not say; here they are
the LLM's attention projections (``qkv`` / ``out`` of the stand-ins, ``q_proj``, ``k_proj``,
``v_proj``, ``o_proj`` of Qwen2), the usual choice. ``B`` starts at zero, so a model with fresh
adapters computes exactly what it computed without them.
"""

from __future__ import annotations

import math

import torch
import torch.nn.functional as F
from torch import nn

ATTENTION_PROJECTIONS: frozenset[str] = frozenset({"qkv", "out", "q_proj", "k_proj", "v_proj", "o_proj"})


class LoRALinear(nn.Module):
    """``x W^T + b + (alpha / rank) * x A^T B^T`` with W, b frozen.

    W and b keep the wrapped Linear's names (``weight``, ``bias``), so a state dict without
    adapters loads into it (only ``lora_a`` / ``lora_b`` are then missing).
    """

    def __init__(self, base: nn.Linear, rank: int, alpha: float) -> None:
        super().__init__()
        self.weight = nn.Parameter(base.weight.detach(), requires_grad=False)
        self.bias = None if base.bias is None else nn.Parameter(base.bias.detach(), requires_grad=False)
        self.lora_a = nn.Parameter(torch.empty(rank, base.in_features, dtype=base.weight.dtype,
                                               device=base.weight.device))
        self.lora_b = nn.Parameter(torch.zeros(base.out_features, rank, dtype=base.weight.dtype,
                                               device=base.weight.device))
        nn.init.kaiming_uniform_(self.lora_a, a=math.sqrt(5))
        self.scale = alpha / rank

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        return F.linear(x, self.weight, self.bias) + (x @ self.lora_a.t() @ self.lora_b.t()) * self.scale


def add_lora(module: nn.Module, rank: int, alpha: float) -> int:
    """Wraps every attention projection under ``module`` in LoRA; returns how many."""
    if rank < 1:
        raise ValueError(f"lora: rank {rank} must be >= 1")
    count = 0
    for parent in list(module.modules()):
        for name, child in list(parent.named_children()):
            if name in ATTENTION_PROJECTIONS and isinstance(child, nn.Linear):
                setattr(parent, name, LoRALinear(child, rank, alpha))
                count += 1
    return count


def freeze(module: nn.Module) -> None:
    """No gradients for ``module``'s own weights (LoRA adapters added later still train)."""
    for parameter in module.parameters():
        parameter.requires_grad_(False)
