"""``python3 -m s2sim.train``: configs, the sample format, the loss-curve PNG and a smoke run of
the trainer (a few Ego-MLP steps on a fixed synthetic batch; nothing is really trained)."""

from __future__ import annotations

import csv
import io
import json
import struct
import zlib
from pathlib import Path
from typing import Any

import numpy as np
import pytest

torch = pytest.importorskip("torch")

from s2sim.models.ego_status_mlp import EgoStatusMLPAgent  # noqa: E402
from s2sim.train.__main__ import main  # noqa: E402
from s2sim.train.config import TrainConfigError, load_config, resolve  # noqa: E402
from s2sim.train.png import CHAR_H, CHAR_W, decade_label, draw_text, encode_png, plot_losses  # noqa: E402
from s2sim.train.samples import (  # noqa: E402
    FEATURE_SETS,
    SampleDataset,
    SampleFormatError,
    SampleWriter,
    collate,
    read_index,
    synthetic_sample,
    write_synthetic_samples,
)
from s2sim.train.trainer import epoch_batches, learning_rate, train  # noqa: E402


def run_config(tmp_path: Path, out: str, **changes: Any) -> dict[str, Any]:
    config: dict[str, Any] = {
        "model": {"name": "ego_mlp", "hidden_layer_dim": 32},
        "data": {"train": str(tmp_path / "train"), "val": str(tmp_path / "val")},
        "out": str(tmp_path / out),
        "seed": 3,
        "batch_size": 16,
        "steps": 6,
        "optimizer": {"name": "adamw", "lr": 3e-3},
        "log_every": 1,
        "val_every": 3,
        "checkpoint_every": 2,
    }
    config.update(changes)
    return resolve(config, "test")


@pytest.fixture()
def samples(tmp_path: Path) -> Path:
    # 16 samples in one shard = batch_size: every step sees the same (fixed) batch.
    write_synthetic_samples(tmp_path / "train", "ego_mlp", 16, seed=1, shard_size=16)
    write_synthetic_samples(tmp_path / "val", "ego_mlp", 8, seed=2)
    return tmp_path


def losses_of(path: Path) -> list[tuple[str, str, str]]:
    with open(path, newline="") as f:
        return [(r["step"], r["split"], r["total"]) for r in csv.DictReader(f)]


def test_trainer_smoke_loss_falls_csv_png_checkpoint_resume_and_determinism(samples: Path) -> None:
    summary = train(run_config(samples, "a"), log=io.StringIO())
    out = samples / "a"
    rows = losses_of(out / "log.csv")
    train_rows = [float(t) for _, split, t in rows if split == "train"]
    assert [s for s, split, _ in rows] == ["1", "2", "3", "3", "4", "5", "6", "6"]
    assert [split for _, split, _ in rows].count("val") == 2
    assert len(train_rows) == 6 and train_rows[-1] < train_rows[0]  # the fixed batch is being fitted
    png = (out / "loss.png").read_bytes()
    assert png[:8] == b"\x89PNG\r\n\x1a\n" and struct.unpack(">II", png[16:24]) == (800, 400)
    assert sorted(p.name for p in (out / "checkpoints").iterdir()) == ["last", "step-0000004", "step-0000006"]
    assert summary["steps"] == 6 and summary["final_train"]["total"] == pytest.approx(train_rows[-1], rel=1e-12)
    # The checkpoint is in s2sim's convention: the serving agent loads it and records its hash.
    agent = EgoStatusMLPAgent(checkpoint=summary["checkpoint"])
    assert agent.checkpoint().sha256 == summary["checkpoint_sha256"]
    config = json.loads((out / "checkpoints" / "step-0000006" / "config.json").read_text())
    assert config["trained"] is True and config["training"]["steps"] == 6 and config["hidden_layer_dim"] == 32
    assert "split_hash" not in config["training"]  # synthetic samples come from no split
    # A run killed at step 5 (last checkpoint at 4) and resumed logs the very same losses as the
    # uninterrupted run, and ends with the same weights.
    class Killed(Exception):
        pass

    def kill_at_5(step: int, losses: dict[str, float]) -> None:
        if step == 5:
            raise Killed()

    with pytest.raises(Killed):
        train(run_config(samples, "b"), log=io.StringIO(), on_step=kill_at_5)
    resumed = train(run_config(samples, "b"), log=io.StringIO())
    assert resumed["resumed_from_step"] == 4
    assert losses_of(samples / "b" / "log.csv") == rows
    assert resumed["checkpoint_sha256"] == summary["checkpoint_sha256"]
    # Another seed gives other losses; a changed config refuses to resume into the same folder.
    other = train(run_config(samples, "c", seed=4), log=io.StringIO())
    assert other["final_train"]["total"] != summary["final_train"]["total"]
    with pytest.raises(TrainConfigError, match="'batch_size' differs from this config"):
        train(run_config(samples, "a", batch_size=8, steps=8), log=io.StringIO())


