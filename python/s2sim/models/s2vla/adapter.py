"""The dual-stream planning adapter: cascaded cross-attention from M planning tokens.

One block per tapped LLM layer (VLA-Adapter's bridge, which the paper follows): block l attends
to that layer's semantic features V_sem^(l) and state memory E_mem^(l) = [E_ego; V_act^(l)]:

    P_raw = MHCA1(P, V_sem), P_ego = MHCA2(P, E_mem), P_sa = MHSA(P)
    P_fuse = P + Linear([tanh(g) * P_raw; P_ego; P_sa])
    P_vis = P_fuse + MHCA3(P_fuse, V_spatial)          (only with the spatial stream)
    P' = P_vis + FFN(P_vis)

The gate g starts at zero (as VLA-Adapter's), so the semantic features are let in as training
finds them useful. Queries and keys are layer-normalised before attention (the paper is silent).
"""

from __future__ import annotations

import math
from typing import Optional

import torch
from torch import nn


class AdapterBlock(nn.Module):
    def __init__(self, dim: int, heads: int, ffn: int, vlm_dim: int, spatial: bool) -> None:
        super().__init__()
        self.norm_p = nn.LayerNorm(dim)
        self.norm_sem = nn.LayerNorm(vlm_dim)
        self.norm_mem = nn.LayerNorm(vlm_dim)
        self.mhca_sem = nn.MultiheadAttention(dim, heads, kdim=vlm_dim, vdim=vlm_dim, batch_first=True)
        self.mhca_ego = nn.MultiheadAttention(dim, heads, kdim=vlm_dim, vdim=vlm_dim, batch_first=True)
        self.mhsa = nn.MultiheadAttention(dim, heads, batch_first=True)
        self.gate = nn.Parameter(torch.zeros(dim))
        self.fuse = nn.Linear(3 * dim, dim)
        self.spatial = spatial
        if spatial:
            self.norm_fuse = nn.LayerNorm(dim)
            self.mhca_vis = nn.MultiheadAttention(dim, heads, batch_first=True)
        self.norm_ffn = nn.LayerNorm(dim)
        self.ffn = nn.Sequential(nn.Linear(dim, ffn), nn.GELU(), nn.Linear(ffn, dim))

    def forward(self, p: torch.Tensor, v_sem: torch.Tensor, sem_padding: Optional[torch.Tensor],
                e_mem: torch.Tensor, v_spatial: Optional[torch.Tensor]) -> torch.Tensor:
        q = self.norm_p(p)
        sem = self.norm_sem(v_sem)
        mem = self.norm_mem(e_mem)
        p_raw, _ = self.mhca_sem(q, sem, sem, key_padding_mask=sem_padding, need_weights=False)
        p_ego, _ = self.mhca_ego(q, mem, mem, need_weights=False)
        p_sa, _ = self.mhsa(q, q, q, need_weights=False)
        p_fuse = p + self.fuse(torch.cat([torch.tanh(self.gate) * p_raw, p_ego, p_sa], dim=-1))
        p_vis = p_fuse
        if self.spatial and v_spatial is not None:  # None: refinement bypassed (training stage 2)
            p_vis = p_fuse + self.mhca_vis(self.norm_fuse(p_fuse), v_spatial, v_spatial, need_weights=False)[0]
        return p_vis + self.ffn(self.norm_ffn(p_vis))


class PlanningAdapter(nn.Module):
    """M planning tokens refined by one block per tap -> (B, M, 3) poses (heading tanh-bounded to +-pi)."""

    def __init__(self, num_blocks: int, num_poses: int, dim: int, heads: int, ffn: int, vlm_dim: int,
                 spatial: bool) -> None:
        super().__init__()
        self.tokens = nn.Parameter(torch.randn(num_poses, dim) * 0.02)
        self.blocks = nn.ModuleList(AdapterBlock(dim, heads, ffn, vlm_dim, spatial) for _ in range(num_blocks))
        self.decode = nn.Sequential(nn.LayerNorm(dim), nn.Linear(dim, dim), nn.GELU(), nn.Linear(dim, 3))

    def forward(self, v_sem: list[torch.Tensor], sem_padding: Optional[torch.Tensor], e_mem: list[torch.Tensor],
                v_spatial: Optional[torch.Tensor]) -> torch.Tensor:
        p = self.tokens.expand(v_sem[0].shape[0], -1, -1)
        for block, sem, mem in zip(self.blocks, v_sem, e_mem):
            p = block(p, sem, sem_padding, mem, v_spatial)
        raw = self.decode(p)
        return torch.cat([raw[..., :2], torch.tanh(raw[..., 2:]) * math.pi], dim=-1)
