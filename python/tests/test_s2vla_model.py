"""S2-VLA's network (s2sim.models.s2vla): output shapes of both configurations, the Table II
switches, a few training steps on a fixed batch, and the agent end to end. Checkpoints here are
random-init (untrained); ``internvl3-2b`` runs as a stand-in with InternVL3-2B's interface shapes
but one-layer / low-rank insides."""

from __future__ import annotations

import json
from dataclasses import replace
from pathlib import Path
from typing import Any

import numpy as np
import pytest

torch = pytest.importorskip("torch")

from conftest import make_input  # noqa: E402
from s2sim import protocol  # noqa: E402
from s2sim.checkpoint import CheckpointError, load_checkpoint, sha256_of  # noqa: E402
from s2sim.models.s2vla import build_model  # noqa: E402
from s2sim.models.s2vla.__main__ import main  # noqa: E402
from s2sim.models.s2vla.agent import S2VLAAgent  # noqa: E402
from s2sim.models.s2vla.config import named_config  # noqa: E402
from s2sim.models.s2vla.model import S2VLA  # noqa: E402

torch.set_num_threads(1)


def synthetic_batch(model: S2VLA, batch: int = 1, text_tokens: int = 20, seed: int = 0) -> dict[str, Any]:
    """Random tiles and a short prompt with the right number of image slots, plus every target."""
    config = model.config
    g = torch.Generator().manual_seed(seed)
    slots = config.num_patches * config.tokens_per_tile
    ids = torch.randint(10, 60, (batch, slots + text_tokens), generator=g)
    ids[:, 4:4 + slots] = model.tokenizer.img_context_id
    mask = torch.ones_like(ids, dtype=torch.bool)
    mask[0, :3] = False  # left padding in the first row
    ids[0, :3] = model.tokenizer.pad_id
    ids[0, 3] = 7
    trajectory = torch.cumsum(torch.tensor([[1.2, 0.05, 0.01]]).repeat(8, 1), dim=0)
    bev = torch.zeros(batch, 128, 256, dtype=torch.long)
    bev[:, :, 100:156] = 1
    bev[:, 40:50, 120:136] = 5
    agents = torch.zeros(batch, 30, 5)
    agents[:, 0] = torch.tensor([12.0, 0.5, 0.0, 4.5, 1.9])
    agents[:, 1] = torch.tensor([25.0, -4.0, 0.3, 4.2, 1.8])
    target_ids = torch.randint(60, 100, (batch, 12), generator=g)
    return {
        "pixel_values": torch.randn(batch, config.num_patches, 3, 448, 448, generator=g),
        "input_ids": ids, "attention_mask": mask,
        "ego_history": torch.randn(batch, 28, generator=g),
        "trajectory": trajectory.expand(batch, -1, -1).clone(),
        "bev_semantic": bev, "agent_states": agents,
        "agent_labels": (torch.arange(30) < 2).float().expand(batch, -1).clone(),
        "target_ids": target_ids, "target_mask": torch.ones_like(target_ids, dtype=torch.bool),
    }


def small_tiny(ablation: str = "full") -> S2VLA:
    """``tiny`` with a 4-layer LLM (taps 1..4), a 1-layer ViT and narrower widths: the same data
    flow at a fraction of the cost, for a few cheap training steps."""
    torch.manual_seed(0)
    return S2VLA(named_config("tiny", ablation, llm_layers=4, tap_layers=[1, 2, 3, 4], vit_layers=1, vit_dim=48,
                              vit_attn_dim=48, vit_mlp_dim=96, llm_dim=32, llm_attn_dim=32, llm_mlp_dim=64,
                              spatial_dim=32, adapter_dim=32, adapter_ffn=64, map_channels=[8, 8, 8]))


