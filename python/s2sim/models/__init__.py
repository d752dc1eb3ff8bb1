"""Driving models s2sim ships: NAVSIM's baselines, as s2sim agents.

``s2sim.models.ego_status_mlp``: NAVSIM's Ego-Status MLP (``EgoStatusMLP``, the ``nn.Module``,
and ``EgoStatusMLPAgent``, the ``AbstractAgent`` that serves it from a checkpoint).
``s2sim.models.transfuser``: NAVSIM's TransFuser, full size and ``mini`` (``TransfuserAgent``).
``s2sim.models.s2vla``: the seed paper's S2-VLA, ``tiny`` and ``internvl3-2b`` (``S2VLAAgent``).
Every model package has ``build_model(config)`` for ``s2sim.train`` (docs/models.md). Importing
this package does not import torch; the model modules do.

It caps oneDNN (torch's CPU convolutions) at AVX2 unless ``DNNL_MAX_CPU_ISA`` is already set: the
oneDNN 2.6 in Debian's torch 1.13 segfaults in the AVX-512 convolution backward on AMD Zen 4 CPUs
(TransFuser's training step, tests/test_transfuser.py), and one kernel family everywhere keeps a
model's numbers the same on Intel and AMD hosts. oneDNN reads the variable at its first
primitive, so this works as long as no convolution ran before the first ``s2sim.models`` import.
"""

import os

os.environ.setdefault("DNNL_MAX_CPU_ISA", "AVX2")

__all__ = ["ego_status_mlp"]
