"""The training loop behind ``python3 -m s2sim.train``: AdamW, a per-step learning rate, periodic
validation, a CSV of losses per step, a loss-curve PNG, checkpoints, resumption.

Determinism: the batch order of epoch e is a function of (seed, e) only (shards are permuted,
then samples within windows of ``shuffle_window_shards`` shards), the learning rate a function of
the step, and the torch RNG state (dropout) is saved with each checkpoint. So a run resumed from
a checkpoint logs the same losses as one that never stopped, and two runs with the same seed,
config and thread count log the same losses.

Run directory ``out``: ``config.json`` (the resolved config), ``log.csv``, ``loss.png``,
``summary.json``, ``checkpoints/step-NNNNNNN/`` (s2sim's checkpoint convention plus
``trainer.pt``: optimiser state, step, RNG state) and ``checkpoints/last`` (the newest's name).
"""

from __future__ import annotations

import csv
import json
import math
import os
import shutil
import sys
import time
from pathlib import Path
from typing import Any, Callable, Optional, TextIO

import numpy as np
import torch

from s2sim.agent import Checkpoint
from s2sim.checkpoint import save_checkpoint, sha256_of
from s2sim.train.config import TrainConfigError
from s2sim.train.models import build_model, checkpoint_config
from s2sim.train.png import plot_losses
from s2sim.train.samples import SampleDataset, SampleFormatError, collate

TRAINER_STATE = "trainer.pt"
LAST = "last"
#: Config keys a resumed run must share with the run it continues.
RESUME_KEYS = ("model", "data", "seed", "batch_size", "optimizer", "schedule", "shuffle_window_shards", "grad_clip_norm")


