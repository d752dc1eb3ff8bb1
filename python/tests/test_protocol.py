"""The wire format: every message survives encode -> frame -> decode, and every kind of
malformed input is a ProtocolError that names the field."""

from __future__ import annotations

import io
import math
import struct

import msgpack
import numpy as np
import pytest

from conftest import make_input
from s2sim import protocol
from s2sim.agent import Checkpoint, SensorConfig, Trajectory, TrajectorySampling
from s2sim.protocol import ProtocolError


def through_the_wire(message: dict) -> dict:
    """encode -> frame -> read back from a byte stream -> decode."""
    data = protocol.encode_frame(message)
    (length,) = struct.unpack(">I", data[:4])
    assert length == len(data) - 4
    stream = io.BytesIO(data)
    decoded = protocol.read_message(stream)
    assert stream.read() == b""  # exactly one frame consumed
    return decoded


def test_client_hello_round_trip() -> None:
    hello = protocol.ClientHello(protocol=1, client="s2sim 0.1.0",
                                 config={"checkpoint": "/w/model.pt", "device": "cuda:0"})
    message = through_the_wire(protocol.encode_client_hello(hello))
    assert message["type"] == "hello"
    assert protocol.decode_client_hello(message) == hello


def test_server_hello_round_trip() -> None:
    sensors = SensorConfig(cam_f0=True, cam_l0=[3], cam_b0=[2, 0, 2], lidar_pc=[3],
                           targets=["bev_semantic", "agents", "transfuser_camera",
                                    "lidar_histogram"])
    hello = protocol.ServerHello(
        policy="transfuser", sensors=sensors, inputs=["privileged_objects", "privileged_map"],
        max_batch=32, sampling=TrajectorySampling(num_poses=10, interval_length=0.4),
        checkpoint=Checkpoint(path="/w/tf.ckpt", sha256="ab" * 32))
    wire = protocol.encode_server_hello(hello)
    # The sensor map is NAVSIM's selection as frame lists; absent cameras are left out.
    assert wire["sensors"] == {
        "cameras": {"cam_f0": [0, 1, 2, 3], "cam_l0": [3], "cam_b0": [0, 2]},
        "lidar": [3],
        "targets": ["bev_semantic", "agents", "transfuser_camera", "lidar_histogram"]}
    assert wire["sampling"] == {"num_poses": 10, "interval_s": 0.4}
    decoded = protocol.decode_server_hello(through_the_wire(wire))
    assert decoded.policy == "transfuser"
    assert decoded.sensors.camera_frames("cam_f0") == [0, 1, 2, 3]
    assert decoded.sensors.camera_frames("cam_b0") == [0, 2]
    assert decoded.sensors.camera_frames("cam_r2") == []
    assert decoded.sensors.lidar_frames() == [3]
    assert decoded.sensors.targets == sensors.targets
    assert decoded.inputs == ["privileged_objects", "privileged_map"]
    assert decoded.max_batch == 32
    assert decoded.sampling == TrajectorySampling(num_poses=10, interval_length=0.4)
    assert decoded.checkpoint == Checkpoint(path="/w/tf.ckpt", sha256="ab" * 32)


def test_server_hello_without_sensors_is_empty_map() -> None:
    wire = protocol.encode_server_hello(protocol.ServerHello(policy="cv"))
    assert wire["sensors"] == {} and wire["inputs"] == [] and "checkpoint" not in wire


