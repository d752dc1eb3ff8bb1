"""Driving models s2sim ships: NAVSIM's baselines, as s2sim agents.

``s2sim.models.ego_status_mlp``: NAVSIM's Ego-Status MLP (``EgoStatusMLP``, the ``nn.Module``,
and ``EgoStatusMLPAgent``, the ``AbstractAgent`` that serves it from a checkpoint).
``s2sim.models.transfuser``: NAVSIM's TransFuser, full size and ``mini`` (``TransfuserAgent``).
``s2sim.models.s2vla``: the seed paper's S2-VLA, ``tiny`` and ``internvl3-2b`` (``S2VLAAgent``).
Every model package has ``build_model(config)`` for ``s2sim.train`` (docs/models.md). Importing
this package does not import torch; the model modules do.
"""

__all__ = ["ego_status_mlp"]
