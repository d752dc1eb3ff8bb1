"""The task-driven spatial stream and its auxiliary heads (map and agents).

The visual queries of the 9 patches (9 x 64 tokens from the ViT) get a tile-level positional
embedding and pass a Transformer encoder; the result V feeds the map head (reshaped row-major to
a d x 24 x 24 grid, decoded to C x 128 x 256), the DETR agent head (30 queries) and, linearly
projected, the adapter (V_spatial).
"""

from __future__ import annotations

import math

import torch
import torch.nn.functional as F
from torch import nn

from s2sim.models.s2vla.config import S2VLAConfig


class SpatialStream(nn.Module):
    """(B, N_patch * N_vis, C_vit) visual queries -> V (B, N_patch * N_vis, spatial_dim)."""

    def __init__(self, config: S2VLAConfig, vit_dim: int) -> None:
        super().__init__()
        self.num_patches = config.num_patches
        self.queries_per_patch = config.num_visual_queries
        self.input = nn.Linear(vit_dim, config.spatial_dim)
        self.tile_position = nn.Parameter(torch.randn(config.num_patches, config.spatial_dim) * 0.02)
        layer = nn.TransformerEncoderLayer(config.spatial_dim, config.spatial_heads, 2 * config.spatial_dim,
                                           dropout=0.0, batch_first=True, norm_first=True)
        self.encoder = nn.TransformerEncoder(layer, config.spatial_layers, enable_nested_tensor=False)

    def forward(self, visual_queries: torch.Tensor) -> torch.Tensor:
        x = self.input(visual_queries)
        x = x + self.tile_position.repeat_interleave(self.queries_per_patch, dim=0)
        return self.encoder(x)


class MapHead(nn.Module):
    """V -> BEV semantic logits (B, C, 128, 256): rows x = 0..32 m forward, columns y = -32..32 m."""

    def __init__(self, config: S2VLAConfig) -> None:
        super().__init__()
        self.side = config.grid_side
        self.out_size = (config.bev_height, config.bev_width)
        c1, c2, c3 = config.map_channels
        # 24 x 24 -> (H/4, W/4) resample, then two 2x upsamplings to H x W.
        self.first_size = (config.bev_height // 4, config.bev_width // 4)
        self.stem = nn.Sequential(nn.Conv2d(config.spatial_dim, c1, 3, padding=1), nn.ReLU())
        self.up1 = nn.Sequential(nn.Conv2d(c1, c2, 3, padding=1), nn.ReLU())
        self.up2 = nn.Sequential(nn.Conv2d(c2, c3, 3, padding=1), nn.ReLU())
        self.classify = nn.Conv2d(c3, config.bev_classes, 1)

    def forward(self, v: torch.Tensor) -> torch.Tensor:
        b, n, d = v.shape
        grid = v.transpose(1, 2).reshape(b, d, self.side, self.side)
        x = F.interpolate(self.stem(grid), size=self.first_size, mode="bilinear", align_corners=False)
        x = F.interpolate(self.up1(x), scale_factor=2.0, mode="bilinear", align_corners=False)
        x = F.interpolate(self.up2(x), size=self.out_size, mode="bilinear", align_corners=False)
        return self.classify(x)


class AgentHead(nn.Module):
    """DETR decoder over V: 30 queries -> boxes (B, 30, 5) x, y, heading, length, width and logits (B, 30).

    Positions are bounded to +-32 m and headings to +-pi with tanh (NAVSIM TransFuser's agent
    head), matching the 64 x 64 m region the targets come from.
    """

    def __init__(self, config: S2VLAConfig) -> None:
        super().__init__()
        self.queries = nn.Parameter(torch.randn(config.num_agent_queries, config.spatial_dim) * 0.02)
        layer = nn.TransformerDecoderLayer(config.spatial_dim, config.spatial_heads, 2 * config.spatial_dim,
                                           dropout=0.0, batch_first=True, norm_first=True)
        self.decoder = nn.TransformerDecoder(layer, config.agent_layers)
        self.box = nn.Sequential(nn.Linear(config.spatial_dim, config.spatial_dim), nn.ReLU(),
                                 nn.Linear(config.spatial_dim, 5))
        self.label = nn.Linear(config.spatial_dim, 1)

    def forward(self, v: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        x = self.decoder(self.queries.expand(v.shape[0], -1, -1), v)
        raw = self.box(x)
        xy = torch.tanh(raw[..., :2]) * 32.0
        heading = torch.tanh(raw[..., 2:3]) * math.pi
        return torch.cat([xy, heading, raw[..., 3:]], dim=-1), self.label(x).squeeze(-1)