def test_tiny_full_shapes_and_named_losses() -> None:
    torch.manual_seed(0)
    model = build_model("tiny")
    config = model.config
    assert (config.tap_layers, config.num_action_queries, config.num_visual_queries) == ([3, 8, 13, 18, 23, 24], 64, 64)
    batch = synthetic_batch(model, batch=2)
    seen: list[int] = []
    handle = model.backbone.vision.layers[0].register_forward_hook(lambda m, i, o: seen.append(i[0].shape[1]))
    image, queries = model._vision(batch["pixel_values"])
    assert seen == [64 + 1 + 64]  # [Q_vis; CLS; 8x8 patches] per tile
    handle.remove()
    assert image.shape == (2, 9 * 16, config.llm_dim) and queries.shape == (2, 576, config.vit_dim)
    with torch.no_grad():
        out = model(batch)
    assert out["trajectory"].shape == (2, 8, 3)
    assert out["spatial_features"].shape == (2, 576, 64)
    assert out["bev_semantic"].shape == (2, 7, 128, 256)
    assert out["agent_states"].shape == (2, 30, 5) and out["agent_labels"].shape == (2, 30)
    assert float(out["agent_states"][..., :2].abs().max()) <= 32.0
    assert float(out["trajectory"][..., 2].abs().max()) <= np.pi
    parts = model.loss(batch, out)
    assert sorted(parts) == ["agent", "agent_bce", "agent_l1", "map", "plan", "smoothness", "total", "trajectory_l1"]
    expected = parts["plan"] + 0.1 * parts["agent"] + 0.5 * parts["map"]
    assert float(parts["total"]) == pytest.approx(float(expected), rel=1e-6)
    assert float(parts["plan"]) == pytest.approx(float(parts["trajectory_l1"] + 0.5 * parts["smoothness"]), rel=1e-6)
    # Left padding is masked: changing a padded id changes nothing.
    other = dict(batch, input_ids=batch["input_ids"].clone())
    other["input_ids"][0, 0] = 42
    with torch.no_grad():
        torch.testing.assert_close(model(other)["trajectory"], out["trajectory"])


def test_internvl3_2b_interface_shapes_with_a_shallow_standin() -> None:
    # InternVL3-2B's dimensions (ViT 1024 wide, patch 14, 256 tokens of 4096 per tile, LLM 1536
    # wide with 28 layers); the adapter and heads are narrowed here only to keep the test cheap.
    config = named_config("internvl3-2b", adapter_dim=32, adapter_heads=2, adapter_ffn=32, spatial_dim=32,
                          spatial_heads=2, spatial_layers=1, agent_layers=1, map_channels=[8, 8, 8])
    torch.manual_seed(0)
    model = S2VLA(config)
    language = model.backbone.language
    assert (model.backbone.vision.dim, language.dim, language.num_layers) == (1024, 1536, 28)
    assert model.backbone.projector.net[0].normalized_shape == (4096,)
    assert model.action_queries.shape == (64, 1536) and model.visual_queries.shape == (64, 1024)
    batch = synthetic_batch(model, batch=1, text_tokens=8)
    taps: list[tuple[int, ...]] = []
    shapes: dict[str, tuple[int, ...]] = {}
    hooks = [
        language.register_forward_hook(lambda m, i, o: taps.extend(tuple(o[0][l].shape) for l in config.tap_layers)),
        model.backbone.projector.register_forward_hook(lambda m, i, o: shapes.update(image=tuple(o.shape))),
        model.spatial.register_forward_hook(lambda m, i, o: shapes.update(queries=tuple(i[0].shape))),
    ]
    with torch.no_grad():
        out = model(batch)
    for hook in hooks:
        hook.remove()
    assert shapes == {"image": (9, 256, 1536), "queries": (1, 576, 1024)}  # 2,304 image tokens
    assert taps == [(1, 2304 + 8 + 64, 1536)] * 6  # prompt (image + text) and 64 action queries
    assert out["trajectory"].shape == (1, 8, 3)
    assert out["bev_semantic"].shape == (1, 7, 128, 256) and out["agent_states"].shape == (1, 30, 5)
    with pytest.raises(ValueError, match="the spatial stream needs 9"):
        model._vision(batch["pixel_values"][:, :3])


