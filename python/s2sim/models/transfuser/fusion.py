"""TransFuser's GPT fusion block: image and LiDAR tokens of one scale attend to each other.

One block per trunk stage. Both feature maps are average-pooled to fixed anchor grids (8 x 32
image, 8 x 8 LiDAR), flattened to tokens, given a learned position embedding and run through
``n_layer`` pre-norm transformer layers; the outputs are reshaped back to the grids.
"""

from __future__ import annotations

import math

import torch
from torch import nn
from torch.nn import functional as F


class SelfAttention(nn.Module):
    """Multi-head self-attention with separate key/query/value projections (NAVSIM's names)."""

    def __init__(self, n_embd: int, n_head: int, attn_pdrop: float, resid_pdrop: float) -> None:
        super().__init__()
        if n_embd % n_head != 0:
            raise ValueError(f"SelfAttention: {n_embd} channels do not split into {n_head} heads")
        self.key = nn.Linear(n_embd, n_embd)
        self.query = nn.Linear(n_embd, n_embd)
        self.value = nn.Linear(n_embd, n_embd)
        self.attn_drop = nn.Dropout(attn_pdrop)
        self.resid_drop = nn.Dropout(resid_pdrop)
        self.proj = nn.Linear(n_embd, n_embd)
        self.n_head = n_head
        # A Python constant, so a traced module does not turn the scale into a traced value.
        self.head_dim = n_embd // n_head

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        b, t, c = x.shape
        head = self.head_dim

        def split(y: torch.Tensor) -> torch.Tensor:
            return y.view(b, t, self.n_head, head).transpose(1, 2)

        k, q, v = split(self.key(x)), split(self.query(x)), split(self.value(x))
        weights = F.softmax((q @ k.transpose(-2, -1)) * (1.0 / math.sqrt(head)), dim=-1)
        y = (self.attn_drop(weights) @ v).transpose(1, 2).contiguous().view(b, t, c)
        return self.resid_drop(self.proj(y))


class Block(nn.Module):
    """Pre-norm transformer layer: attention, then a ReLU MLP of ``block_exp`` times the width."""

    def __init__(self, n_embd: int, n_head: int, block_exp: int, attn_pdrop: float, resid_pdrop: float) -> None:
        super().__init__()
        self.ln1 = nn.LayerNorm(n_embd)
        self.ln2 = nn.LayerNorm(n_embd)
        self.attn = SelfAttention(n_embd, n_head, attn_pdrop, resid_pdrop)
        self.mlp = nn.Sequential(
            nn.Linear(n_embd, block_exp * n_embd),
            nn.ReLU(True),
            nn.Linear(block_exp * n_embd, n_embd),
            nn.Dropout(resid_pdrop),
        )

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        x = x + self.attn(self.ln1(x))
        return x + self.mlp(self.ln2(x))


class GPT(nn.Module):
    """``forward(image [B, C, Hi, Wi], lidar [B, C, Hl, Wl]) -> (image', lidar')``, same shapes."""

    def __init__(
        self,
        n_embd: int,
        num_tokens: int,
        n_layer: int,
        n_head: int,
        block_exp: int,
        embd_pdrop: float,
        attn_pdrop: float,
        resid_pdrop: float,
        init_std: float,
    ) -> None:
        super().__init__()
        self.n_embd = n_embd
        self.pos_emb = nn.Parameter(torch.zeros(1, num_tokens, n_embd))
        self.drop = nn.Dropout(embd_pdrop)
        self.blocks = nn.Sequential(*[Block(n_embd, n_head, block_exp, attn_pdrop, resid_pdrop) for _ in range(n_layer)])
        self.ln_f = nn.LayerNorm(n_embd)
        for module in self.modules():
            if isinstance(module, nn.Linear):
                nn.init.normal_(module.weight, mean=0.0, std=init_std)
                nn.init.zeros_(module.bias)
            elif isinstance(module, nn.LayerNorm):
                nn.init.ones_(module.weight)
                nn.init.zeros_(module.bias)

    def forward(self, image: torch.Tensor, lidar: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        b = lidar.shape[0]
        image_h, image_w = image.shape[2], image.shape[3]
        lidar_h, lidar_w = lidar.shape[2], lidar.shape[3]
        image_tokens = image.permute(0, 2, 3, 1).reshape(b, image_h * image_w, self.n_embd)
        lidar_tokens = lidar.permute(0, 2, 3, 1).reshape(b, lidar_h * lidar_w, self.n_embd)
        x = self.drop(self.pos_emb + torch.cat((image_tokens, lidar_tokens), dim=1))
        x = self.ln_f(self.blocks(x))
        image_out = x[:, : image_h * image_w].reshape(b, image_h, image_w, self.n_embd).permute(0, 3, 1, 2)
        lidar_out = x[:, image_h * image_w :].reshape(b, lidar_h, lidar_w, self.n_embd).permute(0, 3, 1, 2)
        return image_out.contiguous(), lidar_out.contiguous()
