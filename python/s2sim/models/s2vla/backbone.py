"""The vision-language backbone behind one interface: pure-torch stand-ins, or InternVL3-2B.

``VisionEncoder`` turns 448x448 tiles into ``[CLS; patches]`` embeddings (``embed``) and runs its
layers over any sequence (``encode``), so the spatial stream can put its visual queries in front
(``[Q_vis; CLS; patches]``). ``LanguageModel`` embeds token ids, runs the decoder over embeddings
and returns every layer's hidden states (index 0 = embeddings, l = output of layer l), with an
optional key/value cache for greedy decoding. ``image_tokens`` is InternVL's pixel shuffle
(scale 0.5: 32x32 patches of C -> 16x16 tokens of 4C) and MLP projector.

The real InternVL3-2B goes through ``transformers`` (imported only when it is asked for); the
stand-ins below are plain pre-norm transformers whose attention and MLP widths are settable, so
``internvl3-2b``'s interface shapes can be exercised without 2 B parameters.
"""

from __future__ import annotations

import math
from typing import Any, Optional

import torch
import torch.nn.functional as F
from torch import nn

from s2sim.models.s2vla.config import S2VLAConfig

KVCache = list[tuple[torch.Tensor, torch.Tensor]]


class Block(nn.Module):
    """Pre-norm transformer layer with ``attn_dim``-wide attention and an ``mlp_dim`` GELU MLP."""

    def __init__(self, dim: int, heads: int, attn_dim: int, mlp_dim: int) -> None:
        super().__init__()
        if attn_dim % heads:
            raise ValueError(f"Block: attn_dim {attn_dim} is not a multiple of heads {heads}")
        self.heads = heads
        self.norm1 = nn.LayerNorm(dim)
        self.qkv = nn.Linear(dim, 3 * attn_dim)
        self.out = nn.Linear(attn_dim, dim)
        self.norm2 = nn.LayerNorm(dim)
        self.mlp = nn.Sequential(nn.Linear(dim, mlp_dim), nn.GELU(), nn.Linear(mlp_dim, dim))

    def forward(self, x: torch.Tensor, bias: Optional[torch.Tensor] = None,
                cache: Optional[tuple[torch.Tensor, torch.Tensor]] = None
                ) -> tuple[torch.Tensor, tuple[torch.Tensor, torch.Tensor]]:
        """``bias``: (B * heads, Tq, Tk) additive mask (0 or -inf-like); ``cache``: earlier keys, values."""
        b, t, _ = x.shape
        q, k, v = self.qkv(self.norm1(x)).chunk(3, dim=-1)
        q, k, v = (z.reshape(b, t, self.heads, -1).transpose(1, 2).reshape(b * self.heads, t, -1) for z in (q, k, v))
        if cache is not None:
            k = torch.cat([cache[0], k], dim=1)
            v = torch.cat([cache[1], v], dim=1)
        scale = 1.0 / math.sqrt(q.shape[-1])
        # One fused multiply-add with the mask: long prompts (2,400 tokens) make each extra
        # full-size temporary costly.
        if bias is None:
            scores = torch.bmm(q, k.transpose(1, 2)).mul_(scale)
        else:
            scores = torch.baddbmm(bias, q, k.transpose(1, 2), alpha=scale)
        attended = torch.bmm(scores.softmax(dim=-1), v)
        attended = attended.reshape(b, self.heads, t, -1).transpose(1, 2).reshape(b, t, -1)
        x = x + self.out(attended)
        return x + self.mlp(self.norm2(x)), (k, v)


class VisionEncoder(nn.Module):
    """InternViT's interface: ``embed`` (tiles -> [CLS; patches] + positions), ``encode`` (layers)."""

    def __init__(self, config: S2VLAConfig) -> None:
        super().__init__()
        self.pool = max(config.vit_pool, 1)
        self.pooled_size = config.image_size // self.pool
        side = self.pooled_size // config.vit_patch
        self.dim = config.vit_dim
        if config.projector_rank:  # stand-in: a cheap factorised patch embedding of the same shapes
            self.patch = nn.Sequential(
                nn.Conv2d(3, config.projector_rank, config.vit_patch, config.vit_patch),
                nn.Conv2d(config.projector_rank, config.vit_dim, 1))
        else:
            self.patch = nn.Conv2d(3, config.vit_dim, config.vit_patch, config.vit_patch)
        self.cls = nn.Parameter(torch.zeros(1, 1, config.vit_dim))
        self.position = nn.Parameter(torch.randn(1, 1 + side * side, config.vit_dim) * 0.02)
        self.layers = nn.ModuleList(
            Block(config.vit_dim, config.vit_heads, config.vit_attn_dim, config.vit_mlp_dim)
            for _ in range(config.vit_layers))

    def embed(self, tiles: torch.Tensor) -> torch.Tensor:
        """448 px tiles, or tiles already average-pooled to 448 / vit_pool (compact training samples)."""
        if self.pool > 1 and tiles.shape[-1] != self.pooled_size:
            tiles = F.avg_pool2d(tiles, self.pool)
        patches = self.patch(tiles).flatten(2).transpose(1, 2)
        cls = self.cls.expand(patches.shape[0], -1, -1)
        return torch.cat([cls, patches], dim=1) + self.position

    def encode(self, x: torch.Tensor) -> torch.Tensor:
        for layer in self.layers:
            x, _ = layer(x)
        return x


