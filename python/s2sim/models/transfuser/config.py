"""TransFuser's hyper-parameters: NAVSIM's ``TransfuserConfig`` defaults, plus a ``mini`` width.

``full`` is NAVSIM's model (two ResNet-34 trunks, 55,970,149 parameters with 8 poses).
``mini`` keeps every input and output resolution, the stride-32 trunks (so the 8 x 8 BEV token
grid) and the data flow, and only narrows the widths so it trains on two CPU cores.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass, fields, replace
from typing import Any

MODEL_NAME = "transfuser"
SIZES: tuple[str, ...] = ("full", "mini")


@dataclass(frozen=True)
class TransfuserConfig:
    size: str = "full"
    num_poses: int = 8
    interval_length: float = 0.5
    # Inputs (NAVSIM: camera_width/height, lidar_resolution_width/height).
    camera_width: int = 1024
    camera_height: int = 256
    lidar_resolution: int = 256
    lidar_channels: int = 1  # use_ground_plane=False: only points above lidar_split_height
    # Trunks: ResNet basic-block stages; full = ResNet-34 (stem 64, widths 64/128/256/512).
    image_base_width: int = 64
    lidar_base_width: int = 64
    image_blocks: tuple[int, ...] = (3, 4, 6, 3)
    lidar_blocks: tuple[int, ...] = (3, 4, 6, 3)
    # GPT fusion blocks, one per trunk stage; anchors are the pooled token grids.
    img_vert_anchors: int = 256 // 32
    img_horz_anchors: int = 1024 // 32
    lidar_vert_anchors: int = 256 // 32
    lidar_horz_anchors: int = 256 // 32
    block_exp: int = 4
    n_layer: int = 2
    n_head: int = 4
    embd_pdrop: float = 0.1
    resid_pdrop: float = 0.1
    attn_pdrop: float = 0.1
    gpt_linear_layer_init_std: float = 0.02
    # BEV feature pyramid and semantic head.
    bev_features_channels: int = 64
    bev_down_sample_factor: int = 4
    bev_upsample_factor: int = 2
    num_bev_classes: int = 7
    # Planning decoder.
    tf_d_model: int = 256
    tf_d_ffn: int = 1024
    tf_num_layers: int = 3
    tf_num_head: int = 8
    tf_dropout: float = 0.0
    num_bounding_boxes: int = 30
    # Loss weights (NAVSIM's).
    trajectory_weight: float = 10.0
    agent_class_weight: float = 10.0
    agent_box_weight: float = 1.0
    bev_semantic_weight: float = 10.0

    @property
    def bev_height(self) -> int:
        """Rows of the BEV semantic output: the forward half of the LiDAR grid."""
        return self.lidar_resolution // 2

    def to_dict(self) -> dict[str, Any]:
        """The checkpoint's config.json for this model."""
        out = asdict(self)
        out["model"] = MODEL_NAME
        for key in ("image_blocks", "lidar_blocks"):
            out[key] = list(out[key])
        num_poses, interval = out.pop("num_poses"), out.pop("interval_length")
        out["trajectory_sampling"] = {"num_poses": num_poses, "interval_length": interval}
        return out


_MINI: dict[str, Any] = {
    "size": "mini",
    "image_base_width": 16,
    "lidar_base_width": 16,
    "image_blocks": (1, 1, 1, 1),
    "lidar_blocks": (1, 1, 1, 1),
    "n_layer": 1,
    "bev_features_channels": 32,
    "tf_d_model": 128,
    "tf_d_ffn": 256,
    "tf_num_head": 4,
}


def config_for(size: str = "full", **overrides: Any) -> TransfuserConfig:
    """NAVSIM's config (``full``) or the CPU width (``mini``), with field overrides."""
    if size not in SIZES:
        raise ValueError(f"transfuser: size '{size}' is not one of {', '.join(SIZES)}")
    base = TransfuserConfig() if size == "full" else replace(TransfuserConfig(), **_MINI)
    known = {f.name for f in fields(TransfuserConfig)}
    unknown = sorted(set(overrides) - known)
    if unknown:
        raise ValueError(f"transfuser: unknown config key(s) {unknown}")
    for key in ("image_blocks", "lidar_blocks"):
        if key in overrides:
            overrides[key] = tuple(overrides[key])
    return replace(base, **overrides)


def config_from_dict(config: dict[str, Any]) -> TransfuserConfig:
    """Inverse of ``to_dict`` (also accepts a training config's model section)."""
    values = {k: v for k, v in config.items() if k not in ("model", "name", "trained", "note", "training")}
    sampling = values.pop("trajectory_sampling", None)
    if sampling is not None:
        values["num_poses"] = sampling["num_poses"]
        values["interval_length"] = sampling["interval_length"]
    size = values.pop("size", "full")
    return config_for(size, **values)


__all__ = ["MODEL_NAME", "SIZES", "TransfuserConfig", "config_for", "config_from_dict"]