def test_cli_trains_from_a_json_file_with_overrides_and_reports_errors(samples: Path, capsys: Any) -> None:
    config_path = samples / "ego.json"
    config = run_config(samples, "cli", steps=2)
    config_path.write_text(json.dumps(config))
    assert main([str(config_path), "--steps", "3", "--out", str(samples / "cli2")]) == 0
    assert json.loads(capsys.readouterr().out)["steps"] == 3
    assert main([str(config_path), "--data", str(samples / "nothing")]) == 2
    assert f"s2sim.train: data.train: {samples / 'nothing' / 'index.json'}: missing" in capsys.readouterr().err


def test_config_errors_name_the_file_and_key(tmp_path: Path) -> None:
    path = tmp_path / "bad.json"
    path.write_text(json.dumps({"model": {"name": "ego_mlp"}, "data": {"train": "x"}, "out": "o", "steps": 3, "epochs": 2}))
    with pytest.raises(TrainConfigError, match=r"bad\.json: give exactly one of 'steps' and 'epochs'"):
        load_config(str(path))
    assert load_config(str(path), {"steps": 5})["epochs"] is None
    path.write_text(json.dumps({"model": {"name": "ego_mlp"}, "data": {"train": "x"}, "out": "o", "steps": 3, "batch_size": 0}))
    with pytest.raises(TrainConfigError, match=r"bad\.json: 'batch_size' is 0, expected int >= 1"):
        load_config(str(path))
    path.write_text(json.dumps({"model": {"name": "ego_mlp"}, "data": {"train": "x"}, "out": "o", "steps": 3, "lr": 1}))
    with pytest.raises(TrainConfigError, match=r"bad\.json: unknown key\(s\) \['lr'\]"):
        load_config(str(path))
    path.write_text("{oops")
    with pytest.raises(TrainConfigError, match=r"bad\.json: not valid JSON"):
        load_config(str(path))
    configs = Path(__file__).parents[1] / "s2sim" / "train" / "configs"
    for name in ("ego_mlp.json", "transfuser_mini.json", "transfuser.json", "s2vla_tiny.json"):
        assert load_config(str(configs / name))["model"]["name"] in ("ego_mlp", "transfuser-mini", "transfuser", "s2vla-tiny")
    # The Table II ablations differ from s2vla_tiny.json only in the switch and the run folder.
    full = load_config(str(configs / "s2vla_tiny.json"))
    for ablation in ("text", "semantic", "spatial"):
        config = load_config(str(configs / f"s2vla_tiny_{ablation}.json"))
        assert config["model"] == {"name": "s2vla-tiny", "ablation": ablation}
        assert config["out"] == f"results/train/s2vla_tiny_{ablation}"
        assert {k: v for k, v in config.items() if k not in ("model", "out")} == {
            k: v for k, v in full.items() if k not in ("model", "out")}


