"""``python3 -m s2sim.models.transfuser init``: a RANDOMLY INITIALISED, UNTRAINED checkpoint."""

from __future__ import annotations

import argparse
import sys
from typing import Any, Optional, Sequence

import torch

from s2sim.agent import Checkpoint
from s2sim.checkpoint import save_checkpoint
from s2sim.models.transfuser.config import SIZES, config_for
from s2sim.models.transfuser.model import TransfuserModel


def init_checkpoint(out: str, size: str = "mini", seed: int = 0, **overrides: Any) -> Checkpoint:
    """Writes a random-init (untrained) checkpoint: for tests and demos only."""
    torch.manual_seed(seed)
    model = TransfuserModel(config_for(size, **overrides))
    config = model.checkpoint_config()
    config["trained"] = False
    config["note"] = f"random initialisation (torch.manual_seed({seed})), untrained: for tests and demos only"
    return save_checkpoint(out, model.state_dict(), config)


def main(argv: Optional[Sequence[str]] = None) -> int:
    parser = argparse.ArgumentParser(prog="python3 -m s2sim.models.transfuser", description="NAVSIM's TransFuser for s2sim.")
    sub = parser.add_subparsers(dest="command", required=True)
    init = sub.add_parser("init", help="write a random-init, UNTRAINED checkpoint (tests and demos only)")
    init.add_argument("--out", required=True, help="checkpoint folder to write")
    init.add_argument("--size", choices=SIZES, default="mini")
    init.add_argument("--seed", type=int, default=0)
    args = parser.parse_args(argv)
    checkpoint = init_checkpoint(args.out, args.size, args.seed)
    print(f"wrote an untrained (random-init) {args.size} TransFuser checkpoint: {checkpoint.path} sha256 {checkpoint.sha256}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
