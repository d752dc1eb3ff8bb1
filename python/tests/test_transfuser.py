"""NAVSIM's TransFuser (s2sim.models.transfuser): size, shapes, matching, loss, features, agent
and TorchScript export. Checkpoints here are random-init (untrained); nothing is trained."""

from __future__ import annotations

import itertools
import json
import math
from pathlib import Path

import numpy as np
import pytest

torch = pytest.importorskip("torch")

from conftest import make_input  # noqa: E402
from s2sim.checkpoint import sha256_of  # noqa: E402
from s2sim.export_torchscript import export  # noqa: E402
from s2sim.models.transfuser import build_model  # noqa: E402
from s2sim.models.transfuser.__main__ import init_checkpoint, main  # noqa: E402
from s2sim.models.transfuser.agent import TransfuserAgent  # noqa: E402
from s2sim.models.transfuser.config import TransfuserConfig, config_for  # noqa: E402
from s2sim.models.transfuser.features import (  # noqa: E402
    downscale_by_4_linear,
    lidar_histogram,
    stitched_camera,
    transfuser_features,
)
from s2sim.models.transfuser.loss import match_agents, transfuser_loss  # noqa: E402
from s2sim.models.matching import linear_sum_assignment  # noqa: E402
from s2sim.models.transfuser.model import TransfuserModel  # noqa: E402

torch.set_num_threads(1)


def resnet_parameters(in_channels: int, width: int, blocks: tuple[int, ...]) -> int:
    count = in_channels * width * 49 + 2 * width
    previous = width
    for i, n in enumerate(blocks):
        c = width * 2**i
        count += previous * c * 9 + c * c * 9 + 4 * c
        if i > 0:
            count += previous * c + 2 * c
        count += (n - 1) * (2 * c * c * 9 + 4 * c)
        previous = c
    return count


def parameters_by_formula(cfg: TransfuserConfig) -> int:
    """The parameter count, from the layer shapes in NAVSIM's code (not from our modules)."""
    count = resnet_parameters(3, cfg.image_base_width, cfg.image_blocks)
    count += resnet_parameters(1, cfg.lidar_base_width, cfg.lidar_blocks)
    tokens = cfg.img_vert_anchors * cfg.img_horz_anchors + cfg.lidar_vert_anchors * cfg.lidar_horz_anchors
    for i in range(4):
        c, lc, e = cfg.image_base_width * 2**i, cfg.lidar_base_width * 2**i, cfg.block_exp
        layer = 4 * c + 4 * (c * c + c) + (c * e * c + e * c) + (e * c * c + c)
        count += tokens * c + cfg.n_layer * layer + 2 * c
        count += (lc * c + c) + (c * lc + lc)
    nf, ch, d, f = cfg.lidar_base_width * 8, cfg.bev_features_channels, cfg.tf_d_model, cfg.tf_d_ffn
    count += nf * ch + ch + 2 * (ch * ch * 9 + ch)
    grid = cfg.lidar_vert_anchors * cfg.lidar_horz_anchors
    count += (grid + 1) * d + 31 * d + (nf * d + d) + (8 * d + d)
    count += (ch * ch * 9 + ch) + (ch * cfg.num_bev_classes + cfg.num_bev_classes)
    attention = 3 * d * d + 3 * d + d * d + d
    count += cfg.tf_num_layers * (2 * attention + (d * f + f + f * d + d) + 6 * d)
    count += (d * f + f + f * 5 + 5) + (d + 1) + (d * f + f + f * 3 * cfg.num_poses + 3 * cfg.num_poses)
    return count


MICRO = dict(image_base_width=8, lidar_base_width=8, tf_d_model=32, tf_d_ffn=64, bev_features_channels=8,
             tf_num_layers=1, n_head=2, tf_num_head=2)


def test_parameter_counts_full_is_navsims_56m_and_mini_is_small() -> None:
    assert parameters_by_formula(config_for("full")) == 55_970_149  # NAVSIM's, measured (reference §2.4)
    assert resnet_parameters(3, 64, (3, 4, 6, 3)) == 21_284_672  # ResNet-34 without fc
    for cfg in (config_for("mini"), config_for("mini", **MICRO)):
        model = TransfuserModel(cfg)
        assert sum(p.numel() for p in model.parameters()) == parameters_by_formula(cfg)
    assert parameters_by_formula(config_for("mini")) == 1_734_901


