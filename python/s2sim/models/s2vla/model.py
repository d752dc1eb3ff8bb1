"""S2-VLA as one ``nn.Module``: ``forward(batch) -> dict`` and ``loss(batch, out) -> dict``.

Batch (``features.collate`` builds it): ``pixel_values`` (B, 9, 3, 448, 448) float32 tiles,
``input_ids`` / ``attention_mask`` (B, T) left-padded prompt, ``ego_history`` (B, 28); targets
``trajectory`` (B, 8, 3), ``bev_semantic`` (B, 128, 256), ``agent_states`` (B, 30, 5),
``agent_labels`` (B, 30), and for the text-decoding baseline ``target_ids`` / ``target_mask``.
A batch of s2sim training samples (``s2sim.train``: ``cam_f0_tiles`` uint8, ``ego_status``,
``ego_history`` (B, 4, 7), ...) is completed by ``prepare`` (tiles normalised, prompt and answer
tokenised), so the trainer needs no S2-VLA-specific code.

Outputs: ``trajectory`` (B, 8, 3); with the auxiliary heads ``bev_semantic`` (B, C, 128, 256)
logits, ``agent_states`` (B, 30, 5) and ``agent_labels`` (B, 30) logits; in the text-decoding
baseline ``text_logits`` when ``target_ids`` is given (teacher forcing), else the greedily decoded
``text`` and the ``trajectory`` parsed from it.
"""

from __future__ import annotations

from typing import Any, Optional, Union

import numpy as np
import torch
from torch import nn

from s2sim.models.s2vla import losses
from s2sim.models.s2vla.adapter import PlanningAdapter
from s2sim.models.s2vla.backbone import Backbone, HFInternVLBackbone, image_tokens
from s2sim.models.s2vla.config import S2VLAConfig, named_config
from s2sim.models.s2vla.lora import add_lora, freeze
from s2sim.models.s2vla.prompt import TinyTokenizer, parse_trajectory, prompt_text, trajectory_text
from s2sim.models.s2vla.spatial import AgentHead, MapHead, SpatialStream
from s2sim.models.s2vla.tiling import normalize


def pad_left(rows: list[torch.Tensor], pad_id: int) -> tuple[torch.Tensor, torch.Tensor]:
    """Left-padded (B, T) ids and mask: the action queries then follow every prompt directly."""
    longest = max(len(r) for r in rows)
    ids = torch.full((len(rows), longest), pad_id, dtype=torch.long)
    mask = torch.zeros((len(rows), longest), dtype=torch.bool)
    for i, r in enumerate(rows):
        ids[i, longest - len(r):] = r
        mask[i, longest - len(r):] = True
    return ids, mask


def pad_right(rows: list[torch.Tensor], pad_id: int) -> tuple[torch.Tensor, torch.Tensor]:
    longest = max(len(r) for r in rows)
    ids = torch.full((len(rows), longest), pad_id, dtype=torch.long)
    mask = torch.zeros((len(rows), longest), dtype=torch.bool)
    for i, r in enumerate(rows):
        ids[i, :len(r)] = r
        mask[i, :len(r)] = True
    return ids, mask


