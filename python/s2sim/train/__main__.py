"""``python3 -m s2sim.train CONFIG [--out DIR] [--data DIR] [--val DIR] [--steps N] [--seed N] [--restart]``.

Trains the model a config names on s2sim samples; resumes from ``OUT/checkpoints/last`` when
there is one (``--restart`` deletes OUT first). ``synthetic --features F --count N --out DIR``
writes synthetic samples (tests and demos only: not driving data).
"""

from __future__ import annotations

import argparse
import json
import sys
from typing import Any, Optional, Sequence

from s2sim.train.config import TrainConfigError, load_config
from s2sim.train.samples import FEATURE_SETS, SampleFormatError, write_synthetic_samples


def main(argv: Optional[Sequence[str]] = None) -> int:
    args_list = list(sys.argv[1:] if argv is None else argv)
    if args_list[:1] == ["synthetic"]:
        parser = argparse.ArgumentParser(prog="python3 -m s2sim.train synthetic")
        parser.add_argument("--features", choices=sorted(FEATURE_SETS), required=True)
        parser.add_argument("--count", type=int, required=True)
        parser.add_argument("--out", required=True)
        parser.add_argument("--seed", type=int, default=0)
        parser.add_argument("--shard-size", type=int, default=64)
        a = parser.parse_args(args_list[1:])
        index = write_synthetic_samples(a.out, a.features, a.count, a.seed, a.shard_size)
        print(f"wrote {index['num_samples']} synthetic {a.features} samples (not driving data) in {len(index['shards'])} shards to {a.out}")
        return 0
    parser = argparse.ArgumentParser(prog="python3 -m s2sim.train", description="Train an s2sim model on s2sim samples.")
    parser.add_argument("config", help="training config (.json, or .yaml with python3-yaml)")
    parser.add_argument("--out", help="run directory (overrides 'out')")
    parser.add_argument("--data", help="training samples (overrides 'data.train')")
    parser.add_argument("--val", help="validation samples (overrides 'data.val')")
    parser.add_argument("--steps", type=int, help="overrides 'steps' (and drops 'epochs')")
    parser.add_argument("--seed", type=int, help="overrides 'seed'")
    parser.add_argument("--restart", action="store_true", help="delete the run directory first instead of resuming")
    a = parser.parse_args(args_list)
    overrides: dict[str, Any] = {}
    for key, value in (("out", a.out), ("data.train", a.data), ("data.val", a.val), ("steps", a.steps), ("seed", a.seed)):
        if value is not None:
            overrides[key] = value
    try:
        from s2sim.train.trainer import train

        summary = train(load_config(a.config, overrides), restart=a.restart)
    except (TrainConfigError, SampleFormatError) as error:
        print(f"s2sim.train: {error}", file=sys.stderr)
        return 2
    print(json.dumps(summary, indent=2))
    return 0


if __name__ == "__main__":
    sys.exit(main())
