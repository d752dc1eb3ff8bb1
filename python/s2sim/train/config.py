"""Training configs: a JSON file (or YAML, when python3-yaml is installed) validated here.

Every problem is a ``TrainConfigError`` naming the file and the key. Relative paths (``data.train``,
``data.val``, ``out``) are relative to the current directory, as on any command line.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any, Optional

DEFAULTS: dict[str, Any] = {
    "seed": 0,
    "threads": 1,
    "deterministic": True,
    "device": "cpu",
    "batch_size": 64,
    "steps": None,
    "epochs": None,
    "optimizer": {"name": "adamw", "lr": 1e-4, "weight_decay": 0.0, "betas": [0.9, 0.999]},
    "schedule": {"name": "constant", "warmup_steps": 0, "min_lr": 0.0},
    "grad_clip_norm": None,
    "log_every": 10,
    "val_every": 0,
    "val_batches": None,
    "checkpoint_every": 500,
    "keep_checkpoints": 2,
    "shuffle_window_shards": 4,
}
SCHEDULES = ("constant", "cosine")
OPTIMIZERS = ("adamw",)


class TrainConfigError(ValueError):
    """A training config that cannot be used; the message names the file and the key."""


def _merge(defaults: dict[str, Any], given: dict[str, Any]) -> dict[str, Any]:
    out = dict(defaults)
    for key, value in given.items():
        out[key] = _merge(defaults[key], value) if isinstance(defaults.get(key), dict) and isinstance(value, dict) else value
    return out


def read_config_file(path: str) -> dict[str, Any]:
    file = Path(path)
    if not file.is_file():
        raise TrainConfigError(f"{path}: no such config file")
    text = file.read_text(encoding="utf-8")
    if file.suffix in (".yaml", ".yml"):
        try:
            import yaml
        except ImportError as error:
            raise TrainConfigError(f"{path}: YAML needs python3-yaml; use a .json config instead") from error
        try:
            config = yaml.safe_load(text)
        except yaml.YAMLError as error:
            raise TrainConfigError(f"{path}: not valid YAML: {error}") from error
    else:
        try:
            config = json.loads(text)
        except json.JSONDecodeError as error:
            raise TrainConfigError(f"{path}: not valid JSON: {error}") from error
    if not isinstance(config, dict):
        raise TrainConfigError(f"{path}: expected an object at the top level")
    return config


def _number(config: dict[str, Any], key: str, source: str, kind: type, minimum: float, optional: bool = False) -> None:
    section, _, name = key.rpartition(".")
    holder = config[section] if section else config
    value = holder.get(name)
    if value is None and optional:
        return
    if kind is float and isinstance(value, int) and not isinstance(value, bool):
        value = holder[name] = float(value)
    if not isinstance(value, kind) or isinstance(value, bool) or value < minimum:
        raise TrainConfigError(f"{source}: '{key}' is {value!r}, expected {kind.__name__} >= {minimum}")


def resolve(given: dict[str, Any], source: str = "config") -> dict[str, Any]:
    """Fills defaults and validates; ``source`` names the file in messages."""
    known = set(DEFAULTS) | {"model", "data", "out"}
    unknown = sorted(set(given) - known)
    if unknown:
        raise TrainConfigError(f"{source}: unknown key(s) {unknown} (known: {', '.join(sorted(known))})")
    config = _merge(DEFAULTS, given)
    model = config.get("model")
    if not isinstance(model, dict) or not isinstance(model.get("name"), str):
        raise TrainConfigError(f"{source}: 'model' must be an object with a 'name' (ego_mlp, transfuser, transfuser-mini, s2vla-tiny, ...)")
    data = config.get("data")
    if not isinstance(data, dict) or not isinstance(data.get("train"), str):
        raise TrainConfigError(f"{source}: 'data.train' must name a sample directory")
    if data.get("val") is not None and not isinstance(data["val"], str):
        raise TrainConfigError(f"{source}: 'data.val' must name a sample directory or be null")
    if not isinstance(config.get("out"), str):
        raise TrainConfigError(f"{source}: 'out' must name the run directory")
    if (config["steps"] is None) == (config["epochs"] is None):
        raise TrainConfigError(f"{source}: give exactly one of 'steps' and 'epochs'")
    _number(config, "steps", source, int, 1, optional=True)
    _number(config, "epochs", source, int, 1, optional=True)
    _number(config, "seed", source, int, 0)
    _number(config, "threads", source, int, 1, optional=True)
    _number(config, "batch_size", source, int, 1)
    _number(config, "log_every", source, int, 1)
    _number(config, "val_every", source, int, 0)
    _number(config, "val_batches", source, int, 1, optional=True)
    _number(config, "checkpoint_every", source, int, 1)
    _number(config, "keep_checkpoints", source, int, 1)
    _number(config, "shuffle_window_shards", source, int, 1)
    _number(config, "grad_clip_norm", source, float, 0.0, optional=True)
    _number(config, "optimizer.lr", source, float, 0.0)
    _number(config, "optimizer.weight_decay", source, float, 0.0)
    _number(config, "schedule.warmup_steps", source, int, 0)
    _number(config, "schedule.min_lr", source, float, 0.0)
    if config["optimizer"].get("name") not in OPTIMIZERS:
        raise TrainConfigError(f"{source}: 'optimizer.name' is {config['optimizer'].get('name')!r}, known: {', '.join(OPTIMIZERS)}")
    if config["schedule"].get("name") not in SCHEDULES:
        raise TrainConfigError(f"{source}: 'schedule.name' is {config['schedule'].get('name')!r}, known: {', '.join(SCHEDULES)}")
    betas = config["optimizer"].get("betas")
    if not (isinstance(betas, list) and len(betas) == 2 and all(isinstance(b, (int, float)) and 0 <= b < 1 for b in betas)):
        raise TrainConfigError(f"{source}: 'optimizer.betas' must be two numbers in [0, 1)")
    if not isinstance(config["device"], str) or not config["device"].split(":")[0] in ("cpu", "cuda"):
        raise TrainConfigError(f"{source}: 'device' is {config['device']!r}, expected cpu, cuda or cuda:N")
    if not isinstance(config["deterministic"], bool):
        raise TrainConfigError(f"{source}: 'deterministic' must be true or false")
    return config


def load_config(path: str, overrides: Optional[dict[str, Any]] = None) -> dict[str, Any]:
    """Reads, applies command-line overrides (dotted keys), fills defaults and validates."""
    config = read_config_file(path)
    for key, value in (overrides or {}).items():
        holder = config
        parts = key.split(".")
        for part in parts[:-1]:
            holder = holder.setdefault(part, {})
        holder[parts[-1]] = value
        if key == "steps":
            config.pop("epochs", None)
        if key == "epochs":
            config.pop("steps", None)
    return resolve(config, path)
