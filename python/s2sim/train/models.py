"""Model names of training configs -> the package whose ``build_model(model_section)`` builds it.

The contract (docs/models.md): ``build_model(config) -> nn.Module`` with ``forward(batch) ->
dict`` and ``loss(batch, out) -> dict`` holding ``"total"``; ``checkpoint_config() -> dict`` (the
checkpoint's config.json) is optional.
"""

from __future__ import annotations

import importlib
from typing import Any

from torch import nn

PACKAGES: dict[str, str] = {
    "ego_mlp": "s2sim.models.ego_status_mlp",
    "transfuser": "s2sim.models.transfuser",
    "transfuser-mini": "s2sim.models.transfuser",
}
#: Every name with this prefix goes to the S2-VLA package (s2vla-tiny, s2vla-internvl3-2b, ...).
S2VLA_PREFIX, S2VLA_PACKAGE = "s2vla", "s2sim.models.s2vla"


def package_of(name: str) -> str:
    if name in PACKAGES:
        return PACKAGES[name]
    if name.startswith(S2VLA_PREFIX):
        return S2VLA_PACKAGE
    raise ValueError(f"model '{name}' is unknown (known: {', '.join(PACKAGES)}, {S2VLA_PREFIX}-*)")


def build_model(section: dict[str, Any]) -> nn.Module:
    module = importlib.import_module(package_of(section["name"]))
    model = module.build_model(dict(section))
    for method in ("forward", "loss"):
        if not callable(getattr(model, method, None)):
            raise TypeError(f"{module.__name__}.build_model returned a {type(model).__name__} without {method}()")
    return model


def checkpoint_config(model: nn.Module, section: dict[str, Any], num_poses: int, interval_s: float) -> dict[str, Any]:
    """The checkpoint's config.json: the model's own if it says, else the training section."""
    method = getattr(model, "checkpoint_config", None)
    if callable(method):
        return dict(method())
    config = {k: v for k, v in section.items() if k != "name"}
    config["model"] = section["name"]
    config["trajectory_sampling"] = {"num_poses": num_poses, "interval_length": interval_s}
    return config