def test_each_ablation_switch_changes_the_graph() -> None:
    built = {name: small_tiny(name) for name in ("text", "semantic", "spatial", "full")}
    batch = synthetic_batch(built["full"], batch=1)
    has = {name: {part: hasattr(m, part) for part in ("action_queries", "adapter", "visual_queries", "spatial",
                                                      "map_head", "agent_head")} for name, m in built.items()}
    assert has["text"] == dict.fromkeys(has["text"], False)
    assert [k for k, v in has["semantic"].items() if v] == ["action_queries", "adapter"]
    assert [k for k, v in has["spatial"].items() if v] == ["action_queries", "adapter", "visual_queries", "spatial"]
    assert all(has["full"].values())
    assert not hasattr(built["semantic"].adapter.blocks[0], "mhca_vis")
    assert hasattr(built["spatial"].adapter.blocks[0], "mhca_vis")
    # text: teacher-forced logits over the answer; otherwise greedy decoding parsed into poses.
    text = built["text"]
    out = text(batch)
    assert sorted(out) == ["text_logits"] and out["text_logits"].shape == (1, 12, text.tokenizer.vocab_size)
    assert sorted(text.loss(batch, out)) == ["text", "total"]
    text.config = replace(text.config, text_max_new_tokens=6)
    decoded = text({k: v for k, v in batch.items() if k not in ("target_ids", "target_mask", "trajectory")})
    assert decoded["trajectory"].shape == (1, 8, 3) and decoded["text_complete"] == [False]
    with torch.no_grad():
        outs = {name: built[name](batch) for name in ("semantic", "spatial", "full")}
    assert sorted(outs["semantic"]) == ["trajectory"]
    assert sorted(outs["spatial"]) == ["spatial_features", "trajectory"]
    assert sorted(built["spatial"].loss(batch, outs["spatial"])) == ["plan", "smoothness", "total", "trajectory_l1"]
    assert "map" in built["full"].loss(batch, outs["full"])
    # The spatial stream really feeds the plan: other visual queries, another trajectory.
    with torch.no_grad():
        built["spatial"].visual_queries.add_(1.0)
        assert not torch.allclose(built["spatial"](batch)["trajectory"], outs["spatial"]["trajectory"])


@pytest.mark.parametrize("ablation, key, ratio", [("full", "total", 0.6), ("text", "text", 0.7)])
def test_loss_decreases_on_a_fixed_batch(ablation: str, key: str, ratio: float) -> None:
    model = small_tiny(ablation)
    batch = synthetic_batch(model, batch=1)
    optimiser = torch.optim.Adam(model.parameters(), lr=3e-3)
    history = []
    for _ in range(20):
        parts = model.loss(batch, model(batch))
        optimiser.zero_grad()
        parts["total"].backward()
        optimiser.step()
        history.append(float(parts[key]))
    assert history[-1] < ratio * history[0], history