def random_batch(batch: int, seed: int = 0, valid: int = 3) -> dict[str, torch.Tensor]:
    g = torch.Generator().manual_seed(seed)
    states = torch.rand((batch, 30, 5), generator=g) * 20 - 10
    return {
        "transfuser_camera": torch.randint(0, 256, (batch, 256, 1024, 3), generator=g, dtype=torch.uint8),
        "lidar_histogram": torch.randint(0, 6, (batch, 256, 256), generator=g).float() / 5,
        "ego_status": torch.rand((batch, 8), generator=g),
        "trajectory": torch.rand((batch, 8, 3), generator=g) * 10,
        "agent_states": states,
        "agent_labels": (torch.arange(30) < valid).to(torch.uint8).repeat(batch, 1),
        "bev_semantic": torch.randint(0, 7, (batch, 128, 256), generator=g, dtype=torch.uint8),
    }


def test_mini_output_shapes_ranges_and_a_loss_that_decreases() -> None:
    torch.manual_seed(0)
    model = build_model({"name": "transfuser-mini", **MICRO})
    assert model.config.size == "mini" and model.config.image_base_width == 8
    batch = random_batch(2)
    out = model(batch)
    assert {k: tuple(v.shape) for k, v in out.items()} == {
        "trajectory": (2, 8, 3), "agent_states": (2, 30, 5), "agent_labels": (2, 30), "bev_semantic_map": (2, 7, 128, 256)}
    assert float(out["trajectory"][..., 2].abs().max()) <= math.pi
    assert float(out["agent_states"][..., :2].abs().max()) <= 32.0
    optimizer = torch.optim.AdamW(model.parameters(), lr=1e-3)
    totals = []
    for _ in range(3):
        losses = model.loss(batch, model(batch))
        totals.append(float(losses["total"]))
        optimizer.zero_grad()
        losses["total"].backward()
        optimizer.step()
    assert totals[2] < totals[0]
    w = model.config
    expected = (w.trajectory_weight * losses["trajectory"] + w.agent_class_weight * losses["agent_class"]
                + w.agent_box_weight * losses["agent_box"] + w.bev_semantic_weight * losses["bev_semantic"])
    assert float(losses["total"]) == pytest.approx(float(expected), rel=1e-6)
    assert (w.trajectory_weight, w.agent_class_weight, w.agent_box_weight, w.bev_semantic_weight) == (10, 10, 1, 10)


def test_hungarian_matching_is_minimal_on_every_small_matrix_and_matches_a_known_answer() -> None:
    cost = np.array([[4.0, 1.0, 3.0], [2.0, 0.0, 5.0], [3.0, 2.0, 2.0]])
    rows, cols = linear_sum_assignment(cost)
    assert rows.tolist() == [0, 1, 2] and cols.tolist() == [1, 0, 2] and cost[rows, cols].sum() == 5.0
    rows, cols = linear_sum_assignment(cost[:, :2].T)  # 2 x 3: every row gets a distinct column
    assert rows.tolist() == [0, 1] and cols.tolist() == [1, 0]
    rng = np.random.default_rng(5)
    for n, m in [(4, 4), (3, 5), (5, 3), (6, 6)]:
        for _ in range(10):
            c = rng.integers(0, 9, size=(n, m)).astype(float)
            r, k = linear_sum_assignment(c)
            if n <= m:
                best = min(sum(c[i, p[i]] for i in range(n)) for p in itertools.permutations(range(m), n))
            else:
                best = min(sum(c[p[j], j] for j in range(m)) for p in itertools.permutations(range(n), m))
            assert c[r, k].sum() == best and len(set(k.tolist())) == len(k)
    with pytest.raises(ValueError, match="NaN or infinite"):
        linear_sum_assignment(np.array([[1.0, np.nan]]))


