"""NAVSIM's Ego-Status MLP (s2sim.models.ego_status_mlp), the checkpoint convention and the
TorchScript export. Checkpoints here are random-init (untrained): nothing is trained."""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pytest

torch = pytest.importorskip("torch")

from s2sim.agent import AgentInput, Cameras, EgoStatus, Lidar, TrajectorySampling  # noqa: E402
from s2sim.checkpoint import CheckpointError, load_checkpoint, save_checkpoint, sha256_of  # noqa: E402
from s2sim.export_torchscript import export  # noqa: E402
from s2sim.models.ego_status_mlp import (  # noqa: E402
    EgoStatusMLP,
    EgoStatusMLPAgent,
    ego_status_features,
    init_checkpoint,
    main,
)

NAVSIM_PARAMETERS = 8 * 512 + 512 + 2 * (512 * 512 + 512) + 512 * 24 + 24


def make_input(vx: float, vy: float, ax: float, ay: float, command: int) -> AgentInput:
    one_hot = np.zeros(4, dtype=np.float32)
    one_hot[command] = 1.0
    statuses = [
        EgoStatus(
            ego_pose=np.array([(f - 3) * 0.5 * vx, 0.0, 0.0], dtype=np.float32),
            ego_velocity=np.array([vx, vy], dtype=np.float32),
            ego_acceleration=np.array([ax, ay], dtype=np.float32),
            driving_command=one_hot,
        )
        for f in range(4)
    ]
    return AgentInput(ego_statuses=statuses, cameras=[Cameras() for _ in range(4)], lidars=[Lidar() for _ in range(4)])


INPUTS = [
    make_input(0.0, 0.0, 0.0, 0.0, 1),
    make_input(5.2, 0.1, 0.3, -0.05, 0),
    make_input(12.7, -0.4, -1.8, 0.2, 2),
    make_input(25.0, 1.5, -4.0, 0.9, 3),
]


@pytest.fixture()
def checkpoint_dir(tmp_path: Path) -> Path:
    init_checkpoint(str(tmp_path / "ckpt"), seed=3)
    return tmp_path / "ckpt"


def test_architecture_is_navsims() -> None:
    model = EgoStatusMLP()
    layers = list(model._mlp)
    assert [type(m).__name__ for m in layers] == ["Linear", "ReLU", "Linear", "ReLU", "Linear", "ReLU", "Linear"]
    assert [(m.in_features, m.out_features) for m in layers if isinstance(m, torch.nn.Linear)] == [
        (8, 512),
        (512, 512),
        (512, 512),
        (512, 24),
    ]
    assert sum(p.numel() for p in model.parameters()) == NAVSIM_PARAMETERS == 542_232
    # NAVSIM's parameter names (agent._mlp.N.*, without the Lightning prefix).
    assert sorted(model.state_dict()) == sorted(f"_mlp.{i}.{k}" for i in (0, 2, 4, 6) for k in ("weight", "bias"))
    out = model(torch.zeros(5, 8))
    assert out.shape == (5, 8, 3) and out.dtype == torch.float32
    assert EgoStatusMLP(num_poses=12)(torch.zeros(2, 8)).shape == (2, 12, 3)


def test_features_are_velocity_acceleration_command_of_the_current_frame() -> None:
    agent_input = make_input(5.2, 0.1, 0.3, -0.05, 0)
    agent_input.ego_statuses[0].ego_velocity = np.array([99.0, 99.0], dtype=np.float32)  # old frame: unused
    features = ego_status_features(agent_input)
    assert features.dtype == np.float32
    np.testing.assert_array_equal(features, np.array([5.2, 0.1, 0.3, -0.05, 1, 0, 0, 0], dtype=np.float32))


