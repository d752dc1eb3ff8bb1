"""S2-VLA's hyper-parameters: the two configurations and the Table II ablation switches.

Paper values (``reference/000_5c3575f52d70f23b.txt``): 9 patches of 448, N_act = 64 action
queries, LLM taps L = {3, 8, 13, 18, 23, 24}, N_vis = 64 visual queries per patch (9 x 64 = 24 x 24),
M = 8 planning tokens, 128 x 256 BEV map, 30 agent queries, loss weights lambda_plan 1.0,
lambda_agent 0.1, lambda_map 0.5, lambda_smooth 0.5, lambda_reg 1.0, lambda_cls 1.0, omega_c 1.0.
Everything else (widths, depths of the adapter, spatial encoder and heads) the paper does not
give; the values here are s2sim's choices (docs/models.md, "S2-VLA").

``internvl3-2b`` has InternVL3-2B's interface dimensions (InternViT-300M: 448 px, patch 14,
width 1024; pixel shuffle 0.5 -> 256 tokens of 4096 per tile; Qwen2.5-1.5B: width 1536, 28 layers).
With ``internvl_path`` set, the real backbone is loaded through ``transformers``; without it, a
randomly initialised stand-in of the same interface shapes is built whose inner layers are cheap
(``standin_rank``-wide attention and MLP, one ViT layer): for shape tests, never for driving.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass, field, fields, replace
from typing import Any

#: Table II rows, in order: name -> (action_queries, spatial_stream, aux_heads).
ABLATIONS: dict[str, tuple[bool, bool, bool]] = {
    "text": (False, False, False),  # BaseVLM: trajectory decoded as text by the LM head
    "semantic": (True, False, False),  # + action queries and the adapter's semantic stage
    "spatial": (True, True, False),  # + spatial stream and the adapter's spatial refinement
    "full": (True, True, True),  # + auxiliary map and agent heads (the paper's model)
}

BACKBONES: tuple[str, ...] = ("tiny", "internvl3-2b")


@dataclass
class S2VLAConfig:
    backbone: str = "tiny"
    internvl_path: str = ""  # a local InternVL3-2B checkpoint folder (internvl3-2b only)
    # Table II switches (see ABLATIONS)
    action_queries: bool = True
    spatial_stream: bool = True
    aux_heads: bool = True
    # CAM_F0 tiling (InternVL)
    image_size: int = 448
    min_tiles: int = 1
    max_tiles: int = 12
    num_patches: int = 9
    # vision encoder
    vit_pool: int = 4  # tiny: average-pool each 448 tile by this factor before the patch embedding
    vit_patch: int = 14
    vit_dim: int = 96
    vit_layers: int = 2
    vit_heads: int = 4
    vit_attn_dim: int = 96
    vit_mlp_dim: int = 192
    downsample_ratio: float = 0.5
    projector_rank: int = 0  # 0: full Linear(4 * vit_dim, llm_dim); > 0: a low-rank stand-in
    # language model
    llm_dim: int = 64
    llm_layers: int = 24
    llm_heads: int = 2
    llm_attn_dim: int = 64
    llm_mlp_dim: int = 128
    llm_max_positions: int = 1024
    tap_layers: list[int] = field(default_factory=lambda: [3, 8, 13, 18, 23, 24])
    num_action_queries: int = 64
    num_visual_queries: int = 64
    ego_history_dim: int = 28  # 4 frames x (x, y, heading, vx, vy, ax, ay)
    # spatial stream
    spatial_dim: int = 64
    spatial_layers: int = 1
    spatial_heads: int = 4
    map_channels: list[int] = field(default_factory=lambda: [32, 16, 16])
    bev_classes: int = 7
    bev_height: int = 128
    bev_width: int = 256
    map_class_weights: list[float] = field(default_factory=lambda: [1.0] * 7)
    num_agent_queries: int = 30
    agent_layers: int = 1
    # dual-stream planning adapter (one block per tapped layer)
    adapter_dim: int = 64
    adapter_heads: int = 4
    adapter_ffn: int = 128
    num_poses: int = 8
    interval_length: float = 0.5
    # losses (Table of hyper-parameters)
    lambda_plan: float = 1.0
    lambda_agent: float = 0.1
    lambda_map: float = 0.5
    lambda_smooth: float = 0.5
    lambda_reg: float = 1.0
    lambda_cls: float = 1.0
    text_max_new_tokens: int = 200
    # the paper's training stages. Stage 2: backbone frozen, LoRA r 8 / alpha 16 on the LLM, the
    # adapter without its spatial refinement; stage 3: only the spatial refinement trains.
    freeze_backbone: bool = False
    lora_rank: int = 0  # 0: no adapters
    lora_alpha: float = 16.0
    spatial_refinement: bool = True  # False: the adapter skips MHCA3 (V_spatial decoupled)
    trainable: str = "all"  # "all" or "spatial_refinement" (MHCA3, its norm, the V_spatial projection)

    @property
    def ablation(self) -> str:
        switches = (self.action_queries, self.spatial_stream, self.aux_heads)
        return next(name for name, value in ABLATIONS.items() if value == switches)

    @property
    def tokens_per_tile(self) -> int:
        side = self.image_size // max(self.vit_pool, 1) // self.vit_patch
        return int(side * self.downsample_ratio) ** 2

    @property
    def grid_side(self) -> int:
        return int(round((self.num_patches * self.num_visual_queries) ** 0.5))

    def validate(self) -> "S2VLAConfig":
        where = f"s2vla config ({self.backbone})"
        if self.backbone not in BACKBONES:
            raise ValueError(f"{where}: backbone '{self.backbone}' is not one of {list(BACKBONES)}")
        if (self.action_queries, self.spatial_stream, self.aux_heads) not in ABLATIONS.values():
            raise ValueError(f"{where}: spatial_stream needs action_queries and aux_heads needs spatial_stream "
                             f"(the Table II rows are {list(ABLATIONS)})")
        if self.grid_side ** 2 != self.num_patches * self.num_visual_queries:
            raise ValueError(f"{where}: num_patches x num_visual_queries = "
                             f"{self.num_patches * self.num_visual_queries} is not a square grid")
        side = self.image_size // max(self.vit_pool, 1)
        if side % self.vit_patch or (side // self.vit_patch) % 2:
            raise ValueError(f"{where}: a {side} px tile does not split into an even grid of "
                             f"{self.vit_patch} px patches")
        if not self.tap_layers or min(self.tap_layers) < 1 or max(self.tap_layers) > self.llm_layers:
            raise ValueError(f"{where}: tap_layers {self.tap_layers} must lie in 1..{self.llm_layers}")
        if self.trainable not in ("all", "spatial_refinement"):
            raise ValueError(f"{where}: trainable '{self.trainable}' is not 'all' or 'spatial_refinement'")
        if self.trainable == "spatial_refinement" and not (self.spatial_stream and self.spatial_refinement):
            raise ValueError(f"{where}: trainable 'spatial_refinement' needs spatial_stream and spatial_refinement")
        if len(self.map_class_weights) != self.bev_classes:
            raise ValueError(f"{where}: map_class_weights has {len(self.map_class_weights)} values, "
                             f"bev_classes is {self.bev_classes}")
        return self

    def to_dict(self) -> dict[str, Any]:
        return asdict(self)

    @classmethod
    def from_dict(cls, values: dict[str, Any]) -> "S2VLAConfig":
        known = {f.name for f in fields(cls)}
        unknown = sorted(set(values) - known)
        if unknown:
            raise ValueError(f"s2vla config: unknown key(s) {unknown}")
        return cls(**values).validate()


def with_ablation(config: S2VLAConfig, ablation: str) -> S2VLAConfig:
    """``config`` switched to one Table II row: ``text``, ``semantic``, ``spatial`` or ``full``."""
    if ablation not in ABLATIONS:
        raise ValueError(f"s2vla: ablation '{ablation}' is not one of {list(ABLATIONS)}")
    action, spatial, aux = ABLATIONS[ablation]
    return replace(config, action_queries=action, spatial_stream=spatial, aux_heads=aux).validate()


def tiny_config(ablation: str = "full") -> S2VLAConfig:
    """Pure-torch stand-ins for InternViT and Qwen2.5, trainable on 2 CPU cores."""
    return with_ablation(S2VLAConfig(), ablation)


def internvl3_2b_config(ablation: str = "full", internvl_path: str = "") -> S2VLAConfig:
    """InternVL3-2B's dimensions; the real backbone when ``internvl_path`` names its checkpoint."""
    config = S2VLAConfig(
        backbone="internvl3-2b", internvl_path=internvl_path,
        vit_pool=1, vit_patch=14, vit_dim=1024, vit_layers=1, vit_heads=1, vit_attn_dim=4, vit_mlp_dim=4,
        projector_rank=16,
        llm_dim=1536, llm_layers=28, llm_heads=1, llm_attn_dim=4, llm_mlp_dim=4, llm_max_positions=4096,
        spatial_dim=256, spatial_layers=2, spatial_heads=8, map_channels=[128, 64, 32],
        agent_layers=3, adapter_dim=512, adapter_heads=8, adapter_ffn=2048,
    )
    return with_ablation(config, ablation)


CONFIGS = {"tiny": tiny_config, "internvl3-2b": internvl3_2b_config}


def named_config(name: str, ablation: str = "full", **overrides: Any) -> S2VLAConfig:
    """``tiny`` or ``internvl3-2b`` at one ablation, with field overrides."""
    if name not in CONFIGS:
        raise ValueError(f"s2vla: config '{name}' is not one of {list(CONFIGS)}")
    return replace(CONFIGS[name](ablation), **overrides).validate()
