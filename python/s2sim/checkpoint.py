"""s2sim's checkpoint convention: a folder with the weights, the hyper-parameters and a hash.

A checkpoint is a folder holding

* ``model.pt``: a torch state dict (``torch.save(model.state_dict())``);
* ``config.json``: the model's hyper-parameters, at least ``model`` (which architecture, e.g.
  ``"ego_status_mlp"``) and ``trajectory_sampling`` (``num_poses``, ``interval_length``);
* ``sha256`` (optional): the SHA-256 of ``model.pt`` in ``sha256sum`` format.

``load_checkpoint`` accepts the folder or the path of its ``model.pt`` (or of any ``.pt`` file
with a ``config.json`` beside it). It always computes the weights' SHA-256 and, when a ``sha256``
file is present, refuses a mismatch (a truncated copy, a file swapped after the hash was taken).
The returned ``Checkpoint(path, sha256)`` is what s2sim records in a run's manifest. Every error
is a ``CheckpointError`` naming the file.
"""

from __future__ import annotations

import hashlib
import json
import os
from pathlib import Path
from typing import Any, Union

from s2sim.agent import Checkpoint

MODEL_FILE = "model.pt"
CONFIG_FILE = "config.json"
SHA256_FILE = "sha256"

PathLike = Union[str, "os.PathLike[str]"]


class CheckpointError(ValueError):
    """A checkpoint that cannot be used; the message names the file."""


def sha256_of(path: PathLike) -> str:
    """The SHA-256 of a file, as 64 lowercase hex digits."""
    digest = hashlib.sha256()
    with open(path, "rb") as f:
        for block in iter(lambda: f.read(1 << 20), b""):
            digest.update(block)
    return digest.hexdigest()


def require(config: dict[str, Any], key: str, config_path: PathLike, kind: type = object) -> Any:
    """``config[key]`` (dotted keys descend into objects), or a CheckpointError naming the file."""
    value: Any = config
    for part in key.split("."):
        if not isinstance(value, dict) or part not in value:
            raise CheckpointError(f"{config_path}: missing key '{key}'")
        value = value[part]
    if kind is float and isinstance(value, int) and not isinstance(value, bool):
        value = float(value)
    if kind is not object and (not isinstance(value, kind) or isinstance(value, bool)):
        raise CheckpointError(
            f"{config_path}: key '{key}' is {value!r}, expected {kind.__name__}"
        )
    return value


def save_checkpoint(directory: PathLike, state_dict: dict[str, Any], config: dict[str, Any]) -> Checkpoint:
    """Writes ``model.pt``, ``config.json`` and ``sha256`` into ``directory`` (created)."""
    import torch

    for key in ("model", "trajectory_sampling.num_poses", "trajectory_sampling.interval_length"):
        require(config, key, "config")
    folder = Path(directory)
    folder.mkdir(parents=True, exist_ok=True)
    model_path = folder / MODEL_FILE
    torch.save(state_dict, model_path)
    with open(folder / CONFIG_FILE, "w", encoding="utf-8") as f:
        json.dump(config, f, indent=2, sort_keys=True)
        f.write("\n")
    sha256 = sha256_of(model_path)
    with open(folder / SHA256_FILE, "w", encoding="utf-8") as f:
        f.write(f"{sha256}  {MODEL_FILE}\n")
    return Checkpoint(path=str(model_path.resolve()), sha256=sha256)


def _model_and_config_paths(path: PathLike) -> tuple[Path, Path]:
    p = Path(path)
    if p.is_dir():
        return p / MODEL_FILE, p / CONFIG_FILE
    if p.suffix == ".pt" or p.name == MODEL_FILE:
        return p, p.parent / CONFIG_FILE
    if not p.exists():
        raise CheckpointError(f"{p}: no such checkpoint folder or .pt file")
    raise CheckpointError(f"{p}: not a checkpoint (expected a folder or a .pt file)")


def config_path_of(path: PathLike) -> Path:
    """The config.json that belongs to a checkpoint folder or ``.pt`` path."""
    return _model_and_config_paths(path)[1]


def load_checkpoint(path: PathLike) -> tuple[dict[str, Any], dict[str, Any], Checkpoint]:
    """Loads a checkpoint folder (or its ``.pt``): ``(state_dict, config, Checkpoint)``."""
    import torch

    model_path, config_path = _model_and_config_paths(path)
    if not model_path.is_file():
        raise CheckpointError(f"{model_path}: missing weights file ({MODEL_FILE}, a torch state dict)")
    if not config_path.is_file():
        raise CheckpointError(f"{config_path}: missing {CONFIG_FILE} beside the weights {model_path}")
    try:
        with open(config_path, encoding="utf-8") as f:
            config = json.load(f)
    except (json.JSONDecodeError, UnicodeDecodeError) as error:
        raise CheckpointError(f"{config_path}: not valid JSON: {error}") from error
    if not isinstance(config, dict):
        raise CheckpointError(f"{config_path}: expected a JSON object")
    require(config, "model", config_path, str)
    require(config, "trajectory_sampling.num_poses", config_path, int)
    require(config, "trajectory_sampling.interval_length", config_path, float)

    sha256 = sha256_of(model_path)
    sha_path = model_path.parent / SHA256_FILE
    if sha_path.is_file():
        recorded = sha_path.read_text(encoding="utf-8").split()
        expected = recorded[0].lower() if recorded else ""
        if expected != sha256:
            raise CheckpointError(
                f"{model_path}: SHA-256 mismatch: the file hashes to {sha256}, "
                f"{sha_path} records {expected or '(nothing)'}"
            )
    try:
        state_dict = torch.load(model_path, map_location="cpu")
    except Exception as error:  # noqa: BLE001 - torch raises many types for a bad file
        raise CheckpointError(f"{model_path}: cannot load the state dict: {error}") from error
    if not isinstance(state_dict, dict):
        raise CheckpointError(f"{model_path}: expected a state dict, found {type(state_dict).__name__}")
    return state_dict, config, Checkpoint(path=str(model_path.resolve()), sha256=sha256)