def test_learning_rate_warm_up_and_cosine() -> None:
    config = resolve({"model": {"name": "ego_mlp"}, "data": {"train": "x"}, "out": "o", "steps": 110,
                      "optimizer": {"lr": 1e-3}, "schedule": {"name": "cosine", "warmup_steps": 10, "min_lr": 1e-4}})
    assert learning_rate(config, 0, 110) == pytest.approx(1e-4)  # (0 + 1) / 10 of the base
    assert learning_rate(config, 9, 110) == pytest.approx(1e-3)
    assert learning_rate(config, 60, 110) == pytest.approx(1e-4 + 0.9e-3 * 0.5)  # halfway down the cosine
    assert learning_rate(config, 110, 110) == pytest.approx(1e-4)


def test_sample_format_round_trip_shard_aware_batches_and_errors(tmp_path: Path) -> None:
    index = write_synthetic_samples(tmp_path / "tf", "transfuser", 5, seed=0, shard_size=2)
    assert [s["count"] for s in index["shards"]] == [2, 2, 1] and index["num_samples"] == 5
    dataset = SampleDataset(tmp_path / "tf")
    item = dataset[3]
    assert item["token"] == "synthetic-000003"
    assert item["transfuser_camera"].dtype == torch.uint8 and tuple(item["transfuser_camera"].shape) == (256, 1024, 3)
    assert tuple(item["agent_states"].shape) == (30, 5) and tuple(item["bev_semantic"].shape) == (128, 256)
    again = synthetic_sample(np.random.default_rng(0), "transfuser", 0)
    np.testing.assert_array_equal(dataset[0]["trajectory"].numpy(), again["trajectory"])
    batch = collate([dataset[i] for i in (0, 4)])
    assert tuple(batch["ego_status"].shape) == (2, 8) and batch["token"] == ["synthetic-000000", "synthetic-000004"]
    # Batches cover each sample at most once per epoch, and depend only on (seed, epoch).
    batches = epoch_batches(dataset, 2, seed=7, epoch=0, window=1)
    assert len(batches) == 2 and len({i for b in batches for i in b}) == 4
    assert batches == epoch_batches(dataset, 2, seed=7, epoch=0, window=1)
    writer = SampleWriter(tmp_path / "bad", "ego_mlp")
    with pytest.raises(ValueError, match="trajectory has shape \\(7, 3\\), expected \\(8, 3\\)"):
        writer.add({**synthetic_sample(np.random.default_rng(0), "ego_mlp", 0), "trajectory": np.zeros((7, 3))})
    index_path = tmp_path / "tf" / "index.json"
    broken = json.loads(index_path.read_text())
    broken["num_samples"] = 6
    index_path.write_text(json.dumps(broken))
    with pytest.raises(SampleFormatError, match=r"index\.json: num_samples 6 is not the sum of the shard counts"):
        read_index(tmp_path / "tf")


def test_s2vla_feature_set_has_cam_f0_tiles_and_the_targets(tmp_path: Path) -> None:
    index = write_synthetic_samples(tmp_path / "vla", "s2vla", 3, seed=0, shard_size=2)
    assert index["features"] == "s2vla" and [s["count"] for s in index["shards"]] == [2, 1]
    item = SampleDataset(tmp_path / "vla")[2]
    assert sorted(item) == sorted(FEATURE_SETS["s2vla"])
    assert item["cam_f0_tiles"].dtype == torch.uint8 and tuple(item["cam_f0_tiles"].shape) == (9, 3, 112, 112)
    writer = SampleWriter(tmp_path / "bad_vla", "s2vla")
    sample = synthetic_sample(np.random.default_rng(0), "s2vla", 0)
    with pytest.raises(ValueError, match=r"cam_f0_tiles has shape \(9, 3, 100, 100\), expected \(9, 3, S, S\) with S dividing 448"):
        writer.add({**sample, "cam_f0_tiles": np.zeros((9, 3, 100, 100), dtype=np.uint8)})
    with pytest.raises(ValueError, match=r"cam_f0_tiles has shape \(5, 3, 112, 112\), expected \(9, 3, 112, 112\)"):
        writer.add({**sample, "cam_f0_tiles": np.zeros((5, 3, 112, 112), dtype=np.uint8)})
    writer.add({**sample, "cam_f0_tiles": np.zeros((9, 3, 448, 448), dtype=np.uint8)})