def test_checkpoint_round_trip(checkpoint_dir: Path) -> None:
    state_dict, config, checkpoint = load_checkpoint(checkpoint_dir)
    assert config["model"] == "ego_status_mlp"
    assert config["trained"] is False
    assert config["trajectory_sampling"] == {"num_poses": 8, "interval_length": 0.5}
    assert checkpoint.path == str((checkpoint_dir / "model.pt").resolve())
    assert checkpoint.sha256 == sha256_of(checkpoint_dir / "model.pt")
    assert len(checkpoint.sha256) == 64
    assert (checkpoint_dir / "sha256").read_text().split()[0] == checkpoint.sha256
    # The .pt path loads the same checkpoint; a re-save of the same weights is identical.
    again, _, by_file = load_checkpoint(checkpoint_dir / "model.pt")
    assert by_file == checkpoint
    for key, value in state_dict.items():
        assert torch.equal(value, again[key])
    copy = save_checkpoint(checkpoint_dir.parent / "copy", state_dict, config)
    _, config_copy, _ = load_checkpoint(copy.path)
    assert config_copy == config
    # The same seed gives the same weights; another seed others.
    init_checkpoint(str(checkpoint_dir.parent / "same"), seed=3)
    init_checkpoint(str(checkpoint_dir.parent / "other"), seed=4)
    same, _, _ = load_checkpoint(checkpoint_dir.parent / "same")
    other, _, _ = load_checkpoint(checkpoint_dir.parent / "other")
    assert torch.equal(same["_mlp.0.weight"], state_dict["_mlp.0.weight"])
    assert not torch.equal(other["_mlp.0.weight"], state_dict["_mlp.0.weight"])


def test_sha_mismatch_is_a_clear_error(checkpoint_dir: Path) -> None:
    (checkpoint_dir / "sha256").write_text("0" * 64 + "  model.pt\n")
    with pytest.raises(CheckpointError, match=r"model\.pt: SHA-256 mismatch: the file hashes to [0-9a-f]{64}"):
        load_checkpoint(checkpoint_dir)
    with pytest.raises(CheckpointError, match="SHA-256 mismatch"):
        EgoStatusMLPAgent(checkpoint=str(checkpoint_dir))
    (checkpoint_dir / "sha256").unlink()  # no hash file: the computed hash is reported
    _, _, checkpoint = load_checkpoint(checkpoint_dir)
    assert checkpoint.sha256 == sha256_of(checkpoint_dir / "model.pt")


def test_missing_files_bad_json_and_missing_keys_name_the_file(checkpoint_dir: Path, tmp_path: Path) -> None:
    with pytest.raises(CheckpointError, match="nothing: no such checkpoint"):
        load_checkpoint(tmp_path / "nothing")
    empty = tmp_path / "empty"
    empty.mkdir()
    with pytest.raises(CheckpointError, match=r"empty/model\.pt: missing weights file"):
        load_checkpoint(empty)
    config_path = checkpoint_dir / "config.json"
    config = json.loads(config_path.read_text())
    config_path.write_text("{oops")
    with pytest.raises(CheckpointError, match=r"ckpt/config\.json: not valid JSON"):
        load_checkpoint(checkpoint_dir)
    del config["trajectory_sampling"]["num_poses"]
    config_path.write_text(json.dumps(config))
    with pytest.raises(CheckpointError, match=r"config\.json: missing key 'trajectory_sampling\.num_poses'"):
        load_checkpoint(checkpoint_dir)
    config_path.unlink()
    with pytest.raises(CheckpointError, match=r"ckpt/config\.json: missing config\.json"):
        load_checkpoint(checkpoint_dir)


def test_agent_reports_no_sensors_batch_64_and_its_checkpoint(checkpoint_dir: Path) -> None:
    agent = EgoStatusMLPAgent(checkpoint=str(checkpoint_dir))
    assert agent.name() == "ego_status_mlp"
    assert agent.max_batch() == 64
    config = agent.get_sensor_config()
    assert all(config.camera_frames(c) == [] for c in ("cam_f0", "cam_l0", "cam_b0"))
    assert config.lidar_frames() == [] and config.targets == []
    assert agent.checkpoint().sha256 == sha256_of(checkpoint_dir / "model.pt")
    assert agent.trajectory_sampling == TrajectorySampling(num_poses=8, interval_length=0.5)
    # The hello's config map works too; unknown keys and a missing checkpoint are refused.
    assert EgoStatusMLPAgent({"checkpoint": str(checkpoint_dir)}).checkpoint() == agent.checkpoint()
    with pytest.raises(ValueError, match="unknown config key"):
        EgoStatusMLPAgent(checkpoint=str(checkpoint_dir), speed="3")
    with pytest.raises(ValueError, match="needs checkpoint=PATH"):
        EgoStatusMLPAgent()


