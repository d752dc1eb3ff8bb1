"""Exports a checkpoint as a TorchScript module for s2sim's in-process torchscript_policy plugin.

    python3 -m s2sim.export_torchscript --checkpoint DIR --out module.pt

traces the model (``torch.jit.trace`` on ``eval()``, then ``torch.jit.freeze``), checks the
traced module against the eager one on a random batch, and writes ``module.pt`` plus the sidecar
``module.pt.json`` the plugin reads (policy/plugins/torchscript/README.md)::

    {"format": "s2sim-torchscript-policy", "signature": 1, "name": "ego_status_mlp",
     "num_poses": 8, "interval_s": 0.5, "inputs": ["ego_status"],
     "checkpoint_path": "...", "checkpoint_sha256": "...", "torch_version": "1.13.0a0"}

Export with the torch that the plugin's libtorch is (Debian 12: 1.13): TorchScript files are not
forward compatible. Run it with s2sim's Python (``/usr/bin/python3`` on Debian).
"""

from __future__ import annotations

import argparse
import json
import sys
import warnings
from pathlib import Path
from typing import Any, Optional, Sequence

import torch

from s2sim.checkpoint import CheckpointError, load_checkpoint

SIDECAR_FORMAT = "s2sim-torchscript-policy"
SIGNATURE_VERSION = 1
#: Input names of signature v1, with the shape of one batch element.
INPUT_SHAPES: dict[str, tuple[int, ...]] = {
    "ego_status": (8,),
    "ego_history": (4, 7),
    "transfuser_camera": (3, 256, 1024),
    "lidar_histogram": (1, 256, 256),
}


def sidecar_path(module_path: str) -> str:
    """Where the plugin looks for a module's metadata: ``<module>.json``."""
    return str(module_path) + ".json"


def write_sidecar(
    module_path: str,
    name: str,
    num_poses: int,
    interval_s: float,
    inputs: Sequence[str] = ("ego_status",),
    extra: Optional[dict[str, Any]] = None,
) -> str:
    """Writes the sidecar JSON of a signature-v1 module; returns its path."""
    for input_name in inputs:
        if input_name not in INPUT_SHAPES:
            raise ValueError(f"unknown input '{input_name}' (known: {', '.join(INPUT_SHAPES)})")
    meta: dict[str, Any] = {
        "format": SIDECAR_FORMAT,
        "signature": SIGNATURE_VERSION,
        "name": name,
        "num_poses": int(num_poses),
        "interval_s": float(interval_s),
        "inputs": list(inputs),
        "torch_version": torch.__version__,
    }
    meta.update(extra or {})
    path = sidecar_path(module_path)
    with open(path, "w", encoding="utf-8") as f:
        json.dump(meta, f, indent=2)
        f.write("\n")
    return path


def export(checkpoint: str, out: str, seed: int = 0) -> dict[str, Any]:
    """Traces and freezes the checkpoint's model into ``out``; returns the sidecar's content."""
    _, config, _ = load_checkpoint(checkpoint)  # validates before dispatching on the model
    if config["model"] == "ego_status_mlp":
        from s2sim.models.ego_status_mlp import MODEL_NAME, model_from_checkpoint

        model, sampling, ckpt = model_from_checkpoint(checkpoint)
        name, inputs = MODEL_NAME, ["ego_status"]
        tolerance = 1e-6
    elif config["model"] == "transfuser":
        from s2sim.models.transfuser.agent import model_from_checkpoint as transfuser_from_checkpoint
        from s2sim.models.transfuser.model import TorchScriptTransfuser

        transfuser, sampling, ckpt = transfuser_from_checkpoint(checkpoint)
        model = TorchScriptTransfuser(transfuser)
        size = transfuser.config.size
        name = "transfuser" if size == "full" else f"transfuser-{size}"
        inputs = ["transfuser_camera", "lidar_histogram", "ego_status"]
        # Freezing folds batch norms into the convolutions, which rounds differently: 8e-5 m
        # on the full model's poses (measured), far below what a plan can notice.
        tolerance = 1e-4
    else:
        raise CheckpointError(
            f"{checkpoint}: no exporter for model '{config['model']}' (known: ego_status_mlp, transfuser)"
        )
    model.eval()
    generator = torch.Generator().manual_seed(seed)
    example = tuple(torch.rand((1, *INPUT_SHAPES[n]), generator=generator) for n in inputs)
    with torch.no_grad(), warnings.catch_warnings():
        # nn.MultiheadAttention's shape asserts warn while tracing; the check below is what counts.
        warnings.simplefilter("ignore", torch.jit.TracerWarning)
        traced = torch.jit.freeze(torch.jit.trace(model, example))
        # Images and histograms live in [0, 1]; ego values get a wider, signed range.
        check = tuple(
            torch.rand((3, *INPUT_SHAPES[n]), generator=generator) * (10 if n.startswith("ego") else 1)
            - (5 if n.startswith("ego") else 0)
            for n in inputs
        )
        expected, got = model(*check), traced(*check)
    # TransFuser returns (trajectory, agents, labels, BEV); the plugin reads the first element.
    if isinstance(expected, tuple):
        expected, got = expected[0], got[0]
    if got.shape != (3, sampling.num_poses, 3) or not torch.allclose(
        expected, got, atol=tolerance, rtol=tolerance, equal_nan=True
    ):
        raise RuntimeError(f"{out}: the traced module disagrees with the eager model on a batch of 3")
    Path(out).parent.mkdir(parents=True, exist_ok=True)
    torch.jit.save(traced, out)
    write_sidecar(
        out,
        name,
        sampling.num_poses,
        sampling.interval_length,
        inputs,
        {"checkpoint_path": ckpt.path, "checkpoint_sha256": ckpt.sha256, "trained": config.get("trained", True)},
    )
    with open(sidecar_path(out), encoding="utf-8") as f:
        return json.load(f)


def main(argv: Optional[Sequence[str]] = None) -> int:
    parser = argparse.ArgumentParser(
        prog="python3 -m s2sim.export_torchscript", description="Export a checkpoint for s2sim's torchscript_policy plugin."
    )
    parser.add_argument("--checkpoint", required=True, help="checkpoint folder (or its model.pt)")
    parser.add_argument("--out", required=True, help="TorchScript file to write; the sidecar is OUT.json")
    args = parser.parse_args(argv)
    try:
        meta = export(args.checkpoint, args.out)
    except (CheckpointError, ValueError, RuntimeError) as error:
        print(f"export_torchscript: {error}", file=sys.stderr)
        return 1
    print(f"wrote {args.out} and {sidecar_path(args.out)}: {meta['name']}, {meta['num_poses']} poses at {meta['interval_s']} s")
    return 0


if __name__ == "__main__":
    sys.exit(main())