def pixel_shuffle(x: torch.Tensor, scale: float = 0.5) -> torch.Tensor:
    """InternVL's pixel shuffle (ps_version v2) of (N, S, S, C) -> (N, S*scale, S*scale, C/scale^2)."""
    n, w, h, c = x.shape
    x = x.reshape(n, w, int(h * scale), int(c / scale))
    x = x.permute(0, 2, 1, 3).reshape(n, int(h * scale), int(w * scale), int(c / (scale * scale)))
    return x.permute(0, 2, 1, 3).contiguous()


class Projector(nn.Module):
    """InternVL's ``mlp1``: LayerNorm(4C), Linear(4C, D), GELU, Linear(D, D) (low-rank in stand-ins)."""

    def __init__(self, in_dim: int, out_dim: int, rank: int = 0) -> None:
        super().__init__()
        first: nn.Module = (nn.Sequential(nn.Linear(in_dim, rank), nn.Linear(rank, out_dim)) if rank
                            else nn.Linear(in_dim, out_dim))
        second: nn.Module = (nn.Sequential(nn.Linear(out_dim, rank), nn.Linear(rank, out_dim)) if rank
                             else nn.Linear(out_dim, out_dim))
        self.net = nn.Sequential(nn.LayerNorm(in_dim), first, nn.GELU(), second)

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        return self.net(x)


def image_tokens(patch_tokens: torch.Tensor, projector: nn.Module, scale: float) -> torch.Tensor:
    """(N, S*S, C) ViT patch tokens (CLS removed) -> (N, (S*scale)^2, D) LLM image tokens."""
    n, count, c = patch_tokens.shape
    side = int(round(count ** 0.5))
    shuffled = pixel_shuffle(patch_tokens.reshape(n, side, side, c), scale)
    return projector(shuffled.reshape(n, -1, shuffled.shape[-1]))


class LanguageModel(nn.Module):
    """A causal decoder standing in for Qwen2.5: learned positions, pre-norm blocks, tied LM head."""

    def __init__(self, config: S2VLAConfig, vocab_size: int) -> None:
        super().__init__()
        self.dim = config.llm_dim
        self.num_layers = config.llm_layers
        self.tokens = nn.Embedding(vocab_size, config.llm_dim)
        self.position = nn.Embedding(config.llm_max_positions, config.llm_dim)
        self.layers = nn.ModuleList(
            Block(config.llm_dim, config.llm_heads, config.llm_attn_dim, config.llm_mlp_dim)
            for _ in range(config.llm_layers))
        self.norm = nn.LayerNorm(config.llm_dim)
        # Small embeddings (GPT-style 0.02) keep the tied LM head's initial logits near uniform.
        nn.init.normal_(self.tokens.weight, std=0.02)
        nn.init.normal_(self.position.weight, std=0.02)

    def embed_tokens(self, ids: torch.Tensor) -> torch.Tensor:
        return self.tokens(ids)

    def forward(self, embeddings: torch.Tensor, key_mask: torch.Tensor,
                positions: torch.Tensor, cache: Optional[KVCache] = None
                ) -> tuple[list[torch.Tensor], KVCache]:
        """``key_mask``: (B, T_cache + T) bool over every key so far; returns hidden states, cache."""
        b, t = embeddings.shape[:2]
        total = key_mask.shape[1]
        causal = torch.ones(t, total, dtype=torch.bool, device=embeddings.device).tril(total - t)
        allowed = causal[None] & key_mask[:, None, :]
        bias = torch.zeros(allowed.shape, dtype=embeddings.dtype, device=embeddings.device)
        bias.masked_fill_(~allowed, torch.finfo(embeddings.dtype).min)
        heads = self.layers[0].heads if len(self.layers) else 1
        bias = bias.repeat_interleave(heads, dim=0) if heads > 1 else bias
        x = embeddings + self.position(positions.clamp(max=self.position.num_embeddings - 1))
        hidden = [x]
        new_cache: KVCache = []
        for i, layer in enumerate(self.layers):
            x, kv = layer(x, bias, cache[i] if cache else None)
            hidden.append(x)
            new_cache.append(kv)
        return hidden, new_cache

    def logits(self, hidden: torch.Tensor) -> torch.Tensor:
        return self.norm(hidden) @ self.tokens.weight.t()