class S2VLA(nn.Module):
    def __init__(self, config: S2VLAConfig) -> None:
        super().__init__()
        self.config = config.validate()
        if config.backbone == "internvl3-2b" and config.internvl_path:
            self.backbone: nn.Module = HFInternVLBackbone(config.internvl_path)
            self.tokenizer: Any = self.backbone.tokenizer
        else:
            self.tokenizer = TinyTokenizer()
            self.backbone = Backbone(config, self.tokenizer.vocab_size)
        if config.freeze_backbone:
            freeze(self.backbone)
        if config.lora_rank:
            add_lora(self.backbone.language, config.lora_rank, config.lora_alpha)
        vit_dim = self.backbone.vision.dim
        llm_dim = self.backbone.language.dim
        if max(config.tap_layers) > self.backbone.language.num_layers:
            raise ValueError(f"s2vla: tap layer {max(config.tap_layers)} is beyond the LLM's "
                             f"{self.backbone.language.num_layers} layers")
        if config.action_queries:
            self.action_queries = nn.Parameter(torch.randn(config.num_action_queries, llm_dim) * 0.02)
            self.ego = nn.Sequential(nn.Linear(config.ego_history_dim, llm_dim), nn.GELU(), nn.Linear(llm_dim, llm_dim))
            self.adapter = PlanningAdapter(len(config.tap_layers), config.num_poses, config.adapter_dim,
                                           config.adapter_heads, config.adapter_ffn, llm_dim, config.spatial_stream)
        if config.spatial_stream:
            self.visual_queries = nn.Parameter(torch.randn(config.num_visual_queries, vit_dim) * 0.02)
            self.spatial = SpatialStream(config, vit_dim)
            self.to_adapter = nn.Linear(config.spatial_dim, config.adapter_dim)
        if config.aux_heads:
            self.map_head = MapHead(config)
            self.agent_head = AgentHead(config)
        if config.trainable == "spatial_refinement":
            refinement = ("adapter.blocks.", "to_adapter.")
            for name, parameter in self.named_parameters():
                keep = name.startswith("to_adapter.") or (
                    name.startswith(refinement[0]) and (".mhca_vis." in name or ".norm_fuse." in name))
                parameter.requires_grad_(keep)
        self.register_buffer("map_class_weights", torch.tensor(config.map_class_weights, dtype=torch.float32),
                             persistent=False)

    # ------------------------------------------------------------------ streams

    def _vision(self, pixel_values: torch.Tensor) -> tuple[torch.Tensor, Optional[torch.Tensor]]:
        """Tiles -> (B, N * T_img, D) image tokens and, with the spatial stream, (B, N * N_vis, C) queries."""
        b, n = pixel_values.shape[:2]
        if self.config.spatial_stream and n != self.config.num_patches:
            raise ValueError(f"s2vla: {n} image patches, the spatial stream needs {self.config.num_patches} "
                             f"({self.config.grid_side}x{self.config.grid_side} grid)")
        vision = self.backbone.vision
        x = vision.embed(pixel_values.flatten(0, 1))
        queries = None
        if self.config.spatial_stream:
            nq = self.config.num_visual_queries
            x = torch.cat([self.visual_queries.to(x.dtype).expand(x.shape[0], -1, -1), x], dim=1)
            x = vision.encode(x)
            queries = x[:, :nq].reshape(b, n * nq, -1).float()
            x = x[:, nq:]
        else:
            x = vision.encode(x)
        tokens = image_tokens(x[:, 1:], self.backbone.projector, self.backbone.scale)  # CLS dropped
        return tokens.reshape(b, -1, tokens.shape[-1]), queries

    def _embed_prompt(self, batch: dict[str, torch.Tensor], image: torch.Tensor) -> torch.Tensor:
        ids = batch["input_ids"]
        embeddings = self.backbone.language.embed_tokens(ids).clone()
        slots = ids == self.tokenizer.img_context_id
        counts = slots.sum(dim=1)
        if not torch.all(counts == image.shape[1]):
            raise ValueError(f"s2vla: the prompt has {counts.tolist()} image slots, the image gives "
                             f"{image.shape[1]} tokens")
        embeddings[slots] = image.reshape(-1, image.shape[-1]).to(embeddings.dtype)
        return embeddings

    @staticmethod
    def _positions(key_mask: torch.Tensor) -> torch.Tensor:
        return (key_mask.long().cumsum(dim=1) - 1).clamp(min=0)

    def prepare(self, batch: dict[str, Any]) -> dict[str, Any]:
        """Fills the model's inputs from s2sim training-sample keys where they are missing."""
        batch = dict(batch)
        if "pixel_values" not in batch:
            if "cam_f0_tiles" not in batch:
                raise KeyError("s2vla: the batch has neither pixel_values nor cam_f0_tiles")
            batch["pixel_values"] = normalize(batch["cam_f0_tiles"].float())
        history = batch["ego_history"]
        if history.dim() == 3:  # (B, 4, 7) samples -> the MLP's (B, 28)
            batch["ego_history"] = history.reshape(history.shape[0], -1)
        if "input_ids" not in batch:
            poses = history.reshape(history.shape[0], -1, 7)[..., :3].double().cpu().numpy()
            commands = batch["ego_status"][:, 4:8].cpu().numpy()
            slots = batch["pixel_values"].shape[1] * self.config.tokens_per_tile
            ids = [torch.tensor(self.tokenizer.encode(prompt_text(p, c, slots)), dtype=torch.long)
                   for p, c in zip(poses, commands)]
            device = batch["pixel_values"].device
            ids_padded, mask = pad_left(ids, self.tokenizer.pad_id)
            batch["input_ids"], batch["attention_mask"] = ids_padded.to(device), mask.to(device)
        if not self.config.action_queries and "target_ids" not in batch and "trajectory" in batch:
            answers = [torch.tensor(self.tokenizer.encode(trajectory_text(t)) + [self.tokenizer.eos_id])
                       for t in batch["trajectory"].double().cpu().numpy()]
            target_ids, target_mask = pad_right(answers, self.tokenizer.pad_id)
            device = batch["trajectory"].device
            batch["target_ids"], batch["target_mask"] = target_ids.to(device), target_mask.to(device)
        return batch

    def forward(self, batch: dict[str, Any]) -> dict[str, Any]:
        config = self.config
        batch = self.prepare(batch)
        image, visual_queries = self._vision(batch["pixel_values"])
        embeddings = self._embed_prompt(batch, image)
        prompt_mask = batch["attention_mask"].bool()
        b, t = prompt_mask.shape
        language = self.backbone.language
        if not config.action_queries:
            return self._text_forward(batch, embeddings, prompt_mask)
        queries = self.action_queries.to(embeddings.dtype).expand(b, -1, -1)
        query_mask = torch.ones(b, queries.shape[1], dtype=torch.bool, device=prompt_mask.device)
        key_mask = torch.cat([prompt_mask, query_mask], dim=1)
        hidden, _ = language(torch.cat([embeddings, queries], dim=1), key_mask, self._positions(key_mask))
        e_ego = self.ego(batch["ego_history"].float())[:, None]
        v_sem = [hidden[layer][:, :t].float() for layer in config.tap_layers]
        e_mem = [torch.cat([e_ego, hidden[layer][:, t:].float()], dim=1) for layer in config.tap_layers]
        out: dict[str, Any] = {}
        v_spatial = None
        if config.spatial_stream:
            assert visual_queries is not None
            v = self.spatial(visual_queries)
            v_spatial = self.to_adapter(v)
            out["spatial_features"] = v
            if config.aux_heads:
                out["bev_semantic"] = self.map_head(v)
                out["agent_states"], out["agent_labels"] = self.agent_head(v)
        refine = v_spatial if config.spatial_refinement else None
        out["trajectory"] = self.adapter(v_sem, ~prompt_mask, e_mem, refine)
        return out

    # ------------------------------------------------------------------ text-decoding baseline

    def _text_forward(self, batch: dict[str, torch.Tensor], embeddings: torch.Tensor,
                      prompt_mask: torch.Tensor) -> dict[str, Any]:
        language = self.backbone.language
        if "target_ids" in batch:  # teacher forcing: logits at the last prompt token onwards
            target_ids = batch["target_ids"]
            target_embeddings = language.embed_tokens(target_ids).to(embeddings.dtype)
            key_mask = torch.cat([prompt_mask, batch["target_mask"].bool()], dim=1)
            sequence = torch.cat([embeddings, target_embeddings], dim=1)
            hidden, _ = language(sequence, key_mask, self._positions(key_mask))
            t = prompt_mask.shape[1]
            logits = language.logits(hidden[-1][:, t - 1:-1])
            return {"text_logits": logits.float()}
        return self._greedy_decode(embeddings, prompt_mask)

    @torch.no_grad()
    def _greedy_decode(self, embeddings: torch.Tensor, key_mask: torch.Tensor) -> dict[str, Any]:
        language = self.backbone.language
        b = embeddings.shape[0]
        positions = self._positions(key_mask)
        hidden, cache = language(embeddings, key_mask, positions)
        last = positions[:, -1:]
        generated: list[torch.Tensor] = []
        device = key_mask.device
        done = torch.zeros(b, dtype=torch.bool, device=device)
        for step in range(self.config.text_max_new_tokens):
            token = language.logits(hidden[-1][:, -1]).argmax(dim=-1)
            token = torch.where(done, torch.full_like(token, self.tokenizer.pad_id), token)
            generated.append(token)
            done |= token == self.tokenizer.eos_id
            if bool(done.all()) or step + 1 == self.config.text_max_new_tokens:
                break
            key_mask = torch.cat([key_mask, torch.ones(b, 1, dtype=torch.bool, device=device)], dim=1)
            last = last + 1
            hidden, cache = language(language.embed_tokens(token[:, None]), key_mask, last, cache)
        ids = torch.stack(generated, dim=1).cpu() if generated else torch.zeros(b, 0, dtype=torch.long)
        texts = [self.tokenizer.decode(row.tolist()) for row in ids]
        parsed = [parse_trajectory(text, self.config.num_poses) for text in texts]
        return {
            "text": texts,
            "text_complete": [complete for _, complete in parsed],
            "trajectory": torch.from_numpy(np.stack([poses for poses, _ in parsed])).to(device),
        }

    # ------------------------------------------------------------------ objective

    def loss(self, batch: dict[str, Any], out: dict[str, Any]) -> dict[str, torch.Tensor]:
        """Named loss parts; ``total`` is what to minimise (see ``losses``)."""
        config = self.config
        if not config.action_queries:
            if "target_ids" not in batch and "trajectory" in batch:
                batch = self.prepare(batch)
            if "text_logits" not in out:
                raise ValueError("s2vla: the text-decoding loss needs a forward with target_ids (teacher forcing)")
            text = losses.text_cross_entropy(out["text_logits"], batch["target_ids"], batch["target_mask"])
            return {"text": text, "total": text}
        parts: dict[str, torch.Tensor] = {}
        target = batch["trajectory"].to(out["trajectory"].dtype)
        parts["trajectory_l1"] = losses.trajectory_l1(out["trajectory"], target)
        parts["smoothness"] = losses.smoothness(out["trajectory"], config.interval_length)
        parts["plan"] = parts["trajectory_l1"] + config.lambda_smooth * parts["smoothness"]
        total = config.lambda_plan * parts["plan"]
        if config.aux_heads:
            parts["map"] = losses.map_cross_entropy(out["bev_semantic"], batch["bev_semantic"], self.map_class_weights)
            parts["agent_l1"], parts["agent_bce"] = losses.agent_losses(
                out["agent_states"], out["agent_labels"], batch["agent_states"].float(),
                batch["agent_labels"].float(), config)
            parts["agent"] = config.lambda_reg * parts["agent_l1"] + config.lambda_cls * parts["agent_bce"]
            total = total + config.lambda_agent * parts["agent"] + config.lambda_map * parts["map"]
        parts["total"] = total
        return parts


    def checkpoint_config(self) -> dict[str, Any]:
        """config.json of a checkpoint of this model (what ``S2VLAAgent`` loads)."""
        return {
            "model": "s2vla",
            "s2vla": self.config.to_dict(),
            "trajectory_sampling": {"num_poses": self.config.num_poses, "interval_length": self.config.interval_length},
        }


