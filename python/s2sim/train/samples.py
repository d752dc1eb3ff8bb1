"""s2sim's on-disk training samples (docs/models.md, "Sample format") and a torch Dataset.

A sample directory holds ``index.json`` and shards ``shard-NNNNN.npz`` (``np.savez_compressed``,
no pickled objects). Every array in a shard has the shard's sample count as its first axis:

=================== ===================== ======== ==================================================
key                 shape per sample      dtype    content
=================== ===================== ======== ==================================================
``token``           ()                    <U64     the scene token
``ego_status``      (8,)                  float32  current frame: vx, vy, ax, ay, command one-hot (4)
``ego_history``     (4, 7)                float32  per history frame, oldest first: x, y, heading
                                                   (relative to now), vx, vy, ax, ay
``trajectory``      (num_poses, 3)        float32  the human's future poses, current rear-axle frame
``transfuser_camera`` (256, 1024, 3)      uint8    features transfuser: stitched l0 | f0 | r0
``lidar_histogram`` (256, 256)            float32  features transfuser: [x bin][y bin], 0..1
``bev_semantic``    (128, 256)            uint8    features transfuser, s2vla: 7-class BEV target
``agent_states``    (30, 5)               float32  features transfuser, s2vla: x, y, heading, l, w
``agent_labels``    (30,)                 uint8    1 for a valid box
``cam_f0_tiles``    (9, 3, S, S)          uint8    features s2vla: CAM_F0's InternVL patches before
                                                   normalisation, S = 448 / vit_pool (112: tiny)
=================== ===================== ======== ==================================================

Feature sets add keys (the S2-VLA section of docs/models.md lists its own); a reader takes what
its model needs. ``index.json``::

    {"format": "s2sim-samples", "version": 1, "features": "transfuser", "num_poses": 8,
     "interval_s": 0.5, "num_samples": 1000, "shards": [{"file": "shard-00000.npz", "count": 64}, ...],
     "source": {...}}

Only numpy and the standard library are needed to write or read the files; ``SampleDataset``
adds torch.
"""

from __future__ import annotations

import json
import os
from pathlib import Path
from typing import Any, Iterator, Optional, Sequence, Union

import numpy as np

FORMAT = "s2sim-samples"
VERSION = 1
INDEX_FILE = "index.json"
FEATURE_SETS: dict[str, tuple[str, ...]] = {
    "ego_mlp": ("token", "ego_status", "ego_history", "trajectory"),
    "transfuser": (
        "token",
        "ego_status",
        "ego_history",
        "trajectory",
        "transfuser_camera",
        "lidar_histogram",
        "bev_semantic",
        "agent_states",
        "agent_labels",
    ),
    "s2vla": (
        "token",
        "ego_status",
        "ego_history",
        "trajectory",
        "cam_f0_tiles",
        "bev_semantic",
        "agent_states",
        "agent_labels",
    ),
}
#: S2-VLA's 9 patches (8 tiles of a 1920x1080 CAM_F0 and the thumbnail); the side is 448 / vit_pool.
S2VLA_PATCHES = 9
S2VLA_FULL_TILE = 448
#: Shapes per sample of the documented keys (num_poses = 8); the writer checks them.
KEY_SPECS: dict[str, tuple[str, tuple[int, ...]]] = {
    "ego_status": ("float32", (8,)),
    "ego_history": ("float32", (4, 7)),
    "transfuser_camera": ("uint8", (256, 1024, 3)),
    "lidar_histogram": ("float32", (256, 256)),
    "bev_semantic": ("uint8", (128, 256)),
    "agent_states": ("float32", (30, 5)),
    "agent_labels": ("uint8", (30,)),
}

PathLike = Union[str, "os.PathLike[str]"]


class SampleFormatError(ValueError):
    """A sample directory or shard that cannot be read; the message names the file."""


