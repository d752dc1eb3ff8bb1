"""Python side of tests/policy/torchscript: what the C++ plugin's plans are compared against.

    python_poses.py poses --checkpoint DIR --inputs IN.json --out OUT.json
        EgoStatusMLPAgent.compute_trajectory on every input (and compute_trajectories on all of
        them at once); IN.json is a list of {"ego_history": [[x, y, heading, vx, vy, ax, ay] x 4],
        "driving_command": [4]}; OUT.json is {"single": [[24 floats]...], "batched": [...]}.
    python_poses.py nan --checkpoint DIR --work DIR --out MODULE
        the checkpoint with a NaN in the last layer's bias, exported to MODULE.
    python_poses.py probe --out MODULE
        a scripted module of signature v1 with every extra input, in a deliberately
        non-canonical order, whose output pose k copies known input elements (see forward).
"""

from __future__ import annotations

import argparse
import json
import math
import sys

import numpy as np
import torch

from s2sim.agent import AgentInput, EgoStatus, Lidar, Cameras
from s2sim.checkpoint import load_checkpoint, save_checkpoint
from s2sim.export_torchscript import export, write_sidecar
from s2sim.models.ego_status_mlp import EgoStatusMLPAgent


def agent_input(spec: dict) -> AgentInput:
    statuses = []
    for frame in spec["ego_history"]:
        statuses.append(
            EgoStatus(
                ego_pose=np.array(frame[0:3], dtype=np.float32),
                ego_velocity=np.array(frame[3:5], dtype=np.float32),
                ego_acceleration=np.array(frame[5:7], dtype=np.float32),
                driving_command=np.array(spec["driving_command"], dtype=np.float32),
            )
        )
    return AgentInput(ego_statuses=statuses, cameras=[Cameras() for _ in range(4)], lidars=[Lidar() for _ in range(4)])


def poses(args: argparse.Namespace) -> None:
    agent = EgoStatusMLPAgent(checkpoint=args.checkpoint)
    with open(args.inputs, encoding="utf-8") as f:
        inputs = [agent_input(spec) for spec in json.load(f)]
    single = [agent.compute_trajectory(i).poses for i in inputs]
    batched = [t.poses for t in agent.compute_trajectories(inputs)]
    for p in single:
        assert p.shape == (8, 3) and p.dtype == np.float32, (p.shape, p.dtype)
    out = {
        "single": [[float(v) for v in p.reshape(-1)] for p in single],
        "batched": [[float(v) for v in p.reshape(-1)] for p in batched],
        "checkpoint_sha256": agent.checkpoint().sha256,
    }
    with open(args.out, "w", encoding="utf-8") as f:
        json.dump(out, f)


def nan(args: argparse.Namespace) -> None:
    state_dict, config, _ = load_checkpoint(args.checkpoint)
    state_dict["_mlp.6.bias"][5] = math.nan
    save_checkpoint(args.work, state_dict, config)
    export(args.work, args.out)


class Probe(torch.nn.Module):
    def forward(
        self,
        ego_history: torch.Tensor,
        lidar_histogram: torch.Tensor,
        ego_status: torch.Tensor,
        transfuser_camera: torch.Tensor,
    ) -> tuple[torch.Tensor, torch.Tensor]:
        b = ego_status.shape[0]
        p = torch.zeros(b, 8, 3)
        p[:, 0:4, 0] = ego_history[:, :, 0]  # x of each frame
        p[:, 0:4, 1] = ego_history[:, :, 2]  # heading
        p[:, 0:4, 2] = ego_history[:, :, 6]  # ay
        p[:, 4, 0] = lidar_histogram.sum(dim=(1, 2, 3))
        p[:, 4, 1] = lidar_histogram[:, 0, 10, 20]
        p[:, 4, 2] = float(lidar_histogram.shape[1] * 1000 + lidar_histogram.shape[2])
        p[:, 5, 0] = transfuser_camera[:, 0, 5, 7]  # R at row 5, column 7
        p[:, 5, 1] = transfuser_camera[:, 2, 5, 7]  # B
        p[:, 5, 2] = transfuser_camera[:, 1, 255, 1023]  # G, last pixel
        p[:, 6, :] = ego_status[:, 0:3]
        p[:, 7, :] = ego_status[:, 5:8]
        return p, lidar_histogram


def probe(args: argparse.Namespace) -> None:
    module = torch.jit.script(Probe().eval())
    torch.jit.save(module, args.out)
    write_sidecar(args.out, "probe", 8, 0.25, ["ego_history", "lidar_histogram", "ego_status", "transfuser_camera"])


def main() -> int:
    parser = argparse.ArgumentParser()
    sub = parser.add_subparsers(dest="command", required=True)
    p = sub.add_parser("poses")
    p.add_argument("--checkpoint", required=True)
    p.add_argument("--inputs", required=True)
    p.add_argument("--out", required=True)
    n = sub.add_parser("nan")
    n.add_argument("--checkpoint", required=True)
    n.add_argument("--work", required=True)
    n.add_argument("--out", required=True)
    q = sub.add_parser("probe")
    q.add_argument("--out", required=True)
    args = parser.parse_args()
    {"poses": poses, "nan": nan, "probe": probe}[args.command](args)
    return 0


if __name__ == "__main__":
    sys.exit(main())
