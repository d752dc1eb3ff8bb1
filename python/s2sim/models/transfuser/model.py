"""NAVSIM's TransfuserModel: backbone, planning decoder, trajectory / agent / BEV heads.

The decoder's keys and values are the 8 x 8 LiDAR-trunk tokens (projected to ``tf_d_model``)
plus one ego-status token; its queries are 1 trajectory query and 30 agent queries. Outputs, as
NAVSIM names them:

* ``trajectory`` (B, num_poses, 3): x, y, heading in the current rear-axle frame; heading is
  ``tanh * pi``;
* ``agent_states`` (B, 30, 5): x, y (``tanh * 32`` m), heading (``tanh * pi``), length, width;
* ``agent_labels`` (B, 30): logits that the query is a vehicle;
* ``bev_semantic_map`` (B, 7, 128, 256): class logits on the BEV target's grid.

Attribute names follow NAVSIM's (``_backbone``, ``_tf_decoder``, ...) so its state dicts keep
their keys once the Lightning prefix ``agent._transfuser_model.`` is stripped.
"""

from __future__ import annotations

import math
from typing import Any

import torch
from torch import nn

from s2sim.models.transfuser.backbone import TransfuserBackbone
from s2sim.models.transfuser.config import TransfuserConfig
from s2sim.models.transfuser.loss import transfuser_loss

STATUS_DIM = 8  # driving command (4), velocity (2), acceleration (2): TransFuser's order


class AgentHead(nn.Module):
    def __init__(self, d_model: int, d_ffn: int) -> None:
        super().__init__()
        self._mlp_states = nn.Sequential(nn.Linear(d_model, d_ffn), nn.ReLU(), nn.Linear(d_ffn, 5))
        self._mlp_label = nn.Sequential(nn.Linear(d_model, 1))

    def forward(self, queries: torch.Tensor) -> dict[str, torch.Tensor]:
        raw = self._mlp_states(queries)
        states = torch.cat([raw[..., :2].tanh() * 32.0, raw[..., 2:3].tanh() * math.pi, raw[..., 3:]], dim=-1)
        return {"agent_states": states, "agent_labels": self._mlp_label(queries).squeeze(-1)}


class TrajectoryHead(nn.Module):
    def __init__(self, num_poses: int, d_model: int, d_ffn: int) -> None:
        super().__init__()
        self._num_poses = num_poses
        self._mlp = nn.Sequential(nn.Linear(d_model, d_ffn), nn.ReLU(), nn.Linear(d_ffn, num_poses * 3))

    def forward(self, query: torch.Tensor) -> torch.Tensor:
        poses = self._mlp(query).reshape(-1, self._num_poses, 3)
        return torch.cat([poses[..., :2], poses[..., 2:].tanh() * math.pi], dim=-1)