def test_agent_loss_matches_permuted_predictions_exactly() -> None:
    cfg = config_for("mini")
    gt = torch.zeros((1, 30, 5))
    gt[0, :3] = torch.tensor([[10.0, 2.0, 0.1, 4.5, 1.9], [-5.0, 8.0, -1.0, 4.0, 2.0], [20.0, -12.0, 3.0, 5.0, 2.1]])
    labels = (torch.arange(30) < 3)[None]
    pred = torch.full((1, 30, 5), 31.0)  # far away: never the cheap match for a real box
    pred[0, 7], pred[0, 19], pred[0, 2] = gt[0, 0], gt[0, 1], gt[0, 2]
    logits = torch.full((1, 30), -3.0)
    logits[0, [7, 19, 2]] = 3.0
    (p, g), = match_agents(gt, labels, pred, logits, cfg)
    assert dict(zip(p.tolist(), g.tolist()))[7] == 0 and dict(zip(p.tolist(), g.tolist()))[19] == 1
    assert dict(zip(p.tolist(), g.tolist()))[2] == 2
    predictions = {"trajectory": torch.zeros(1, 8, 3), "agent_states": pred, "agent_labels": logits,
                   "bev_semantic_map": torch.zeros(1, 7, 128, 256)}
    targets = {"trajectory": torch.ones(1, 8, 3), "agent_states": gt, "agent_labels": labels,
               "bev_semantic_map": torch.zeros(1, 128, 256, dtype=torch.long)}
    losses = transfuser_loss(targets, predictions, cfg)
    assert float(losses["agent_box"]) == 0.0
    assert float(losses["agent_class"]) == pytest.approx(math.log1p(math.exp(-3.0)), rel=1e-6)  # every pair is right at |logit| 3
    assert float(losses["trajectory"]) == 1.0
    assert float(losses["bev_semantic"]) == pytest.approx(math.log(7.0), rel=1e-6)
    # Moving one matched box by (1, -2) m costs |1| + |-2| over 3 valid boxes.
    pred[0, 19, :2] += torch.tensor([1.0, -2.0])
    assert float(transfuser_loss(targets, predictions, cfg)["agent_box"]) == pytest.approx(1.0, rel=1e-6)


def test_features_from_targets_follow_navsims_order_and_scaling() -> None:
    agent_input = make_input(with_sensors=True)
    features = transfuser_features(agent_input)
    camera = agent_input.targets["transfuser_camera"]
    assert features["camera_feature"].shape == (3, 256, 1024) and features["camera_feature"].dtype == np.float32
    assert features["camera_feature"][1, 10, 20] == np.float32(camera[10, 20, 1]) / np.float32(255.0)
    np.testing.assert_array_equal(features["lidar_feature"][0], agent_input.targets["lidar_histogram"])
    # TransFuser's status is command, velocity, acceleration (the Ego-MLP's is the other way round).
    np.testing.assert_array_equal(features["status_feature"], np.array([0, 1, 0, 0, 3.0, 0.5, 0.25, -0.125], dtype=np.float32))


def test_features_from_raw_sensors_stitch_resize_and_bin_like_navsim() -> None:
    agent_input = make_input()
    images = {}
    for name, base in (("cam_l0", 0), ("cam_f0", 80), ("cam_r0", 160)):
        image = np.zeros((1080, 1920, 3), dtype=np.uint8)
        image[..., 0] = base
        image[:, :, 1] = (np.arange(1920) % 7)[None, :]
        getattr(agent_input.cameras[3], name).image = image
        images[name] = image
    images["cam_l0"][29:31, 417:419, 2] = [[10, 11], [12, 13]]  # rows 29-30, columns 417-418: output (0, 0)
    stitched = stitched_camera(agent_input)
    assert stitched.shape == (256, 1024, 3)
    assert stitched[0, 0, 2] == 12  # (10 + 11 + 12 + 13 + 2) // 4, OpenCV's rounding
    assert (stitched[:, :272, 0] == 0).all() and (stitched[:, 272:752, 0] == 80).all() and (stitched[:, 752:, 0] == 160).all()
    assert downscale_by_4_linear(np.array([[[0], [1], [2], [0]]] * 4, dtype=np.uint8)).item() == 2  # (1+2)*2 = 6 -> 8 // 4
    points = np.array([
        [0.1, -31.9, 1.0],    # bin (128, 0)
        [0.1, -31.9, 0.2],    # at the split height: excluded
        [0.1, -31.9, 150.0],  # above max_height_lidar: excluded
        [32.0, 32.0, 1.0],    # the last edge belongs to the last bin
        [32.1, 0.0, 1.0],     # outside: dropped
    ] + [[-10.2, 5.1, 2.0]] * 7, dtype=np.float32)  # 7 points in one cell: clipped at 5
    cloud = np.zeros((6, len(points)), dtype=np.float32)
    cloud[:3] = points.T
    hist = lidar_histogram(cloud)
    assert hist.shape == (256, 256) and hist.dtype == np.float32
    assert hist[128, 0] == np.float32(0.2) and hist[255, 255] == np.float32(0.2) and hist[87, 148] == 1.0
    assert float(hist.sum()) == pytest.approx(1.4)
    agent_input.lidars[3].lidar_pc = cloud
    np.testing.assert_array_equal(transfuser_features(agent_input)["lidar_feature"][0], hist)
    agent_input.cameras[3].cam_r0.image = None
    with pytest.raises(ValueError, match="cam_r0 at the current frame"):
        transfuser_features(agent_input)


