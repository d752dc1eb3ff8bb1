"""Training s2sim's models: ``python3 -m s2sim.train CONFIG`` (docs/models.md, "Training").

``config``: JSON (or YAML) configs; ``samples``: the on-disk sample format, its torch Dataset and
a synthetic-sample writer for tests; ``models``: model names -> ``build_model``; ``trainer``: the
loop; ``png``: the loss curve. CPU-sized configs are in ``configs/``.
"""
