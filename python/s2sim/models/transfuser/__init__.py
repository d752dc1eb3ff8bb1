"""NAVSIM's TransFuser (navsim/agents/transfuser), full size and a ``mini`` width for CPUs.

* ``config``: hyper-parameters (NAVSIM's defaults; ``config_for("mini")``);
* ``resnet``, ``fusion``, ``backbone``, ``model``: the network (55,970,149 parameters at full
  size, 1,734,901 mini);
* ``matching``, ``loss``: Hungarian matching and NAVSIM's weighted loss;
* ``features``: inputs from an AgentInput (NAVSIM's TransfuserFeatureBuilder);
* ``agent``: ``TransfuserAgent``, the AbstractAgent serving a checkpoint;
* ``python3 -m s2sim.models.transfuser init --out DIR [--size mini] [--seed N]`` writes a
  RANDOMLY INITIALISED, UNTRAINED checkpoint (tests and demos only).

``build_model(config)`` is the training contract (docs/models.md): ``config`` is a training
config's model section, ``{"name": "transfuser" | "transfuser-mini", ...field overrides}``.
"""

from __future__ import annotations

from typing import Any

from s2sim.models.transfuser.config import MODEL_NAME, TransfuserConfig, config_for, config_from_dict
from s2sim.models.transfuser.model import TransfuserModel


def build_model(config: dict[str, Any]) -> TransfuserModel:
    values = dict(config)
    name = values.pop("name", MODEL_NAME)
    if name == "transfuser-mini":
        values.setdefault("size", "mini")
    elif name != MODEL_NAME:
        raise ValueError(f"transfuser: model name '{name}' is not transfuser or transfuser-mini")
    return TransfuserModel(config_from_dict(values))


__all__ = ["MODEL_NAME", "TransfuserConfig", "TransfuserModel", "build_model", "config_for", "config_from_dict"]