class TransfuserModel(nn.Module):
    """``forward(batch)`` on the sample format (docs/models.md); ``forward_features`` on tensors."""

    def __init__(self, config: TransfuserConfig) -> None:
        super().__init__()
        self.config = config
        self._query_splits = [1, config.num_bounding_boxes]
        self._backbone = TransfuserBackbone(config)
        grid = config.lidar_vert_anchors * config.lidar_horz_anchors
        self._keyval_embedding = nn.Embedding(grid + 1, config.tf_d_model)
        self._query_embedding = nn.Embedding(sum(self._query_splits), config.tf_d_model)
        self._bev_downscale = nn.Conv2d(self._backbone.num_features, config.tf_d_model, kernel_size=1)
        self._status_encoding = nn.Linear(STATUS_DIM, config.tf_d_model)
        channels = config.bev_features_channels
        self._bev_semantic_head = nn.Sequential(
            nn.Conv2d(channels, channels, kernel_size=(3, 3), stride=1, padding=(1, 1), bias=True),
            nn.ReLU(inplace=True),
            nn.Conv2d(channels, config.num_bev_classes, kernel_size=(1, 1), stride=1, padding=0, bias=True),
            nn.Upsample(size=(config.bev_height, config.lidar_resolution), mode="bilinear", align_corners=False),
        )
        layer = nn.TransformerDecoderLayer(
            d_model=config.tf_d_model,
            nhead=config.tf_num_head,
            dim_feedforward=config.tf_d_ffn,
            dropout=config.tf_dropout,
            batch_first=True,
        )
        self._tf_decoder = nn.TransformerDecoder(layer, config.tf_num_layers)
        self._agent_head = AgentHead(config.tf_d_model, config.tf_d_ffn)
        self._trajectory_head = TrajectoryHead(config.num_poses, config.tf_d_model, config.tf_d_ffn)

    def forward_features(self, camera: torch.Tensor, lidar: torch.Tensor, status: torch.Tensor) -> dict[str, torch.Tensor]:
        """camera (B, 3, 256, 1024) in [0, 1]; lidar (B, 1, 256, 256); status (B, 8) cmd, v, a."""
        bev_upscaled, bev_tokens = self._backbone(camera, lidar)
        keyval = self._bev_downscale(bev_tokens).flatten(-2, -1).permute(0, 2, 1)
        keyval = torch.cat([keyval, self._status_encoding(status)[:, None]], dim=1)
        keyval = keyval + self._keyval_embedding.weight[None]
        query = self._query_embedding.weight[None].repeat(status.shape[0], 1, 1)
        decoded = self._tf_decoder(query, keyval)
        trajectory_query, agent_queries = decoded.split(self._query_splits, dim=1)
        out = {"trajectory": self._trajectory_head(trajectory_query)}
        out.update(self._agent_head(agent_queries))
        out["bev_semantic_map"] = self._bev_semantic_head(bev_upscaled)
        return out

    def forward(self, batch: dict[str, torch.Tensor]) -> dict[str, torch.Tensor]:  # type: ignore[override]
        return self.forward_features(*inputs_of_batch(batch))

    def loss(self, batch: dict[str, torch.Tensor], out: dict[str, torch.Tensor]) -> dict[str, torch.Tensor]:
        targets = {
            "trajectory": batch["trajectory"].float(),
            "agent_states": batch["agent_states"].float(),
            "agent_labels": batch["agent_labels"].bool(),
            "bev_semantic_map": batch["bev_semantic"].long(),
        }
        return transfuser_loss(targets, out, self.config)

    def checkpoint_config(self) -> dict[str, Any]:
        return self.config.to_dict()


def status_of_ego_status(ego_status: torch.Tensor) -> torch.Tensor:
    """s2sim's ego_status (v, a, command: the Ego-MLP and plugin order) -> TransFuser's (command, v, a)."""
    return torch.cat([ego_status[:, 4:8], ego_status[:, 0:4]], dim=1).float()


def inputs_of_batch(batch: dict[str, torch.Tensor]) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor]:
    """The sample format's uint8 HWC camera, (256, 256) histogram and ego_status as model tensors."""
    camera = batch["transfuser_camera"].permute(0, 3, 1, 2).float() / 255.0
    lidar = batch["lidar_histogram"].float()[:, None]
    return camera, lidar, status_of_ego_status(batch["ego_status"])


class TorchScriptTransfuser(nn.Module):
    """The torchscript_policy signature: (transfuser_camera, lidar_histogram, ego_status) -> tuple.

    Inputs are the plugin's: camera (B, 3, 256, 1024) already in [0, 1], histogram (B, 1, 256, 256),
    ego_status (B, 8) in the Ego-MLP order; the tuple is (trajectory, agent_states, agent_labels,
    bev_semantic_map), trajectory first as the plugin requires.
    """

    def __init__(self, model: TransfuserModel) -> None:
        super().__init__()
        self.model = model

    def forward(
        self, camera: torch.Tensor, lidar: torch.Tensor, ego_status: torch.Tensor
    ) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor, torch.Tensor]:
        out = self.model.forward_features(camera, lidar, status_of_ego_status(ego_status))
        return out["trajectory"], out["agent_states"], out["agent_labels"], out["bev_semantic_map"]