class SampleWriter:
    """Writes samples into shards of ``shard_size``; ``close()`` writes ``index.json`` last.

    ``index.json`` is written through a temporary file and a rename, so a directory with an index
    always has complete shards.
    """

    def __init__(self, directory: PathLike, features: str, num_poses: int = 8, interval_s: float = 0.5,
                 shard_size: int = 64, source: Optional[dict[str, Any]] = None) -> None:
        if shard_size < 1:
            raise ValueError(f"SampleWriter: shard_size {shard_size} must be >= 1")
        self.directory = Path(directory)
        self.directory.mkdir(parents=True, exist_ok=True)
        self.features = features
        self.num_poses = num_poses
        self.interval_s = interval_s
        self.shard_size = shard_size
        self.source = dict(source or {})
        self._pending: list[dict[str, np.ndarray]] = []
        self._shards: list[dict[str, Any]] = []

    def add(self, sample: dict[str, Any]) -> None:
        required = FEATURE_SETS.get(self.features, ("token", "ego_status", "trajectory"))
        missing = [k for k in required if k not in sample]
        if missing:
            raise ValueError(f"sample {sample.get('token', '?')}: missing key(s) {missing} of feature set '{self.features}'")
        checked: dict[str, np.ndarray] = {}
        for key, value in sample.items():
            array = np.asarray(value)
            spec = KEY_SPECS.get(key)
            if key == "trajectory":
                spec = ("float32", (self.num_poses, 3))
            if key == "cam_f0_tiles":
                side = array.shape[-1] if array.ndim == 4 else 0
                if side < 1 or S2VLA_FULL_TILE % side:
                    raise ValueError(f"sample {sample.get('token', '?')}: cam_f0_tiles has shape {array.shape}, "
                                     f"expected (9, 3, S, S) with S dividing 448")
                spec = ("uint8", (S2VLA_PATCHES, 3, side, side))
            if spec is not None:
                if array.shape != spec[1]:
                    raise ValueError(f"sample {sample.get('token', '?')}: {key} has shape {array.shape}, expected {spec[1]}")
                array = array.astype(spec[0], copy=False)
            checked[key] = array
        checked["token"] = np.asarray(str(sample["token"]), dtype="<U64")
        self._pending.append(checked)
        if len(self._pending) == self.shard_size:
            self._flush()

    def _flush(self) -> None:
        if not self._pending:
            return
        name = f"shard-{len(self._shards):05d}.npz"
        keys = sorted(self._pending[0])
        arrays = {k: np.stack([s[k] for s in self._pending]) for k in keys}
        temporary = self.directory / f".{name}.tmp.npz"
        np.savez_compressed(temporary, **arrays)
        os.replace(temporary, self.directory / name)
        self._shards.append({"file": name, "count": len(self._pending)})
        self._pending = []

    def close(self) -> dict[str, Any]:
        self._flush()
        index = {
            "format": FORMAT,
            "version": VERSION,
            "features": self.features,
            "num_poses": self.num_poses,
            "interval_s": self.interval_s,
            "num_samples": sum(s["count"] for s in self._shards),
            "shards": self._shards,
            "source": self.source,
        }
        temporary = self.directory / f".{INDEX_FILE}.tmp"
        temporary.write_text(json.dumps(index, indent=2) + "\n", encoding="utf-8")
        os.replace(temporary, self.directory / INDEX_FILE)
        return index


def read_index(directory: PathLike) -> dict[str, Any]:
    """The validated ``index.json`` of a sample directory."""
    path = Path(directory) / INDEX_FILE
    if not path.is_file():
        raise SampleFormatError(f"{path}: missing (not a sample directory; write one with s2sim dataset export)")
    try:
        index = json.loads(path.read_text(encoding="utf-8"))
    except json.JSONDecodeError as error:
        raise SampleFormatError(f"{path}: not valid JSON: {error}") from error
    if not isinstance(index, dict) or index.get("format") != FORMAT:
        raise SampleFormatError(f"{path}: format is not '{FORMAT}'")
    if index.get("version") != VERSION:
        raise SampleFormatError(f"{path}: version {index.get('version')!r}, this reader knows {VERSION}")
    shards = index.get("shards")
    if not isinstance(shards, list) or not all(
        isinstance(s, dict) and isinstance(s.get("file"), str) and isinstance(s.get("count"), int) and s["count"] > 0
        for s in shards
    ):
        raise SampleFormatError(f"{path}: 'shards' must be a list of {{file, count > 0}}")
    if sum(s["count"] for s in shards) != index.get("num_samples"):
        raise SampleFormatError(f"{path}: num_samples {index.get('num_samples')!r} is not the sum of the shard counts")
    return index


def load_shard(directory: PathLike, entry: dict[str, Any], keys: Optional[Sequence[str]] = None) -> dict[str, np.ndarray]:
    """Every array (or ``keys``) of one shard, checked against its count in the index."""
    path = Path(directory) / entry["file"]
    try:
        with np.load(path, allow_pickle=False) as archive:
            wanted = list(archive.files) if keys is None else list(keys)
            missing = [k for k in wanted if k not in archive.files]
            if missing:
                raise SampleFormatError(f"{path}: missing array(s) {missing} (has {sorted(archive.files)})")
            arrays = {k: archive[k] for k in wanted}
    except (OSError, ValueError) as error:
        if isinstance(error, SampleFormatError):
            raise
        raise SampleFormatError(f"{path}: cannot read the shard: {error}") from error
    for key, array in arrays.items():
        if array.shape[:1] != (entry["count"],):
            raise SampleFormatError(f"{path}: {key} has {array.shape[:1]} samples, the index says {entry['count']}")
    return arrays