def build_model(config: Union[S2VLAConfig, dict[str, Any], str]) -> S2VLA:
    """The trainer's entry point: a config object, a name (``tiny``, ``internvl3-2b``), the
    checkpoint's ``s2vla`` dict, or a training config's model section
    ``{"name": "s2vla-tiny", "ablation": "semantic", <field overrides>}``."""
    if isinstance(config, str):
        config = named_config(config.removeprefix("s2vla-"))
    elif isinstance(config, dict):
        if "name" in config:
            section = dict(config)
            name = str(section.pop("name")).removeprefix("s2vla-")
            init_from = section.pop("init_from", None)
            model = S2VLA(named_config(name, str(section.pop("ablation", "full")), **section))
            if init_from:
                load_weights(model, str(init_from))
            return model
        config = S2VLAConfig.from_dict(config)
    return S2VLA(config)


def load_weights(model: S2VLA, checkpoint_path: str) -> None:
    """Starts from an earlier checkpoint's weights (the next training stage); only LoRA adapters
    the checkpoint lacks may be missing."""
    from s2sim.checkpoint import CheckpointError, load_checkpoint  # noqa: PLC0415

    state_dict, _, checkpoint = load_checkpoint(checkpoint_path)
    try:
        result = model.load_state_dict(state_dict, strict=False)
    except RuntimeError as error:  # shape mismatches
        raise CheckpointError(f"{checkpoint.path}: weights do not fit this model: {error}") from error
    missing = [k for k in result.missing_keys if ".lora_" not in k]
    if missing or result.unexpected_keys:
        raise CheckpointError(f"{checkpoint.path}: weights do not fit this model: missing {missing[:5]}, "
                              f"unexpected {result.unexpected_keys[:5]}")
