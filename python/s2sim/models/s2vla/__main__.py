"""python3 -m s2sim.models.s2vla init --config tiny|internvl3-2b --out DIR [--ablation A] [--seed N]"""

from __future__ import annotations

import argparse
import sys
from typing import Optional, Sequence

from s2sim.models.s2vla.config import ABLATIONS, CONFIGS


def main(argv: Optional[Sequence[str]] = None) -> int:
    parser = argparse.ArgumentParser(prog="python3 -m s2sim.models.s2vla", description="S2-VLA checkpoints")
    sub = parser.add_subparsers(dest="command", required=True)
    init = sub.add_parser("init", help="write a random-init, UNTRAINED checkpoint (tests and demos only)")
    init.add_argument("--config", choices=sorted(CONFIGS), default="tiny")
    init.add_argument("--ablation", choices=list(ABLATIONS), default="full",
                      help="Table II row: text, semantic, spatial or full (default)")
    init.add_argument("--out", required=True, help="checkpoint folder to write")
    init.add_argument("--seed", type=int, default=0)
    args = parser.parse_args(argv)
    from s2sim.models.s2vla.checkpoints import init_checkpoint  # torch only once arguments are valid

    checkpoint = init_checkpoint(args.out, args.config, args.ablation, args.seed)
    print(f"wrote an untrained (random-init) S2-VLA {args.config}/{args.ablation} checkpoint: "
          f"{checkpoint.path} sha256 {checkpoint.sha256}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