@pytest.mark.parametrize("hello, field", [
    (protocol.ServerHello(policy="p", max_batch=0), "hello.max_batch"),
    (protocol.ServerHello(policy="p", max_batch=1025), "hello.max_batch"),
    (protocol.ServerHello(policy="p", sampling=TrajectorySampling(81, 0.5)), "num_poses"),
    (protocol.ServerHello(policy="p", sampling=TrajectorySampling(8, 0.0)), "interval_s"),
    (protocol.ServerHello(policy="p", inputs=["drivable_area"]), "hello.inputs"),
    (protocol.ServerHello(policy="p", sensors=SensorConfig(targets=["depth"])), "targets"),
    (protocol.ServerHello(policy="p", sensors=SensorConfig(cam_f0=[4])), "cam_f0"),
    (protocol.ServerHello(policy="p", checkpoint=Checkpoint("/x", "AB" * 32)), "sha256"),
])
def test_server_hello_refuses_what_s2sim_would_refuse(hello: protocol.ServerHello,
                                                      field: str) -> None:
    with pytest.raises(ProtocolError, match=field):
        protocol.encode_server_hello(hello)


def test_plan_round_trip_with_every_blob() -> None:
    full = make_input(vx=7.25, vy=-0.1, token="scene-full", with_sensors=True)
    bare = make_input(vx=0.0, vy=0.0, token="scene-bare")
    message = through_the_wire(protocol.encode_plan(17, [full, bare]))
    request = protocol.decode_plan(message)
    assert request.id == 17
    got, got_bare = request.observations
    assert got.token == "scene-full" and got.timestamp_us == 1_700_000_000_123_456
    for want, have in zip(full.ego_statuses, got.ego_statuses):
        for name in ("ego_pose", "ego_velocity", "ego_acceleration", "driving_command"):
            assert getattr(have, name).dtype == np.float32
            np.testing.assert_array_equal(getattr(have, name), getattr(want, name))
    # -0.1 travels as float64 of the float32 value and arrives as that float32.
    assert got.ego_statuses[-1].ego_velocity[1] == np.float32(-0.1)

    cam = got.cameras[3].cam_f0
    want_cam = full.cameras[3].cam_f0
    assert cam.image.shape == (1080, 1920, 3) and cam.image.dtype == np.uint8
    np.testing.assert_array_equal(cam.image, want_cam.image)
    assert not cam.image.flags.writeable and not cam.image.flags.owndata  # a view, no copy
    np.testing.assert_array_equal(cam.sensor2lidar_rotation, want_cam.sensor2lidar_rotation)
    np.testing.assert_array_equal(cam.sensor2lidar_translation, [1.5, 0.0, 1.6])
    np.testing.assert_array_equal(cam.intrinsics, want_cam.intrinsics)
    np.testing.assert_array_equal(cam.distortion, want_cam.distortion)
    np.testing.assert_array_equal(got.cameras[1].cam_l0.image, full.cameras[1].cam_l0.image)
    assert got.cameras[3].cam_l0.image is None and got.cameras[0].cam_f0.image is None

    assert got.lidars[3].lidar_pc.shape == (6, 5000) and got.lidars[3].lidar_pc.dtype == np.float32
    np.testing.assert_array_equal(got.lidars[3].lidar_pc, full.lidars[3].lidar_pc)
    assert got.lidars[0].lidar_pc.shape == (6, 0)
    assert got.lidars[1].lidar_pc is None and got.lidars[2].lidar_pc is None

    assert set(got.targets) == {"bev_semantic", "agent_states", "agent_labels", "num_agents",
                                "transfuser_camera", "lidar_histogram"}
    for key, want in full.targets.items():
        np.testing.assert_array_equal(got.targets[key], want)
    assert got.targets["agent_states"].dtype == np.float32
    assert got.targets["transfuser_camera"].shape == (256, 1024, 3)
    assert int(got.targets["num_agents"]) == 4

    assert got.objects == full.objects
    np.testing.assert_array_equal(got.map.centerline_xy, full.map.centerline_xy)
    np.testing.assert_array_equal(got.map.centerline_speed_limit_mps,
                                  full.map.centerline_speed_limit_mps)
    np.testing.assert_array_equal(got.map.red_light_stop_xy, [[30.0, 0.5]])

    assert got_bare.targets == {} and got_bare.objects is None and got_bare.map is None
    assert all(l.lidar_pc is None for l in got_bare.lidars)