def epoch_batches(dataset: SampleDataset, batch_size: int, seed: int, epoch: int, window: int) -> list[list[int]]:
    """The batches of one epoch (the last partial batch is dropped)."""
    rng = np.random.default_rng([seed, epoch])
    shards = dataset.shard_ranges()
    order = rng.permutation(len(shards))
    indices: list[int] = []
    for start in range(0, len(order), window):
        pool = np.concatenate([np.arange(shards[s].start, shards[s].stop) for s in order[start : start + window]])
        indices.extend(int(i) for i in rng.permutation(pool))
    return [indices[b * batch_size : (b + 1) * batch_size] for b in range(len(indices) // batch_size)]


def learning_rate(config: dict[str, Any], step: int, total_steps: int) -> float:
    """Linear warm-up over ``warmup_steps``, then constant or cosine down to ``min_lr``."""
    base = config["optimizer"]["lr"]
    schedule = config["schedule"]
    warmup = schedule["warmup_steps"]
    if step < warmup:
        return base * (step + 1) / warmup
    if schedule["name"] == "constant":
        return base
    progress = (step - warmup) / max(1, total_steps - warmup)
    return schedule["min_lr"] + (base - schedule["min_lr"]) * 0.5 * (1.0 + math.cos(math.pi * min(1.0, progress)))


def _scalars(losses: dict[str, torch.Tensor]) -> dict[str, float]:
    return {k: float(v.detach()) for k, v in losses.items()}


def _dataset(path: str, key: str) -> SampleDataset:
    try:
        return SampleDataset(path)
    except SampleFormatError as error:
        raise TrainConfigError(f"data.{key}: {error}") from error


class _Log:
    """log.csv: one row per logged step (split ``train``) or validation (split ``val``)."""

    def __init__(self, path: Path, resume_step: int) -> None:
        self.path = path
        self.columns: Optional[list[str]] = None
        kept: list[dict[str, str]] = []
        if resume_step > 0 and path.exists():
            with open(path, newline="", encoding="utf-8") as f:
                reader = csv.DictReader(f)
                self.columns = list(reader.fieldnames or [])
                kept = [row for row in reader if int(row["step"]) <= resume_step]
        # Rows after the checkpoint are recomputed (identically), so they are dropped here.
        self.file: TextIO = open(path, "w", newline="", encoding="utf-8")
        self.writer: Optional[csv.DictWriter] = None
        if self.columns:
            self._start(self.columns)
            for row in kept:
                self.writer.writerow(row)  # type: ignore[union-attr]
        self.rows = [(int(r["step"]), r["split"], float(r["total"])) for r in kept]

    def _start(self, columns: list[str]) -> None:
        self.columns = columns
        self.writer = csv.DictWriter(self.file, fieldnames=columns)
        if self.file.tell() == 0:
            self.writer.writeheader()

    def write(self, step: int, epoch: int, split: str, lr: float, losses: dict[str, float], wall_s: float) -> None:
        if self.writer is None:
            self._start(["step", "epoch", "split", "lr", *losses, "wall_s"])
        row = {"step": step, "epoch": epoch, "split": split, "lr": repr(lr), "wall_s": f"{wall_s:.3f}"}
        row.update({k: repr(v) for k, v in losses.items()})
        self.writer.writerow(row)  # type: ignore[union-attr]
        self.file.flush()
        self.rows.append((step, split, losses["total"]))

    def plot(self, path: Path) -> None:
        plot_losses(path, [(s, v) for s, split, v in self.rows if split == "train"], [(s, v) for s, split, v in self.rows if split == "val"])


def samples_origin(path: str) -> dict[str, Any]:
    """What an exported sample folder was made from (its export.json): the split's hash, the
    feature set and the subsampling; empty for folders without one (synthetic samples)."""
    spec = Path(path) / "export.json"
    if not spec.is_file():
        return {}
    with open(spec, encoding="utf-8") as f:
        doc = json.load(f)
    return {k: doc[k] for k in ("split_hash", "features", "every", "s2sim_version") if k in doc}


def latest_checkpoint(out: Path) -> Optional[Path]:
    pointer = out / "checkpoints" / LAST
    if not pointer.is_file():
        return None
    folder = out / "checkpoints" / pointer.read_text(encoding="utf-8").strip()
    if not (folder / TRAINER_STATE).is_file():
        raise TrainConfigError(f"{pointer}: names {folder.name}, which has no {TRAINER_STATE}")
    return folder


def _write_atomically(path: Path, text: str) -> None:
    temporary = path.with_name(f".{path.name}.tmp")
    temporary.write_text(text, encoding="utf-8")
    os.replace(temporary, path)


def train(config: dict[str, Any], restart: bool = False, log: Optional[TextIO] = None,
          on_step: Optional[Callable[[int, dict[str, float]], None]] = None) -> dict[str, Any]:
    """Runs (or resumes) the training a resolved config describes; returns the summary."""
    log = log if log is not None else sys.stderr
    out = Path(config["out"])
    if restart and out.exists():
        shutil.rmtree(out)
    out.mkdir(parents=True, exist_ok=True)
    if config["threads"] is not None:
        torch.set_num_threads(config["threads"])
    if config["deterministic"]:
        torch.use_deterministic_algorithms(True, warn_only=True)
    torch.manual_seed(config["seed"])
    dataset = _dataset(config["data"]["train"], "train")
    origin = samples_origin(config["data"]["train"])
    val = _dataset(config["data"]["val"], "val") if config["data"].get("val") else None
    batch_size = config["batch_size"]
    per_epoch = len(dataset) // batch_size
    if per_epoch == 0:
        raise TrainConfigError(f"data.train: {len(dataset)} samples, fewer than batch_size {batch_size}")
    total = config["steps"] if config["steps"] is not None else config["epochs"] * per_epoch
    try:
        model = build_model(config["model"])
    except (ValueError, TypeError, ImportError) as error:
        raise TrainConfigError(f"model: {error}") from error
    device = torch.device(config["device"])
    model.to(device)

    def to_device(batch: dict[str, Any]) -> dict[str, Any]:
        return {k: (v.to(device) if isinstance(v, torch.Tensor) else v) for k, v in batch.items()}

    optimizer = torch.optim.AdamW(
        model.parameters(), lr=config["optimizer"]["lr"], betas=tuple(config["optimizer"]["betas"]),
        weight_decay=config["optimizer"]["weight_decay"],
    )
    start = 0
    resume_from = latest_checkpoint(out)
    if resume_from is not None:
        state = torch.load(resume_from / TRAINER_STATE, map_location="cpu")
        for key in RESUME_KEYS:
            if state["config"].get(key) != config.get(key):
                raise TrainConfigError(
                    f"{out}: holds a run whose '{key}' differs from this config; use another 'out' or --restart"
                )
        model.load_state_dict(torch.load(resume_from / "model.pt", map_location=device))
        optimizer.load_state_dict(state["optimizer"])
        torch.set_rng_state(state["torch_rng"])
        if device.type == "cuda" and state.get("cuda_rng") is not None:
            torch.cuda.set_rng_state_all(state["cuda_rng"])
        start = int(state["step"])
        print(f"s2sim.train: resuming {out} at step {start} from {resume_from.name}", file=log)
    _write_atomically(out / "config.json", json.dumps(config, indent=2, sort_keys=True) + "\n")
    csv_log = _Log(out / "log.csv", start)
    index = dataset.index
    num_poses, interval = int(index.get("num_poses", 8)), float(index.get("interval_s", 0.5))
    window = config["shuffle_window_shards"]
    began = time.monotonic()
    cached_epoch, batches = -1, []
    last_train: dict[str, float] = {}
    last_val: dict[str, float] = {}
    saved: Optional[Checkpoint] = None
    print_every = max(1, total // 50)

    def validate(step: int, epoch: int, lr: float) -> dict[str, float]:
        assert val is not None
        model.eval()
        sums: dict[str, float] = {}
        count = 0
        with torch.no_grad():
            for b, first in enumerate(range(0, len(val), batch_size)):
                if config["val_batches"] is not None and b >= config["val_batches"]:
                    break
                batch = to_device(collate([val[i] for i in range(first, min(first + batch_size, len(val)))]))
                for k, v in _scalars(model.loss(batch, model(batch))).items():
                    sums[k] = sums.get(k, 0.0) + v
                count += 1
        model.train()
        means = {k: v / max(count, 1) for k, v in sums.items()}
        csv_log.write(step, epoch, "val", lr, means, time.monotonic() - began)
        print(f"s2sim.train: step {step}/{total} val loss {means.get('total', float('nan')):.5g}", file=log)
        return means

    def save(step: int) -> Checkpoint:
        folder = out / "checkpoints" / f"step-{step:07d}"
        ckpt_config = checkpoint_config(model, config["model"], num_poses, interval)
        ckpt_config["trained"] = True
        ckpt_config["training"] = {"steps": step, "seed": config["seed"], "data": config["data"]["train"], "samples": len(dataset),
                                   **origin}
        checkpoint = save_checkpoint(folder, model.state_dict(), ckpt_config)
        torch.save({"optimizer": optimizer.state_dict(), "step": step, "torch_rng": torch.get_rng_state(),
                    "cuda_rng": torch.cuda.get_rng_state_all() if device.type == "cuda" else None,
                    "config": {k: config.get(k) for k in RESUME_KEYS}}, folder / TRAINER_STATE)
        _write_atomically(out / "checkpoints" / LAST, folder.name + "\n")
        older = sorted(p for p in (out / "checkpoints").glob("step-*") if p.name != folder.name)
        for stale in older[: max(0, len(older) - (config["keep_checkpoints"] - 1))]:
            shutil.rmtree(stale)
        csv_log.plot(out / "loss.png")
        return checkpoint

    model.train()
    for step in range(start, total):
        epoch, within = divmod(step, per_epoch)
        if epoch != cached_epoch:
            cached_epoch, batches = epoch, epoch_batches(dataset, batch_size, config["seed"], epoch, window)
        batch = to_device(collate([dataset[i] for i in batches[within]]))
        lr = learning_rate(config, step, total)
        for group in optimizer.param_groups:
            group["lr"] = lr
        try:
            losses = model.loss(batch, model(batch))
        except KeyError as error:
            raise TrainConfigError(f"data.train: the samples lack {error} that model '{config['model']['name']}' needs") from error
        optimizer.zero_grad(set_to_none=True)
        losses["total"].backward()
        if config["grad_clip_norm"] is not None:
            torch.nn.utils.clip_grad_norm_(model.parameters(), config["grad_clip_norm"])
        optimizer.step()
        done = step + 1
        last_train = _scalars(losses)
        if not math.isfinite(last_train["total"]):
            raise RuntimeError(f"s2sim.train: the loss became {last_train['total']} at step {done}")
        if done % config["log_every"] == 0 or done == total:
            csv_log.write(done, epoch, "train", lr, last_train, time.monotonic() - began)
        if on_step is not None:
            on_step(done, last_train)
        if done % print_every == 0 or done == total:
            rate = (done - start) / max(time.monotonic() - began, 1e-9)
            eta = (total - done) / max(rate, 1e-9)
            print(f"s2sim.train: step {done}/{total} loss {last_train['total']:.5g} lr {lr:.3g} "
                  f"{rate:.2f} steps/s ETA {eta:.0f} s", file=log)
        if val is not None and ((config["val_every"] and done % config["val_every"] == 0) or done == total):
            last_val = validate(done, epoch, lr)
        if done % config["checkpoint_every"] == 0 or done == total:
            saved = save(done)
    csv_log.file.close()
    if saved is None:  # resumed at the end already: report the last checkpoint
        last = latest_checkpoint(out)
        if last is not None:
            saved = Checkpoint(path=str((last / "model.pt").resolve()), sha256=sha256_of(last / "model.pt"))
    summary = {
        "steps": total,
        "resumed_from_step": start,
        "samples": len(dataset),
        "wall_s": round(time.monotonic() - began, 3),
        "final_train": last_train,
        "final_val": last_val,
        "checkpoint": saved.path if saved else None,
        "checkpoint_sha256": saved.sha256 if saved else None,
    }
    _write_atomically(out / "summary.json", json.dumps(summary, indent=2) + "\n")
    csv_log.plot(out / "loss.png")
    return summary