def test_batched_equals_unbatched_and_the_module(checkpoint_dir: Path) -> None:
    agent = EgoStatusMLPAgent(checkpoint=str(checkpoint_dir))
    single = [agent.compute_trajectory(i).poses for i in INPUTS]
    batched = agent.compute_trajectories(INPUTS)
    assert len(batched) == len(INPUTS)
    for s, b in zip(single, batched):
        assert s.shape == (8, 3) and s.dtype == np.float32
        np.testing.assert_allclose(b.poses, s, rtol=0, atol=1e-6)
    assert np.abs(single[0] - single[3]).max() > 0.1  # not a constant function
    with torch.no_grad():
        direct = agent.model(torch.from_numpy(np.stack([ego_status_features(i) for i in INPUTS])))
    np.testing.assert_allclose(direct.numpy(), np.stack(single), rtol=0, atol=1e-6)
    # One bad input fails alone.
    bad = make_input(1.0, 0.0, 0.0, 0.0, 1)
    bad.ego_statuses[-1].driving_command = np.zeros(3, dtype=np.float32)
    mixed = agent.compute_trajectories([INPUTS[1], bad, INPUTS[2]])
    assert isinstance(mixed[1], ValueError)
    np.testing.assert_allclose(mixed[0].poses, single[1], atol=1e-6)
    np.testing.assert_allclose(mixed[2].poses, single[2], atol=1e-6)


def test_init_cli_and_torchscript_export(tmp_path: Path) -> None:
    assert main(["init", "--out", str(tmp_path / "ckpt"), "--seed", "7"]) == 0
    meta = export(str(tmp_path / "ckpt"), str(tmp_path / "module.pt"))
    sidecar = json.loads((tmp_path / "module.pt.json").read_text())
    assert sidecar == meta
    assert sidecar["format"] == "s2sim-torchscript-policy" and sidecar["signature"] == 1
    assert (sidecar["name"], sidecar["num_poses"], sidecar["interval_s"]) == ("ego_status_mlp", 8, 0.5)
    assert sidecar["inputs"] == ["ego_status"]
    assert sidecar["checkpoint_sha256"] == sha256_of(tmp_path / "ckpt" / "model.pt")
    module = torch.jit.load(str(tmp_path / "module.pt"))
    agent = EgoStatusMLPAgent(checkpoint=str(tmp_path / "ckpt"))
    features = torch.from_numpy(np.stack([ego_status_features(i) for i in INPUTS]))
    with torch.no_grad():
        np.testing.assert_allclose(module(features).numpy(), agent.model(features).numpy(), atol=1e-6)
    assert not math.isnan(float(module(features).sum()))


def test_navsim_prefixed_weights_load_and_mismatched_configs_are_refused(checkpoint_dir: Path, tmp_path: Path) -> None:
    state_dict, config, _ = load_checkpoint(checkpoint_dir)
    # A NAVSIM Lightning state dict names the parameters agent._mlp.N.*.
    save_checkpoint(tmp_path / "navsim", {f"agent.{k}": v for k, v in state_dict.items()}, config)
    navsim = EgoStatusMLPAgent(checkpoint=str(tmp_path / "navsim"))
    ours = EgoStatusMLPAgent(checkpoint=str(checkpoint_dir))
    np.testing.assert_array_equal(navsim.compute_trajectory(INPUTS[2]).poses, ours.compute_trajectory(INPUTS[2]).poses)
    small = dict(config, hidden_layer_dim=256)
    save_checkpoint(tmp_path / "small", state_dict, small)
    with pytest.raises(CheckpointError, match=r"small/model\.pt: weights do not fit the config"):
        EgoStatusMLPAgent(checkpoint=str(tmp_path / "small"))
    save_checkpoint(tmp_path / "other", state_dict, dict(config, model="transfuser"))
    with pytest.raises(CheckpointError, match=r"other/config\.json: model is 'transfuser'"):
        EgoStatusMLPAgent(checkpoint=str(tmp_path / "other"))