def test_camera_to_ego_is_row_major_4x4() -> None:
    wire = protocol.encode_observation(make_input(with_sensors=True))
    front = [c for c in wire["cameras"] if c["name"] == "cam_f0"][0]
    assert front["frame"] == 3 and front["width"] == 1920 and front["height"] == 1080
    assert front["camera_to_ego"] == [0, 0, 1, 1.5, -1, 0, 0, 0, 0, -1, 0, 1.6, 0, 0, 0, 1]
    assert front["intrinsics"][:3] == [1000.0, 0.0, 960.0]
    # Cameras are ordered by frame, then camera: cam_l0 (frame 1) before cam_f0 (frame 3).
    assert [(c["name"], c["frame"]) for c in wire["cameras"]] == [("cam_l0", 1), ("cam_f0", 3)]
    assert isinstance(front["rgb"], memoryview)  # handed to msgpack without a copy


def test_reply_round_trip() -> None:
    poses = np.array([[1.5, 0.25, 0.125], [3.0, 0.5, 0.25]], dtype=np.float32)
    bev = np.arange(128 * 256, dtype=np.uint32).reshape(128, 256).astype(np.uint8)
    trajectory = Trajectory(poses=poses, trajectory_sampling=TrajectorySampling(2, 0.5),
                            aux={"bev_semantic": bev, "boxes": [[10, 1, 0.5, 4.5, 2.0]]})
    results = [protocol.encode_result(trajectory), {"error": "no route"}]
    message = through_the_wire(protocol.encode_reply(5, results))
    reply = protocol.decode_reply(message, expected_id=5, expected_count=2)
    plan, failure = reply.results
    np.testing.assert_array_equal(plan.poses, poses.astype(np.float64))
    assert plan.trajectory_sampling == TrajectorySampling(2, 0.5)
    np.testing.assert_array_equal(plan.aux["bev_semantic"], bev)
    np.testing.assert_array_equal(plan.aux["boxes"], [[10, 1, 0.5, 4.5, 2.0]])
    assert failure == protocol.ObservationError("no route")
    with pytest.raises(ProtocolError, match="reply.id: 5, expected 6"):
        protocol.decode_reply(message, expected_id=6)
    with pytest.raises(ProtocolError, match="reply.results: 2 results for 3"):
        protocol.decode_reply(message, expected_count=3)


def test_result_poses_are_float64_of_the_float32_values() -> None:
    poses = np.array([[0.1, 0.2, 0.3]], dtype=np.float32)
    result = protocol.encode_result(Trajectory(poses, TrajectorySampling(1, 0.5)))
    assert result["poses"] == [[float(np.float32(0.1)), float(np.float32(0.2)),
                                float(np.float32(0.3))]]
    assert result["poses"][0][0] == 0.10000000149011612 and result["poses"][0][0] != 0.1
    assert type(result["poses"][0][0]) is float and result["interval_s"] == 0.5


@pytest.mark.parametrize("poses, field", [
    (np.array([[1.0, 0.0, 0.0], [math.nan, 0.0, 0.0]]), r"poses\[1\]: not finite"),
    (np.array([[1.0, 0.0, math.inf], [2.0, 0.0, 0.0]]), r"poses\[0\]: not finite"),
    (np.zeros((2, 2)), r"poses: shape \(2, 2\)"),
    (np.zeros(6), r"poses: shape \(6,\)"),
    (np.zeros((3, 3)), "3 poses, but trajectory_sampling.num_poses is 2"),
    (np.array([["a", "b", "c"], ["d", "e", "f"]]), "not numeric"),
])
def test_bad_trajectories_are_named(poses: np.ndarray, field: str) -> None:
    with pytest.raises(ProtocolError, match=field):
        protocol.encode_result(Trajectory(poses, TrajectorySampling(2, 0.5)))