def png_rows(png: bytes, height: int, width: int) -> np.ndarray:
    """The (height, 1 + 3 * width) filter-byte + RGB rows of encode_png's single IDAT chunk."""
    length = struct.unpack(">I", png[33:37])[0]
    assert png[37:41] == b"IDAT"
    return np.frombuffer(zlib.decompress(png[41 : 41 + length]), dtype=np.uint8).reshape(height, 1 + 3 * width)


def test_png_pixels_decode_back() -> None:
    image = np.zeros((2, 3, 3), dtype=np.uint8)
    image[1, 2] = (10, 20, 30)
    raw = png_rows(encode_png(image), 2, 3)
    assert raw[:, 0].tolist() == [0, 0] and raw[1, 7:10].tolist() == [10, 20, 30]


def test_axis_labels_name_the_decades_and_draw_their_glyphs(tmp_path: Path) -> None:
    assert [decade_label(e) for e in (-5, -3, -1, 0, 2, 4, 5)] == ["1e-5", "0.001", "0.1", "1", "100", "10000", "1e5"]
    canvas = np.zeros((CHAR_H, 2 * CHAR_W, 3), dtype=np.uint8)
    draw_text(canvas, 0, 0, "1.", (255, 255, 255))
    lit = canvas[::2, ::2, 0] > 0  # one font pixel per 2 x 2 block
    assert lit[:, :5].sum() == 10 and lit[6, 1:4].all() and lit[0, 2] and not lit[0, 1]  # "1": stem, base
    assert lit[5:, 7:9].all() and lit[:5, 6:].sum() == 0  # ".": a 2 x 2 dot at the bottom
    with pytest.raises(ValueError, match="no glyph for 'X'"):
        draw_text(canvas, 0, 0, "X", (0, 0, 0))
    # The plot labels its decades: black pixels left of the axis, at the 1 and 10 lines only.
    plot_losses(tmp_path / "loss.png", [(0, 5.0), (100, 2.0)], [(50, 3.0)])
    image = png_rows((tmp_path / "loss.png").read_bytes(), 400, 800)[:, 1:].reshape(400, 800, 3)
    margin_rows = np.nonzero((image[:, : 6 * CHAR_W, :].sum(axis=2) == 0).any(axis=1))[0]
    top, bottom = 15 + CHAR_H, 400 - 20 - 2 * CHAR_H  # the plot area, as plot_losses lays it out
    for y in (bottom, top):  # 10**0 at the bottom, 10**1 at the top
        assert any(abs(int(r) - y) <= CHAR_H // 2 for r in margin_rows), (y, margin_rows)
    assert not any(top + CHAR_H < r < bottom - CHAR_H for r in margin_rows)


def test_checkpoints_record_the_split_their_samples_were_exported_from(tmp_path: Path) -> None:
    write_synthetic_samples(tmp_path / "train", "ego_mlp", 16, seed=1, shard_size=16)
    (tmp_path / "train" / "export.json").write_text(json.dumps(
        {"format": "s2sim-samples-export", "features": "ego_mlp", "split": "navtrain.sqlite",
         "split_hash": "57d385f0" * 8, "every": 3, "s2sim_version": "0.1.0"}))
    config = run_config(tmp_path, "run")
    config["data"]["val"] = None
    summary = train(config, log=io.StringIO())
    written = json.loads((Path(summary["checkpoint"]).parent / "config.json").read_text())["training"]
    assert written["split_hash"] == "57d385f0" * 8
    assert (written["features"], written["every"], written["s2sim_version"]) == ("ego_mlp", 3, "0.1.0")