def test_agent_end_to_end_checkpoint_and_serving(tmp_path: Path, start_server: Any) -> None:
    assert main(["init", "--config", "tiny", "--out", str(tmp_path / "ckpt"), "--seed", "3"]) == 0
    _, config, checkpoint = load_checkpoint(tmp_path / "ckpt")
    assert (config["model"], config["trained"], config["s2vla"]["backbone"]) == ("s2vla", False, "tiny")
    assert "untrained" in config["note"]
    agent = S2VLAAgent(checkpoint=str(tmp_path / "ckpt"))
    assert agent.name() == "s2vla" and agent.max_batch() == 4 and agent.checkpoint() == checkpoint
    sensors = agent.get_sensor_config()
    assert sensors.camera_frames("cam_f0") == [3] and sensors.camera_frames("cam_l0") == []
    assert sensors.lidar_frames() == [] and sensors.targets == []
    with_camera = make_input(with_sensors=True)
    results = agent.compute_trajectories([with_camera, make_input()])
    trajectory = results[0]
    assert trajectory.poses.shape == (8, 3) and trajectory.poses.dtype == np.float32
    assert np.isfinite(trajectory.poses).all()
    assert trajectory.aux["bev_semantic"].shape == (128, 256) and trajectory.aux["bev_semantic"].dtype == np.uint8
    assert trajectory.aux["boxes"].shape[1] == 5
    assert isinstance(results[1], ValueError) and "CAM_F0 image of the current frame" in str(results[1])
    narrow = make_input(with_sensors=True)
    narrow.cameras[3].cam_f0.image = np.zeros((256, 1024, 3), dtype=np.uint8)
    with pytest.raises(ValueError, match="CAM_F0 1024x256 tiles into 5 patches, S2-VLA needs 9"):
        agent.compute_trajectory(narrow)
    # Served the way `python3 -m s2sim.serve s2sim.models.s2vla.agent:S2VLAAgent` serves it.
    server = start_server(S2VLAAgent)
    client = server.client()
    hello = client.hello({"checkpoint": str(tmp_path / "ckpt")})
    assert hello["policy"] == "s2vla" and hello["sensors"]["cameras"] == {"cam_f0": [3]}
    assert hello["checkpoint"]["sha256"] == sha256_of(tmp_path / "ckpt" / "model.pt")
    reply = client.request(protocol.encode_plan(1, [with_camera]))
    np.testing.assert_allclose(np.array(reply["results"][0]["poses"]), trajectory.poses, atol=1e-5)
    # A checkpoint of another model, or with bad hyper-parameters, is refused by name.
    config_path = tmp_path / "ckpt" / "config.json"
    config["s2vla"]["num_visual_queries"] = 32
    config_path.write_text(json.dumps(config))
    with pytest.raises(CheckpointError, match=r"config\.json: .*not a square grid"):
        S2VLAAgent(checkpoint=str(tmp_path / "ckpt"))
    config_path.write_text(json.dumps(dict(config, model="transfuser")))
    with pytest.raises(CheckpointError, match="model is 'transfuser', expected 's2vla'"):
        S2VLAAgent(checkpoint=str(tmp_path / "ckpt"))


def test_trainer_contract_on_s2sim_training_samples() -> None:
    # s2sim.train's model section -> build_model; a batch of the sample format's keys (tiles
    # stored as uint8, pre-pooled to tiny's 112 px) is completed by the model itself.
    from s2sim.train.models import build_model as trainer_build_model
    from s2sim.models.s2vla.tiling import dynamic_tiles, normalize, tiles_uint8

    small = {"llm_layers": 4, "tap_layers": [1, 2, 3, 4], "vit_layers": 1, "llm_dim": 32, "llm_attn_dim": 32,
             "llm_mlp_dim": 64, "spatial_dim": 32, "adapter_dim": 32, "adapter_ffn": 64, "map_channels": [8, 8, 8]}
    image = np.random.default_rng(1).integers(0, 256, size=(1080, 1920, 3), dtype=np.uint8)
    stored = tiles_uint8(image, pool=4)
    assert stored.shape == (9, 3, 112, 112) and stored.dtype == np.uint8
    pooled = torch.nn.functional.avg_pool2d(dynamic_tiles(image), 4)
    assert float((normalize(torch.from_numpy(stored).float()) - pooled).abs().max()) < 0.01  # uint8 rounding only
    history = torch.zeros(2, 4, 7)
    history[:, :, 0] = torch.tensor([-4.5, -3.0, -1.5, 0.0])
    history[:, :, 3] = 3.0
    batch = {
        "token": ["a", "b"],
        "cam_f0_tiles": torch.from_numpy(np.stack([stored, stored])),
        "ego_status": torch.tensor([[3.0, 0.0, 0.0, 0.0, 0, 1, 0, 0], [3.0, 0.0, 0.0, 0.0, 1, 0, 0, 0]]),
        "ego_history": history,
        "trajectory": torch.cumsum(torch.full((2, 8, 3), 0.1), dim=1),
        "bev_semantic": torch.zeros(2, 128, 256, dtype=torch.uint8),
        "agent_states": torch.zeros(2, 30, 5),
        "agent_labels": torch.zeros(2, 30, dtype=torch.uint8),
    }
    torch.manual_seed(0)
    model = trainer_build_model({"name": "s2vla-tiny", **small})
    parts = model.loss(batch, model(batch))
    assert "map" in parts and float(parts["agent_l1"]) == 0.0  # no ground-truth boxes: nothing matched
    prepared = model.prepare(batch)
    assert prepared["ego_history"].shape == (2, 28) and prepared["input_ids"].shape[0] == 2
    tokenizer = model.tokenizer
    assert tokenizer.decode(prepared["input_ids"][1].tolist()).count("LEFT") == 1
    text = trainer_build_model({"name": "s2vla-tiny", "ablation": "text", **small})
    assert sorted(text.loss(batch, text(batch))) == ["text", "total"]
    config = model.checkpoint_config()
    assert config["model"] == "s2vla" and config["s2vla"]["llm_layers"] == 4
    assert config["trajectory_sampling"] == {"num_poses": 8, "interval_length": 0.5}


