"""S2-VLA (``reference/000_5c3575f52d70f23b.txt``): semantic and spatial streams, dual-stream adapter.

Modules, one job each: ``config`` (the ``tiny`` and ``internvl3-2b`` configurations and Table II
switches), ``tiling`` (InternVL's dynamic tiling of CAM_F0), ``prompt`` (ReCogDrive's prompt, the
text answer, ``tiny``'s tokenizer), ``backbone`` (ViT / LLM stand-ins, pixel shuffle, the
transformers loader), ``spatial`` (spatial stream, map and agent heads), ``adapter`` (the planning
adapter), ``losses`` (matching: ``s2sim.models.matching``), ``model`` (``S2VLA``, ``build_model``),
``features`` (AgentInput -> batch), ``agent`` (``S2VLAAgent``), ``checkpoints`` (random init).

The trainer contract (docs/models.md): ``build_model(config) -> nn.Module`` with
``forward(batch) -> dict`` and ``loss(batch, out) -> dict[str, Tensor]`` holding ``total``.
Importing this package does not import torch.
"""

from typing import Any


def build_model(config: Any) -> Any:
    """``S2VLA`` for a config (an ``S2VLAConfig``, its dict or a name: ``tiny``, ``internvl3-2b``)."""
    from s2sim.models.s2vla.model import build_model as build  # noqa: PLC0415 - keeps torch lazy

    return build(config)


__all__ = ["build_model"]