class Backbone(nn.Module):
    """The stand-in backbone: vision encoder, projector and language model of one config."""

    def __init__(self, config: S2VLAConfig, vocab_size: int) -> None:
        super().__init__()
        self.vision = VisionEncoder(config)
        self.projector = Projector(4 * config.vit_dim, config.llm_dim, config.projector_rank)
        self.language = LanguageModel(config, vocab_size)
        self.scale = config.downsample_ratio


class HFInternVLBackbone(nn.Module):
    """InternVL3-2B from a local checkpoint folder, through ``transformers`` (trust_remote_code).

    Exposes the same ``vision`` / ``projector`` / ``language`` interface as ``Backbone``. Needs
    the ``transformers`` package, the checkpoint and, in practice, a GPU; not exercised in s2sim's
    tests (neither is available offline).
    """

    def __init__(self, path: str, dtype: torch.dtype = torch.bfloat16) -> None:
        super().__init__()
        try:
            from transformers import AutoModel, AutoTokenizer  # noqa: PLC0415 - optional dependency
        except ImportError as error:
            raise ImportError("s2vla: backbone internvl3-2b with internvl_path needs the 'transformers' "
                              "package (pip install transformers)") from error
        model = AutoModel.from_pretrained(path, torch_dtype=dtype, trust_remote_code=True,
                                          low_cpu_mem_usage=True)
        self.tokenizer = HFTokenizer(AutoTokenizer.from_pretrained(path, trust_remote_code=True, use_fast=False))
        self.vision = _HFVision(model.vision_model)
        self.projector = model.mlp1
        self.language = _HFLanguage(model.language_model)
        self.scale = float(model.downsample_ratio)


class _HFVision(nn.Module):
    def __init__(self, vision_model: Any) -> None:
        super().__init__()
        self.model = vision_model
        self.dim = int(vision_model.config.hidden_size)

    def embed(self, tiles: torch.Tensor) -> torch.Tensor:
        return self.model.embeddings(tiles.to(self.model.embeddings.patch_embedding.weight.dtype))

    def encode(self, x: torch.Tensor) -> torch.Tensor:
        return self.model.encoder(inputs_embeds=x, output_hidden_states=False, return_dict=True).last_hidden_state


class _HFLanguage(nn.Module):
    def __init__(self, causal_lm: Any) -> None:
        super().__init__()
        self.model = causal_lm
        self.dim = int(causal_lm.config.hidden_size)
        self.num_layers = int(causal_lm.config.num_hidden_layers)

    def embed_tokens(self, ids: torch.Tensor) -> torch.Tensor:
        return self.model.get_input_embeddings()(ids)

    def forward(self, embeddings: torch.Tensor, key_mask: torch.Tensor, positions: torch.Tensor,
                cache: Optional[Any] = None) -> tuple[list[torch.Tensor], Any]:
        out = self.model.model(inputs_embeds=embeddings, attention_mask=key_mask.long(), position_ids=positions,
                               past_key_values=cache, use_cache=True, output_hidden_states=True, return_dict=True)
        return list(out.hidden_states), out.past_key_values

    def logits(self, hidden: torch.Tensor) -> torch.Tensor:
        # hidden_states[-1] of a HF decoder is already normalised; earlier taps are not used here.
        return self.model.lm_head(hidden)


class HFTokenizer:
    """A ``transformers`` tokenizer behind TinyTokenizer's interface (encode, decode, special ids)."""

    def __init__(self, tokenizer: Any) -> None:
        self._tokenizer = tokenizer
        self.pad_id = int(tokenizer.pad_token_id if tokenizer.pad_token_id is not None else tokenizer.eos_token_id)
        self.eos_id = int(tokenizer.eos_token_id)
        self.img_context_id = int(tokenizer.convert_tokens_to_ids("<IMG_CONTEXT>"))
        self.vocab_size = len(tokenizer)

    def encode(self, text: str) -> list[int]:
        return list(self._tokenizer(text, add_special_tokens=False)["input_ids"])

    def decode(self, ids: Any) -> str:
        return str(self._tokenizer.decode(list(ids), skip_special_tokens=True))