def test_error_shutdown_bye_round_trip() -> None:
    error = protocol.decode_error(through_the_wire(protocol.encode_error("model raised", 9)))
    assert error == protocol.ErrorMessage("model raised", 9)
    refusal = protocol.decode_error(through_the_wire(protocol.encode_error("no")))
    assert refusal.id is None
    assert through_the_wire(protocol.encode_shutdown()) == {"type": "shutdown"}
    protocol.decode_bye(through_the_wire(protocol.encode_bye()))
    with pytest.raises(protocol.ServerError, match="model raised"):
        protocol.decode_reply(protocol.encode_error("model raised", 9))


# ------------------------------------------------------------------------- framing errors


def test_truncated_frame() -> None:
    data = protocol.encode_frame({"type": "shutdown"})
    with pytest.raises(ProtocolError, match=r"frame: truncated payload \(5 of 15 bytes\)"):
        protocol.read_frame(io.BytesIO(data[:9]))
    with pytest.raises(ProtocolError, match="frame: truncated header"):
        protocol.read_frame(io.BytesIO(data[:2]))
    with pytest.raises(ProtocolError, match=r"frame: truncated \(5 of 15 bytes\)"):
        protocol.parse_frames(data[:9])
    assert protocol.read_frame(io.BytesIO(b"")) is None  # a clean end between frames


def test_zero_length_frame() -> None:
    with pytest.raises(ProtocolError, match="frame: length 0"):
        protocol.read_frame(io.BytesIO(b"\0\0\0\0"))


def test_oversized_length_is_refused_before_reading() -> None:
    header = struct.pack(">I", 2000)
    with pytest.raises(ProtocolError, match="frame: length 2000 exceeds the limit of 1000 bytes"):
        protocol.read_frame(io.BytesIO(header), max_bytes=1000)  # no payload needed
    with pytest.raises(ProtocolError, match="exceeds the limit of 1073741824"):
        protocol.read_frame(io.BytesIO(b"\xff\xff\xff\xff"))


def test_frame_that_is_not_a_map() -> None:
    for payload, kind in ((msgpack.packb([1, 2]), "list"), (msgpack.packb("hello"), "str"),
                          (msgpack.packb(7), "int")):
        with pytest.raises(ProtocolError, match=f"frame: not a msgpack map \\(got {kind}\\)"):
            protocol.unpack_message(payload)


def test_frame_with_trailing_bytes_or_garbage() -> None:
    with pytest.raises(ProtocolError, match="frame: trailing bytes"):
        protocol.unpack_message(msgpack.packb({"type": "bye"}) + b"\x00")
    with pytest.raises(ProtocolError, match="frame: not valid msgpack"):
        protocol.unpack_message(b"\xc1")  # never used in msgpack
    with pytest.raises(ProtocolError, match="frame: map key 1 is not a str"):
        protocol.unpack_message(msgpack.packb({1: "x"}))


def plan_message(with_sensors: bool = True) -> dict:
    """A plan that went through msgpack, so blobs are bytes as a server sees them."""
    return protocol.unpack_message(protocol.pack_message(
        protocol.encode_plan(1, [make_input(with_sensors=with_sensors)])))


def test_str_where_bin_is_required() -> None:
    message = plan_message()
    message["observations"][0]["cameras"][1]["rgb"] = "not bytes"
    with pytest.raises(ProtocolError,
                       match=r"plan\.observations\[0\]\.cameras\[1\]\.rgb: expected bin, got str"):
        protocol.decode_plan(message)