def test_agent_serves_a_mini_checkpoint_batched_and_exports_to_torchscript(tmp_path: Path) -> None:
    assert main(["init", "--out", str(tmp_path / "mini"), "--size", "mini", "--seed", "2"]) == 0
    config = json.loads((tmp_path / "mini" / "config.json").read_text())
    assert config["model"] == "transfuser" and config["size"] == "mini" and config["trained"] is False
    assert config["image_base_width"] == 16 and config["trajectory_sampling"] == {"num_poses": 8, "interval_length": 0.5}
    init_checkpoint(str(tmp_path / "ckpt"), "mini", seed=2, **MICRO)  # narrower still: the same code, faster
    agent = TransfuserAgent(checkpoint=str(tmp_path / "ckpt"))
    assert agent.name() == "transfuser-mini" and agent.max_batch() == 8
    assert agent.get_sensor_config().targets == ["transfuser_camera", "lidar_histogram"]
    sensors = TransfuserAgent({"checkpoint": str(tmp_path / "ckpt"), "inputs": "sensors"}).get_sensor_config()
    assert [sensors.camera_frames(c) for c in ("cam_f0", "cam_l0", "cam_r0", "cam_b0")] == [[3], [3], [3], []]
    assert sensors.lidar_frames() == [3]
    inputs = [make_input(with_sensors=True, seed=s) for s in (0, 1)]
    single = [agent.compute_trajectory(i) for i in inputs]
    batched = agent.compute_trajectories(inputs + [make_input()])  # the last lacks every sensor
    assert single[0].poses.shape == (8, 3) and single[0].aux["bev_semantic"].shape == (128, 256)
    for s, b in zip(single, batched):
        np.testing.assert_allclose(b.poses, s.poses, atol=1e-5)
    assert isinstance(batched[2], ValueError)
    assert agent.checkpoint().sha256 == sha256_of(tmp_path / "ckpt" / "model.pt")
    with pytest.raises(ValueError, match="unknown config key"):
        TransfuserAgent(checkpoint=str(tmp_path / "ckpt"), speed="3")
    meta = export(str(tmp_path / "ckpt"), str(tmp_path / "tf.pt"))
    assert (meta["name"], meta["inputs"], meta["trained"]) == (
        "transfuser-mini", ["transfuser_camera", "lidar_histogram", "ego_status"], False)
    module = torch.jit.load(str(tmp_path / "tf.pt"))
    features = transfuser_features(inputs[1])
    ego_status = torch.from_numpy(np.concatenate([features["status_feature"][4:], features["status_feature"][:4]]))[None]
    with torch.no_grad():
        traced = module(torch.from_numpy(features["camera_feature"])[None], torch.from_numpy(features["lidar_feature"])[None], ego_status)
    np.testing.assert_allclose(traced[0][0].numpy(), single[1].poses, atol=1e-5)


def test_init_checkpoints_are_seeded(tmp_path: Path) -> None:
    first = init_checkpoint(str(tmp_path / "a"), "mini", seed=4, **MICRO)
    again = init_checkpoint(str(tmp_path / "b"), "mini", seed=4, **MICRO)
    other = init_checkpoint(str(tmp_path / "c"), "mini", seed=5, **MICRO)
    assert first.sha256 == again.sha256 != other.sha256