class SampleDataset:
    """A ``torch.utils.data.Dataset`` over a sample directory: item i is a dict of tensors.

    Shards are decoded whole and the last ``cache_shards`` are kept, so read in shard-aware order
    (``s2sim.train.trainer`` shuffles shards, then samples within a window of shards). ``token``
    stays a string.
    """

    def __init__(self, directory: PathLike, keys: Optional[Sequence[str]] = None, cache_shards: int = 4) -> None:
        self.directory = Path(directory)
        self.index = read_index(directory)
        self.keys = None if keys is None else list(keys)
        self.cache_shards = max(1, cache_shards)
        self.shard_starts = np.cumsum([0] + [s["count"] for s in self.index["shards"]])
        self._cache: dict[int, dict[str, np.ndarray]] = {}

    def __len__(self) -> int:
        return int(self.shard_starts[-1])

    def shard_of(self, i: int) -> int:
        return int(np.searchsorted(self.shard_starts, i, side="right") - 1)

    def shard_ranges(self) -> list[range]:
        return [range(int(a), int(b)) for a, b in zip(self.shard_starts[:-1], self.shard_starts[1:])]

    def _shard(self, shard: int) -> dict[str, np.ndarray]:
        if shard not in self._cache:
            if len(self._cache) >= self.cache_shards:
                self._cache.pop(next(iter(self._cache)))
            self._cache[shard] = load_shard(self.directory, self.index["shards"][shard], self.keys)
        return self._cache[shard]

    def __getitem__(self, i: int) -> dict[str, Any]:
        import torch

        if not 0 <= i < len(self):
            raise IndexError(f"{self.directory}: sample {i} out of range 0..{len(self) - 1}")
        shard = self.shard_of(i)
        arrays = self._shard(shard)
        row = i - int(self.shard_starts[shard])
        item: dict[str, Any] = {}
        for key, array in arrays.items():
            item[key] = str(array[row]) if key == "token" else torch.from_numpy(np.array(array[row]))
        return item

    def __iter__(self) -> Iterator[dict[str, Any]]:
        return (self[i] for i in range(len(self)))


def collate(items: list[dict[str, Any]]) -> dict[str, Any]:
    """Stacks tensors; strings become lists."""
    import torch

    out: dict[str, Any] = {}
    for key in items[0]:
        values = [item[key] for item in items]
        out[key] = torch.stack(values) if isinstance(values[0], torch.Tensor) else values
    return out


def synthetic_sample(rng: np.random.Generator, features: str, index: int, num_poses: int = 8, interval_s: float = 0.5,
                     tile_px: int = 112) -> dict[str, np.ndarray]:
    """A plausible random sample: the future is a constant-turn-rate drive of the ego's speed.

    For tests and demos of the training path only; it is not driving data.
    """
    speed = rng.uniform(0.0, 15.0)
    yaw_rate = rng.uniform(-0.2, 0.2)
    accel = rng.normal(0.0, 0.5, size=2)
    command = np.zeros(4, dtype=np.float32)
    command[0 if yaw_rate > 0.07 else 2 if yaw_rate < -0.07 else 1] = 1.0
    t = interval_s * np.arange(1, num_poses + 1)
    heading = yaw_rate * t
    x = speed * t * np.cos(heading / 2)
    y = speed * t * np.sin(heading / 2)
    sample: dict[str, np.ndarray] = {
        "token": np.asarray(f"synthetic-{index:06d}"),
        "ego_status": np.concatenate([[speed, 0.0], accel, command]).astype(np.float32),
        "ego_history": np.stack(
            [[-speed * 0.5 * (3 - f), 0.0, 0.0, speed, 0.0, accel[0], accel[1]] for f in range(4)]
        ).astype(np.float32),
        "trajectory": np.stack([x, y, heading], axis=1).astype(np.float32),
    }
    if features in ("transfuser", "s2vla"):
        count = int(rng.integers(0, 8))
        states = np.zeros((30, 5), dtype=np.float32)
        states[:count] = np.column_stack(
            [rng.uniform(-30, 30, count), rng.uniform(-30, 30, count), rng.uniform(-3, 3, count),
             rng.uniform(3.5, 5.5, count), rng.uniform(1.6, 2.1, count)]
        )
        bev = np.zeros((128, 256), dtype=np.uint8)
        bev[:, 112:144] = 1
        bev[:, 127:129] = 3
        sample.update(bev_semantic=bev, agent_states=states, agent_labels=(np.arange(30) < count).astype(np.uint8))
        if features == "transfuser":
            sample.update(
                transfuser_camera=rng.integers(0, 256, size=(256, 1024, 3), dtype=np.uint8),
                lidar_histogram=(rng.integers(0, 6, size=(256, 256)) * (rng.random((256, 256)) < 0.05) / 5.0).astype(np.float32),
            )
        else:
            sample["cam_f0_tiles"] = rng.integers(0, 256, size=(S2VLA_PATCHES, 3, tile_px, tile_px), dtype=np.uint8)
    return sample


def write_synthetic_samples(directory: PathLike, features: str, count: int, seed: int = 0, shard_size: int = 64) -> dict[str, Any]:
    """Writes ``count`` synthetic samples (tests and demos only); returns the index."""
    rng = np.random.default_rng(seed)
    writer = SampleWriter(directory, features, shard_size=shard_size, source={"synthetic": True, "seed": seed})
    for i in range(count):
        writer.add(synthetic_sample(rng, features, i))
    return writer.close()