def test_frozen_backbone_with_lora_trains_only_adapters_and_s2vla_modules() -> None:
    torch.manual_seed(0)
    plain = small_tiny("semantic")
    torch.manual_seed(0)
    staged = S2VLA(replace(plain.config, freeze_backbone=True, lora_rank=8, lora_alpha=16.0))
    # 4 layers x (qkv, out) adapters; fresh adapters (B = 0) leave the function unchanged.
    adapters = [n for n in staged.state_dict() if n.endswith("lora_a")]
    assert len(adapters) == 8 and adapters[0] == "backbone.language.layers.0.qkv.lora_a"
    missing = staged.load_state_dict(plain.state_dict(), strict=False).missing_keys
    assert sorted(missing) == sorted(n for n in staged.state_dict() if "lora_" in n)
    batch = synthetic_batch(plain, batch=1)
    with torch.no_grad():
        torch.testing.assert_close(staged(batch)["trajectory"], plain(batch)["trajectory"])
    trainable = {n for n, p in staged.named_parameters() if p.requires_grad}
    assert all("lora_" in n for n in trainable if n.startswith("backbone."))
    assert {"action_queries", "adapter.tokens"} <= trainable and "backbone.language.tokens.weight" not in trainable
    staged.loss(batch, staged(batch))["total"].backward()
    assert staged.backbone.vision.patch.weight.grad is None
    assert staged.backbone.language.layers[0].qkv.lora_b.grad is not None


def test_training_stages_two_and_three(tmp_path: Path) -> None:
    from s2sim.checkpoint import save_checkpoint

    small = {"llm_layers": 4, "tap_layers": [1, 2, 3, 4], "vit_layers": 1, "llm_dim": 32, "llm_attn_dim": 32,
             "llm_mlp_dim": 64, "spatial_dim": 32, "adapter_dim": 32, "adapter_ffn": 64, "map_channels": [8, 8, 8]}
    torch.manual_seed(0)
    stage2 = build_model({"name": "s2vla-tiny", "freeze_backbone": True, "lora_rank": 8, "spatial_refinement": False,
                          **small})
    batch = synthetic_batch(stage2, batch=1)
    with torch.no_grad():
        stage2.adapter.blocks[0].mhca_vis.out_proj.bias.add_(5.0)  # bypassed: no effect in stage 2
        before = stage2(batch)["trajectory"]
    save_checkpoint(tmp_path / "stage2", stage2.state_dict(), stage2.checkpoint_config())
    stage3 = build_model({"name": "s2vla-tiny", "lora_rank": 8, "trainable": "spatial_refinement",
                          "init_from": str(tmp_path / "stage2"), **small})
    trainable = sorted({n.split(".")[0] if not n.startswith("adapter") else n.split(".")[3]
                        for n, p in stage3.named_parameters() if p.requires_grad})
    assert trainable == ["mhca_vis", "norm_fuse", "to_adapter"]
    with torch.no_grad():
        after = stage3(batch)["trajectory"]
    assert float((after - before).abs().max()) > 1e-3  # the refinement is back in the graph
    with pytest.raises(CheckpointError, match="weights do not fit this model"):
        build_model({"name": "s2vla-tiny", "init_from": str(tmp_path / "stage2")})
    with pytest.raises(ValueError, match="trainable 'spatial_refinement' needs spatial_stream"):
        build_model({"name": "s2vla-tiny", "ablation": "semantic", "trainable": "spatial_refinement"})