def test_wrong_blob_length() -> None:
    message = plan_message()
    message["observations"][0]["lidars"][1]["num_points"] = 4999
    with pytest.raises(ProtocolError, match=r"plan\.observations\[0\]\.lidars\[1\]\.points: "
                                            r"120000 bytes, expected 119976 for float32 \(6, 4999\)"):
        protocol.decode_plan(message)
    message = plan_message()
    message["observations"][0]["targets"]["bev_semantic"] = b"\0" * 100
    with pytest.raises(ProtocolError, match=r"targets\.bev_semantic: 100 bytes, expected 32768"):
        protocol.decode_plan(message)
    message = plan_message()
    message["observations"][0]["map"]["centerline_speed_limit_mps"] = b"\0" * 80
    with pytest.raises(ProtocolError, match=r"map\.centerline_speed_limit_mps: 80 bytes, "
                                            r"expected 88"):
        protocol.decode_plan(message)


@pytest.mark.parametrize("edit, field", [
    (lambda o: o.pop("ego_history"), r"observations\[0\]\.ego_history: missing"),
    (lambda o: o["ego_history"].pop(), r"ego_history: expected 4 frames, got 3"),
    (lambda o: o["ego_history"][2].update(velocity=[1.0]),
     r"ego_history\[2\]\.velocity: expected 2 numbers, got 1"),
    (lambda o: o["ego_history"][0]["pose"].__setitem__(1, "x"),
     r"ego_history\[0\]\.pose\[1\]: expected a number, got str"),
    (lambda o: o.update(timestamp_us=1.5), r"timestamp_us: expected int, got float"),
    (lambda o: o.update(token=b"abc"), r"token: expected str, got bin"),
    (lambda o: o["cameras"][0].update(frame=4), r"cameras\[0\]\.frame: 4 is outside 0\.\.3"),
    (lambda o: o["cameras"][0].update(name="cam_x"), r"cameras\[0\]\.name: unknown camera"),
    (lambda o: o["cameras"][0].update(width=True), r"cameras\[0\]\.width: expected int, got bool"),
    (lambda o: o["objects"][1].pop("vy"), r"objects\[1\]\.vy: missing"),
    (lambda o: o["targets"].update(num_agents=31), r"targets\.num_agents: 31 is outside"),
])
def test_malformed_observation_names_the_field(edit, field: str) -> None:
    message = plan_message()
    edit(message["observations"][0])
    with pytest.raises(ProtocolError, match=field):
        protocol.decode_plan(message)


def test_plan_batch_bounds_and_id() -> None:
    message = plan_message(with_sensors=False)
    with pytest.raises(ProtocolError, match=r"plan\.observations: 1 observations, expected 1\.\.0"):
        protocol.decode_plan(message, max_batch=0)
    message["observations"] = []
    with pytest.raises(ProtocolError, match=r"plan\.observations: 0 observations"):
        protocol.decode_plan(message)
    with pytest.raises(ProtocolError, match=r"plan\.id: missing"):
        protocol.decode_plan({"type": "plan", "observations": []})


def test_hello_config_values_must_be_strings() -> None:
    with pytest.raises(ProtocolError, match=r"hello\.config\.num_poses: expected str, got int"):
        protocol.decode_client_hello({"type": "hello", "protocol": 1, "client": "c",
                                      "config": {"num_poses": 8}})
    with pytest.raises(ProtocolError, match=r"hello\.config: missing"):
        protocol.decode_client_hello({"type": "hello", "protocol": 1, "client": "c"})


def test_reply_with_malformed_result_fails_only_that_result() -> None:
    message = {"type": "reply", "id": 1, "results": [
        {"poses": [[1, 0, 0]], "interval_s": 0.5},
        {"poses": [[1, 0]], "interval_s": 0.5},
        {"poses": [[1, 0, 0]], "interval_s": 0},
        {"poses": [[1, 0, 0]] * 81, "interval_s": 0.5}]}
    ok, short, zero, long = protocol.decode_reply(message).results
    assert isinstance(ok, Trajectory)
    assert short.message == "reply.results[1].poses[0]: expected 3 numbers, got 2"
    assert zero.message == "reply.results[2].interval_s: 0.0 is not > 0"
    assert long.message == "reply.results[3].poses: 81 poses, expected 1..80"
