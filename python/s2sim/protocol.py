"""The wire format of s2sim's remote-policy protocol, version 1 (docs/protocol.md).

Framing is a 4-byte big-endian length and one msgpack map. Every decoder validates what it reads
and raises ``ProtocolError`` whose message names the message and the field, in the same style as
s2sim's C++ side (``plan.observations[0].cameras[1].rgb: ...``), so a mismatch between the two is
found from the message alone.

Binary arrays travel as msgpack ``bin``. Decoded arrays are ``np.frombuffer`` views of the bytes
msgpack produced (read-only; no second copy of a 6 MB image); encoders hand numpy buffers to
msgpack as memoryviews, so a C-contiguous array of the right dtype is not copied either.

Both directions are here: the server side (``decode_client_hello``, ``decode_plan``,
``encode_server_hello``, ``encode_reply``, ...) and the client side (``encode_plan``,
``decode_reply``, ...), which the tests and hand-written clients use.
"""

from __future__ import annotations

import math
import re
import struct
from dataclasses import dataclass, field
from typing import Any, BinaryIO, Mapping, Optional, Sequence, Union

import msgpack
import numpy as np

from s2sim.agent import (
    ALL_FRAMES,
    CAMERA_NAMES,
    NUM_HISTORY_FRAMES,
    PRIVILEGED_INPUTS,
    TARGET_NAMES,
    AgentInput,
    Camera,
    Cameras,
    Checkpoint,
    EgoStatus,
    Lidar,
    ObjectBox,
    PrivilegedMap,
    SensorConfig,
    Trajectory,
    TrajectorySampling,
)

PROTOCOL_VERSION: int = 1
HEADER_BYTES: int = 4
#: What the Python server accepts by default (eight 1920x1080 cameras at four frames: 200 MB).
DEFAULT_MAX_REQUEST_BYTES: int = 1 << 30
#: What s2sim accepts from a server.
MAX_REPLY_BYTES: int = 64 << 20
MAX_POSES: int = 80
MAX_BATCH: int = 1024
NUM_AGENT_BOXES: int = 30
BEV_SHAPE: tuple[int, int] = (128, 256)
TRANSFUSER_CAMERA_SHAPE: tuple[int, int, int] = (256, 1024, 3)
LIDAR_HISTOGRAM_SHAPE: tuple[int, int] = (256, 256)

_HEADER = struct.Struct(">I")
_SHA256 = re.compile(r"[0-9a-f]{64}")


class ProtocolError(ValueError):
    """A frame or message that breaks the protocol; the message names the field."""


# --------------------------------------------------------------------------------------------
# Framing


def pack_message(message: Mapping[str, Any]) -> bytes:
    """One message as msgpack (str keys, bin for buffers), without the length header."""
    return msgpack.packb(message, use_bin_type=True)


def frame_payload(payload: bytes, max_bytes: Optional[int] = None) -> bytes:
    """Prefixes ``payload`` with its 4-byte big-endian length."""
    if not payload:
        raise ProtocolError("frame: empty payload")
    if len(payload) > 0xFFFFFFFF or (max_bytes is not None and len(payload) > max_bytes):
        raise ProtocolError(f"frame: {len(payload)} bytes exceed the limit")
    return _HEADER.pack(len(payload)) + payload


def encode_frame(message: Mapping[str, Any]) -> bytes:
    """A whole frame (header + msgpack map) for ``message``."""
    return frame_payload(pack_message(message))


def unpack_message(payload: Union[bytes, bytearray, memoryview]) -> dict[str, Any]:
    """Decodes one frame's payload: exactly one msgpack map with str keys, nothing after it."""
    if len(payload) == 0:
        raise ProtocolError("frame: empty payload")
    try:
        message = msgpack.unpackb(payload, raw=False, use_list=True, strict_map_key=False)
    except msgpack.ExtraData:
        raise ProtocolError("frame: trailing bytes after the msgpack map") from None
    except UnicodeDecodeError:
        raise ProtocolError("frame: a msgpack str is not valid UTF-8") from None
    except Exception as error:  # msgpack raises ValueError, FormatError, StackError, ...
        raise ProtocolError(f"frame: not valid msgpack ({error})") from None
    if not isinstance(message, dict):
        raise ProtocolError(f"frame: not a msgpack map (got {_kind(message)})")
    for key in message:
        if not isinstance(key, str):
            raise ProtocolError(f"frame: map key {key!r} is not a str")
    return message


def parse_frames(data: Union[bytes, bytearray, memoryview], max_bytes: int = DEFAULT_MAX_REQUEST_BYTES
                 ) -> list[dict[str, Any]]:
    """Splits a byte string of whole frames into messages (for tests and tools)."""
    view = memoryview(data)
    messages: list[dict[str, Any]] = []
    offset = 0
    while offset < len(view):
        if len(view) - offset < HEADER_BYTES:
            raise ProtocolError(
                f"frame: truncated header ({len(view) - offset} of {HEADER_BYTES} bytes)")
        (length,) = _HEADER.unpack_from(view, offset)
        _check_length(length, max_bytes)
        start = offset + HEADER_BYTES
        if len(view) - start < length:
            raise ProtocolError(f"frame: truncated ({len(view) - start} of {length} bytes)")
        messages.append(unpack_message(view[start:start + length]))
        offset = start + length
    return messages


def _check_length(length: int, max_bytes: int) -> None:
    if length == 0:
        raise ProtocolError("frame: length 0 (a frame holds at least one byte)")
    if length > max_bytes:
        raise ProtocolError(f"frame: length {length} exceeds the limit of {max_bytes} bytes")


def _read_into(stream: Any, view: memoryview) -> int:
    """Reads some bytes into ``view`` from a socket (recv_into) or a binary file (readinto)."""
    if hasattr(stream, "recv_into"):
        return int(stream.recv_into(view))
    count = stream.readinto(view)
    return int(count or 0)


def _read_exact(stream: Any, size: int, what: str, eof_ok: bool) -> Optional[bytearray]:
    buffer = bytearray(size)
    view = memoryview(buffer)
    got = 0
    while got < size:
        count = _read_into(stream, view[got:])
        if count == 0:
            if got == 0 and eof_ok:
                return None
            raise ProtocolError(f"frame: truncated {what} ({got} of {size} bytes)")
        got += count
    return buffer


def read_frame(stream: Union[BinaryIO, Any], max_bytes: int = DEFAULT_MAX_REQUEST_BYTES
               ) -> Optional[bytearray]:
    """Reads one frame's payload; None when the peer closed cleanly between frames.

    The length is checked before the payload is read, so an oversized length costs nothing.
    """
    header = _read_exact(stream, HEADER_BYTES, "header", eof_ok=True)
    if header is None:
        return None
    (length,) = _HEADER.unpack(header)
    _check_length(length, max_bytes)
    return _read_exact(stream, length, "payload", eof_ok=False)


def read_message(stream: Union[BinaryIO, Any], max_bytes: int = DEFAULT_MAX_REQUEST_BYTES
                 ) -> Optional[dict[str, Any]]:
    """Reads and decodes one message; None at a clean end of stream."""
    payload = read_frame(stream, max_bytes)
    return None if payload is None else unpack_message(payload)


def write_message(sock: Any, message: Mapping[str, Any]) -> None:
    """Sends one message as a frame on a socket (sendall) or binary file (write)."""
    data = encode_frame(message)
    if hasattr(sock, "sendall"):
        sock.sendall(data)
    else:
        sock.write(data)
        sock.flush()


def message_type(message: Mapping[str, Any]) -> str:
    """The ``type`` of a decoded message."""
    return _str(message, "type", "message")


# --------------------------------------------------------------------------------------------
# Field readers: each names the field in its error.


def _kind(value: Any) -> str:
    if isinstance(value, bool):
        return "bool"
    if isinstance(value, int):
        return "int"
    if isinstance(value, float):
        return "float"
    if isinstance(value, str):
        return "str"
    if isinstance(value, (bytes, bytearray, memoryview)):
        return "bin"
    if isinstance(value, list):
        return "list"
    if isinstance(value, dict):
        return "map"
    if value is None:
        return "nil"
    return type(value).__name__


def _get(m: Mapping[str, Any], key: str, path: str) -> Any:
    if key not in m:
        raise ProtocolError(f"{path}.{key}: missing")
    return m[key]


def _as_str(value: Any, path: str) -> str:
    if not isinstance(value, str):
        raise ProtocolError(f"{path}: expected str, got {_kind(value)}")
    return value


def _as_int(value: Any, path: str, lo: Optional[int] = None, hi: Optional[int] = None) -> int:
    if isinstance(value, bool) or not isinstance(value, int):
        raise ProtocolError(f"{path}: expected int, got {_kind(value)}")
    if (lo is not None and value < lo) or (hi is not None and value > hi):
        raise ProtocolError(f"{path}: {value} is outside {lo}..{hi}")
    return value


def _as_float(value: Any, path: str) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise ProtocolError(f"{path}: expected a number, got {_kind(value)}")
    return float(value)


def _as_list(value: Any, path: str) -> list[Any]:
    if not isinstance(value, list):
        raise ProtocolError(f"{path}: expected list, got {_kind(value)}")
    return value


def _as_map(value: Any, path: str) -> dict[str, Any]:
    if not isinstance(value, dict):
        raise ProtocolError(f"{path}: expected map, got {_kind(value)}")
    for key in value:
        if not isinstance(key, str):
            raise ProtocolError(f"{path}: map key {key!r} is not a str")
    return value


def _str(m: Mapping[str, Any], key: str, path: str) -> str:
    return _as_str(_get(m, key, path), f"{path}.{key}")


def _int(m: Mapping[str, Any], key: str, path: str, lo: Optional[int] = None,
         hi: Optional[int] = None) -> int:
    return _as_int(_get(m, key, path), f"{path}.{key}", lo, hi)


def _float(m: Mapping[str, Any], key: str, path: str) -> float:
    return _as_float(_get(m, key, path), f"{path}.{key}")


def _numbers(value: Any, count: int, path: str) -> list[float]:
    items = _as_list(value, path)
    if len(items) != count:
        raise ProtocolError(f"{path}: expected {count} numbers, got {len(items)}")
    return [_as_float(item, f"{path}[{i}]") for i, item in enumerate(items)]


def _bin(value: Any, path: str, dtype: str, shape: tuple[int, ...]) -> np.ndarray:
    """A msgpack bin as a read-only numpy view of ``shape`` (no copy)."""
    if not isinstance(value, (bytes, bytearray, memoryview)):
        raise ProtocolError(f"{path}: expected bin, got {_kind(value)}")
    dt = np.dtype(dtype)
    expected = int(np.prod(shape, dtype=np.int64)) * dt.itemsize
    if len(value) != expected:
        raise ProtocolError(
            f"{path}: {len(value)} bytes, expected {expected} for {dt.name} {tuple(shape)}")
    return np.frombuffer(value, dtype=dt).reshape(shape)


def _bin_rows(value: Any, path: str, dtype: str, columns: int) -> np.ndarray:
    """A bin of (N, columns) whose N follows from its length."""
    if not isinstance(value, (bytes, bytearray, memoryview)):
        raise ProtocolError(f"{path}: expected bin, got {_kind(value)}")
    row = np.dtype(dtype).itemsize * columns
    if len(value) % row != 0:
        raise ProtocolError(f"{path}: {len(value)} bytes is not a whole number of {row}-byte rows")
    shape = (len(value) // row, columns) if columns > 1 else (len(value) // row,)
    return _bin(value, path, dtype, shape)


def _to_bin(array: Any, path: str, dtype: str, shape: Optional[tuple[int, ...]] = None
            ) -> memoryview:
    """A numpy array as a msgpack bin: little-endian ``dtype``, C order, copied only if needed."""
    data = np.ascontiguousarray(np.asarray(array), dtype=np.dtype(dtype))
    if shape is not None and data.shape != tuple(shape):
        raise ProtocolError(f"{path}: shape {data.shape}, expected {tuple(shape)}")
    return memoryview(data.reshape(-1).view(np.uint8))


def _floats_of(array: Any, count: int, path: str) -> list[float]:
    values = np.asarray(array, dtype=np.float64).reshape(-1)
    if values.size != count:
        raise ProtocolError(f"{path}: {values.size} values, expected {count}")
    return [float(v) for v in values]


# --------------------------------------------------------------------------------------------
# hello


@dataclass
class ClientHello:
    """The client's hello: its protocol version and the run's ``--policy-config``."""

    protocol: int = PROTOCOL_VERSION
    client: str = ""
    config: dict[str, str] = field(default_factory=dict)


@dataclass
class ServerHello:
    """The server's hello: what the policy is and what it needs."""

    policy: str
    sensors: SensorConfig = field(default_factory=SensorConfig)
    inputs: list[str] = field(default_factory=list)
    max_batch: int = 1
    sampling: TrajectorySampling = field(default_factory=TrajectorySampling)
    checkpoint: Optional[Checkpoint] = None
    protocol: int = PROTOCOL_VERSION


def encode_client_hello(hello: ClientHello) -> dict[str, Any]:
    """The client's hello as a message map."""
    return {"type": "hello", "protocol": hello.protocol, "client": hello.client,
            "config": dict(hello.config)}


def peek_protocol(message: Mapping[str, Any]) -> Optional[int]:
    """The ``protocol`` of a hello if it is an int, read before the rest of the message.

    A newer client's hello may differ in other fields; the version is what the polite refusal
    must name.
    """
    value = message.get("protocol")
    return value if isinstance(value, int) and not isinstance(value, bool) else None


def version_mismatch_message(theirs: int) -> str:
    """The refusal for a peer speaking another version (names both versions)."""
    return (f"protocol version {theirs} is not supported: this server speaks protocol version "
            f"{PROTOCOL_VERSION}")


def decode_client_hello(message: Mapping[str, Any]) -> ClientHello:
    """Validates a client hello (any version number; the caller compares it)."""
    path = "hello"
    if _str(message, "type", path) != "hello":
        raise ProtocolError(f"hello.type: expected \"hello\", got {message['type']!r}")
    protocol = _int(message, "protocol", path)
    client = _str(message, "client", path)
    config_map = _as_map(_get(message, "config", path), "hello.config")
    config = {key: _as_str(value, f"hello.config.{key}") for key, value in config_map.items()}
    return ClientHello(protocol=protocol, client=client, config=config)


def _encode_sensors(sensors: SensorConfig) -> dict[str, Any]:
    try:
        cameras = {name: sensors.camera_frames(name) for name in CAMERA_NAMES}
        lidar = sensors.lidar_frames()
    except ValueError as error:
        raise ProtocolError(f"hello.sensors: {error}") from None
    targets = list(sensors.targets)
    for target in targets:
        if target not in TARGET_NAMES:
            raise ProtocolError(
                f"hello.sensors.targets: unknown target {target!r} (known: {', '.join(TARGET_NAMES)})")
    if len(set(targets)) != len(targets):
        raise ProtocolError("hello.sensors.targets: a target is listed twice")
    out: dict[str, Any] = {}
    present = {name: frames for name, frames in cameras.items() if frames}
    if present:
        out["cameras"] = present
    if lidar:
        out["lidar"] = lidar
    if targets:
        out["targets"] = targets
    return out


def _frames_list(value: Any, path: str) -> list[int]:
    frames = [_as_int(f, f"{path}[{i}]", 0, NUM_HISTORY_FRAMES - 1)
              for i, f in enumerate(_as_list(value, path))]
    return sorted(set(frames))


def _decode_sensors(value: Any) -> SensorConfig:
    path = "hello.sensors"
    sensors = _as_map(value, path)
    config = SensorConfig()
    if "cameras" in sensors:
        cameras = _as_map(sensors["cameras"], f"{path}.cameras")
        for name, frames in cameras.items():
            if name not in CAMERA_NAMES:
                raise ProtocolError(f"{path}.cameras.{name}: unknown camera")
            setattr(config, name, _frames_list(frames, f"{path}.cameras.{name}"))
    if "lidar" in sensors:
        config.lidar_pc = _frames_list(sensors["lidar"], f"{path}.lidar")
    if "targets" in sensors:
        targets = [_as_str(t, f"{path}.targets[{i}]")
                   for i, t in enumerate(_as_list(sensors["targets"], f"{path}.targets"))]
        for i, target in enumerate(targets):
            if target not in TARGET_NAMES:
                raise ProtocolError(f"{path}.targets[{i}]: unknown target {target!r}")
        config.targets = targets
    return config


def encode_server_hello(hello: ServerHello) -> dict[str, Any]:
    """The server's hello; raises ProtocolError for what s2sim would refuse."""
    if not isinstance(hello.policy, str) or not hello.policy:
        raise ProtocolError("hello.policy: the policy's name must be a non-empty str")
    for name in hello.inputs:
        if name not in PRIVILEGED_INPUTS:
            raise ProtocolError(
                f"hello.inputs: unknown input {name!r} (known: {', '.join(PRIVILEGED_INPUTS)})")
    if isinstance(hello.max_batch, bool) or not isinstance(hello.max_batch, int) \
            or not 1 <= hello.max_batch <= MAX_BATCH:
        raise ProtocolError(f"hello.max_batch: {hello.max_batch!r} is not an int in 1..{MAX_BATCH}")
    num_poses = hello.sampling.num_poses
    if isinstance(num_poses, bool) or not isinstance(num_poses, int) or not 1 <= num_poses <= MAX_POSES:
        raise ProtocolError(f"hello.sampling.num_poses: {num_poses!r} is not an int in 1..{MAX_POSES}")
    interval = float(hello.sampling.interval_length)
    if not math.isfinite(interval) or interval <= 0:
        raise ProtocolError(f"hello.sampling.interval_s: {interval!r} is not > 0")
    message: dict[str, Any] = {
        "type": "hello",
        "protocol": hello.protocol,
        "policy": hello.policy,
        "sensors": _encode_sensors(hello.sensors),
        "inputs": list(dict.fromkeys(hello.inputs)),
        "max_batch": hello.max_batch,
        "sampling": {"num_poses": num_poses, "interval_s": interval},
    }
    if hello.checkpoint is not None:
        if not _SHA256.fullmatch(hello.checkpoint.sha256 or ""):
            raise ProtocolError("hello.checkpoint.sha256: not 64 lowercase hex digits")
        message["checkpoint"] = {"path": str(hello.checkpoint.path),
                                 "sha256": hello.checkpoint.sha256}
    return message


def decode_server_hello(message: Mapping[str, Any]) -> ServerHello:
    """Validates a server hello (the client side). A server ``error`` raises ServerError."""
    _raise_if_error(message)
    path = "hello"
    if _str(message, "type", path) != "hello":
        raise ProtocolError(f"hello.type: expected \"hello\", got {message['type']!r}")
    protocol = _int(message, "protocol", path)
    if protocol != PROTOCOL_VERSION:
        raise ProtocolError(f"hello.protocol: the server speaks protocol version {protocol}, "
                            f"this client speaks version {PROTOCOL_VERSION}")
    policy = _str(message, "policy", path)
    sensors = _decode_sensors(_get(message, "sensors", path))
    inputs = [_as_str(v, f"hello.inputs[{i}]")
              for i, v in enumerate(_as_list(_get(message, "inputs", path), "hello.inputs"))]
    for i, name in enumerate(inputs):
        if name not in PRIVILEGED_INPUTS:
            raise ProtocolError(f"hello.inputs[{i}]: unknown input {name!r}")
    max_batch = _int(message, "max_batch", path, 1, MAX_BATCH)
    sampling_map = _as_map(_get(message, "sampling", path), "hello.sampling")
    num_poses = _int(sampling_map, "num_poses", "hello.sampling", 1, MAX_POSES)
    interval = _float(sampling_map, "interval_s", "hello.sampling")
    if not math.isfinite(interval) or interval <= 0:
        raise ProtocolError(f"hello.sampling.interval_s: {interval} is not > 0")
    checkpoint = None
    if "checkpoint" in message:
        ck = _as_map(message["checkpoint"], "hello.checkpoint")
        sha = _str(ck, "sha256", "hello.checkpoint")
        if not _SHA256.fullmatch(sha):
            raise ProtocolError("hello.checkpoint.sha256: not 64 lowercase hex digits")
        checkpoint = Checkpoint(path=_str(ck, "path", "hello.checkpoint"), sha256=sha)
    return ServerHello(policy=policy, sensors=sensors, inputs=inputs, max_batch=max_batch,
                       sampling=TrajectorySampling(num_poses=num_poses, interval_length=interval),
                       checkpoint=checkpoint, protocol=protocol)


# --------------------------------------------------------------------------------------------
# plan


@dataclass
class PlanRequest:
    """A decoded ``plan``: the request id and one AgentInput per observation."""

    id: int
    observations: list[AgentInput]


def _decode_ego_history(obs: Mapping[str, Any], path: str, command: np.ndarray) -> list[EgoStatus]:
    items = _as_list(_get(obs, "ego_history", path), f"{path}.ego_history")
    if len(items) != NUM_HISTORY_FRAMES:
        raise ProtocolError(
            f"{path}.ego_history: expected {NUM_HISTORY_FRAMES} frames, got {len(items)}")
    statuses: list[EgoStatus] = []
    for i, item in enumerate(items):
        p = f"{path}.ego_history[{i}]"
        frame = _as_map(item, p)
        statuses.append(EgoStatus(
            ego_pose=np.array(_numbers(_get(frame, "pose", p), 3, f"{p}.pose"), dtype=np.float32),
            ego_velocity=np.array(_numbers(_get(frame, "velocity", p), 2, f"{p}.velocity"),
                                  dtype=np.float32),
            ego_acceleration=np.array(_numbers(_get(frame, "acceleration", p), 2,
                                               f"{p}.acceleration"), dtype=np.float32),
            driving_command=command.copy(),
        ))
    return statuses


def _decode_cameras(obs: Mapping[str, Any], path: str) -> list[Cameras]:
    per_frame = [Cameras() for _ in ALL_FRAMES]
    seen: set[tuple[str, int]] = set()
    for i, item in enumerate(_as_list(obs.get("cameras", []), f"{path}.cameras")):
        p = f"{path}.cameras[{i}]"
        cam = _as_map(item, p)
        name = _str(cam, "name", p)
        if name not in CAMERA_NAMES:
            raise ProtocolError(f"{p}.name: unknown camera {name!r}")
        frame = _int(cam, "frame", p, 0, NUM_HISTORY_FRAMES - 1)
        if (name, frame) in seen:
            raise ProtocolError(f"{p}: {name} at frame {frame} sent twice")
        seen.add((name, frame))
        width = _int(cam, "width", p, 1)
        height = _int(cam, "height", p, 1)
        rgb = _bin(_get(cam, "rgb", p), f"{p}.rgb", "u1", (height, width, 3))
        intrinsics = np.array(_numbers(_get(cam, "intrinsics", p), 9, f"{p}.intrinsics"),
                              dtype=np.float64).reshape(3, 3)
        distortion = np.array(_numbers(_get(cam, "distortion", p), 5, f"{p}.distortion"),
                              dtype=np.float64)
        to_ego = np.array(_numbers(_get(cam, "camera_to_ego", p), 16, f"{p}.camera_to_ego"),
                          dtype=np.float64).reshape(4, 4)
        setattr(per_frame[frame], name, Camera(
            image=rgb,
            sensor2lidar_rotation=to_ego[:3, :3].copy(),
            sensor2lidar_translation=to_ego[:3, 3].copy(),
            intrinsics=intrinsics,
            distortion=distortion,
        ))
    return per_frame


def _decode_lidars(obs: Mapping[str, Any], path: str) -> list[Lidar]:
    lidars = [Lidar() for _ in ALL_FRAMES]
    for i, item in enumerate(_as_list(obs.get("lidars", []), f"{path}.lidars")):
        p = f"{path}.lidars[{i}]"
        cloud = _as_map(item, p)
        frame = _int(cloud, "frame", p, 0, NUM_HISTORY_FRAMES - 1)
        if lidars[frame].lidar_pc is not None:
            raise ProtocolError(f"{p}: frame {frame} sent twice")
        num_points = _int(cloud, "num_points", p, 0)
        lidars[frame] = Lidar(lidar_pc=_bin(_get(cloud, "points", p), f"{p}.points", "<f4",
                                            (6, num_points)))
    return lidars


# The learning targets' wire dtypes and shapes (docs/protocol.md, observation `targets`).
TARGET_SPECS: dict[str, tuple[str, tuple[int, ...]]] = {
    "bev_semantic": ("u1", BEV_SHAPE),
    "agent_states": ("<f4", (NUM_AGENT_BOXES, 5)),
    "agent_labels": ("u1", (NUM_AGENT_BOXES,)),
    "transfuser_camera": ("u1", TRANSFUSER_CAMERA_SHAPE),
    "lidar_histogram": ("<f4", LIDAR_HISTOGRAM_SHAPE),
}

def _decode_targets(obs: Mapping[str, Any], path: str) -> dict[str, np.ndarray]:
    p = f"{path}.targets"
    raw = _as_map(obs.get("targets", {}), p)
    targets: dict[str, np.ndarray] = {}
    for key, (dtype, shape) in TARGET_SPECS.items():
        if key in raw:
            targets[key] = _bin(raw[key], f"{p}.{key}", dtype, shape)
    if "num_agents" in raw:
        targets["num_agents"] = np.array(_as_int(raw["num_agents"], f"{p}.num_agents", 0,
                                                 NUM_AGENT_BOXES), dtype=np.int64)
    return targets


def _decode_objects(value: Any, path: str) -> list[ObjectBox]:
    objects: list[ObjectBox] = []
    for i, item in enumerate(_as_list(value, path)):
        p = f"{path}[{i}]"
        box = _as_map(item, p)
        objects.append(ObjectBox(
            token=_str(box, "token", p), type=_int(box, "type", p),
            x=_float(box, "x", p), y=_float(box, "y", p), heading=_float(box, "heading", p),
            length=_float(box, "length", p), width=_float(box, "width", p),
            vx=_float(box, "vx", p), vy=_float(box, "vy", p)))
    return objects


def _decode_map(value: Any, path: str) -> PrivilegedMap:
    m = _as_map(value, path)
    centerline = _bin_rows(_get(m, "centerline_xy", path), f"{path}.centerline_xy", "<f8", 2)
    limits = _bin(_get(m, "centerline_speed_limit_mps", path),
                  f"{path}.centerline_speed_limit_mps", "<f8", (centerline.shape[0],))
    stops = _bin_rows(_get(m, "red_light_stop_xy", path), f"{path}.red_light_stop_xy", "<f8", 2)
    return PrivilegedMap(centerline_xy=centerline, centerline_speed_limit_mps=limits,
                         red_light_stop_xy=stops)


def decode_observation(obs_value: Any, path: str = "plan.observations[0]") -> AgentInput:
    """One observation map as NAVSIM's AgentInput (plus s2sim's extras).

    ``cameras``, ``lidars`` and ``targets`` may be absent (nothing was asked for); ``objects``
    and ``map`` are None unless present.
    """
    obs = _as_map(obs_value, path)
    token = _str(obs, "token", path)
    timestamp_us = _int(obs, "timestamp_us", path)
    command = np.array(_numbers(_get(obs, "driving_command", path), 4,
                                f"{path}.driving_command"), dtype=np.float32)
    agent_input = AgentInput(
        ego_statuses=_decode_ego_history(obs, path, command),
        cameras=_decode_cameras(obs, path),
        lidars=_decode_lidars(obs, path),
        token=token,
        timestamp_us=timestamp_us,
        targets=_decode_targets(obs, path),
    )
    if "objects" in obs:
        agent_input.objects = _decode_objects(obs["objects"], f"{path}.objects")
    if "map" in obs:
        agent_input.map = _decode_map(obs["map"], f"{path}.map")
    return agent_input


def decode_plan(message: Mapping[str, Any], max_batch: int = MAX_BATCH) -> PlanRequest:
    """Validates a ``plan`` request; more than ``max_batch`` observations is an error."""
    path = "plan"
    if _str(message, "type", path) != "plan":
        raise ProtocolError(f"plan.type: expected \"plan\", got {message['type']!r}")
    request_id = _int(message, "id", path, 0)
    items = _as_list(_get(message, "observations", path), "plan.observations")
    if not 1 <= len(items) <= max_batch:
        raise ProtocolError(
            f"plan.observations: {len(items)} observations, expected 1..{max_batch}")
    return PlanRequest(id=request_id, observations=[
        decode_observation(item, f"plan.observations[{i}]") for i, item in enumerate(items)])


def _encode_camera(camera: Camera, name: str, frame: int, path: str) -> dict[str, Any]:
    image = np.asarray(camera.image)
    if image.ndim != 3 or image.shape[2] != 3:
        raise ProtocolError(f"{path}.rgb: shape {image.shape}, expected (H, W, 3)")
    to_ego = np.eye(4)
    if camera.sensor2lidar_rotation is not None:
        to_ego[:3, :3] = np.asarray(camera.sensor2lidar_rotation, dtype=np.float64).reshape(3, 3)
    if camera.sensor2lidar_translation is not None:
        to_ego[:3, 3] = np.asarray(camera.sensor2lidar_translation, dtype=np.float64).reshape(3)
    intrinsics = camera.intrinsics if camera.intrinsics is not None else np.zeros(9)
    distortion = camera.distortion if camera.distortion is not None else np.zeros(5)
    return {
        "name": name, "frame": frame, "width": int(image.shape[1]), "height": int(image.shape[0]),
        "rgb": _to_bin(image, f"{path}.rgb", "u1"),
        "intrinsics": _floats_of(intrinsics, 9, f"{path}.intrinsics"),
        "distortion": _floats_of(distortion, 5, f"{path}.distortion"),
        "camera_to_ego": _floats_of(to_ego, 16, f"{path}.camera_to_ego"),
    }


def encode_observation(agent_input: AgentInput, path: str = "plan.observations[0]"
                       ) -> dict[str, Any]:
    """An AgentInput as an observation map (the client side; what s2sim sends)."""
    if len(agent_input.ego_statuses) != NUM_HISTORY_FRAMES:
        raise ProtocolError(f"{path}.ego_history: expected {NUM_HISTORY_FRAMES} frames")
    obs: dict[str, Any] = {
        "token": agent_input.token,
        "timestamp_us": int(agent_input.timestamp_us),
        "ego_history": [
            {"pose": _floats_of(s.ego_pose, 3, f"{path}.ego_history[{i}].pose"),
             "velocity": _floats_of(s.ego_velocity, 2, f"{path}.ego_history[{i}].velocity"),
             "acceleration": _floats_of(s.ego_acceleration, 2,
                                        f"{path}.ego_history[{i}].acceleration")}
            for i, s in enumerate(agent_input.ego_statuses)],
        "driving_command": _floats_of(agent_input.ego_statuses[-1].driving_command, 4,
                                      f"{path}.driving_command"),
    }
    cameras: list[dict[str, Any]] = []
    for frame, frame_cameras in enumerate(agent_input.cameras):
        for name in CAMERA_NAMES:
            camera = getattr(frame_cameras, name)
            if camera.image is not None:
                cameras.append(_encode_camera(camera, name, frame,
                                              f"{path}.cameras[{len(cameras)}]"))
    obs["cameras"] = cameras
    lidars: list[dict[str, Any]] = []
    for frame, lidar in enumerate(agent_input.lidars):
        if lidar.lidar_pc is not None:
            points = np.asarray(lidar.lidar_pc)
            if points.ndim != 2 or points.shape[0] != 6:
                raise ProtocolError(f"{path}.lidars[{len(lidars)}].points: shape {points.shape}, "
                                    f"expected (6, N)")
            lidars.append({"frame": frame, "num_points": int(points.shape[1]),
                           "points": _to_bin(points, f"{path}.lidars[{len(lidars)}].points", "<f4")})
    obs["lidars"] = lidars
    targets: dict[str, Any] = {}
    for key, (dtype, shape) in TARGET_SPECS.items():
        if key in agent_input.targets:
            targets[key] = _to_bin(agent_input.targets[key], f"{path}.targets.{key}", dtype, shape)
    if "num_agents" in agent_input.targets:
        targets["num_agents"] = int(agent_input.targets["num_agents"])
    obs["targets"] = targets
    if agent_input.objects is not None:
        obs["objects"] = [
            {"token": o.token, "type": int(o.type), "x": float(o.x), "y": float(o.y),
             "heading": float(o.heading), "length": float(o.length), "width": float(o.width),
             "vx": float(o.vx), "vy": float(o.vy)} for o in agent_input.objects]
    if agent_input.map is not None:
        m = agent_input.map
        centerline = np.asarray(m.centerline_xy, dtype=np.float64)
        obs["map"] = {
            "centerline_xy": _to_bin(centerline, f"{path}.map.centerline_xy", "<f8",
                                     (centerline.shape[0], 2)),
            "centerline_speed_limit_mps": _to_bin(m.centerline_speed_limit_mps,
                                                  f"{path}.map.centerline_speed_limit_mps", "<f8",
                                                  (centerline.shape[0],)),
            "red_light_stop_xy": _to_bin(m.red_light_stop_xy, f"{path}.map.red_light_stop_xy",
                                         "<f8", (np.asarray(m.red_light_stop_xy).shape[0], 2)),
        }
    return obs


def encode_plan(request_id: int, observations: Sequence[AgentInput]) -> dict[str, Any]:
    """A ``plan`` request (the client side)."""
    return {"type": "plan", "id": int(request_id), "observations": [
        encode_observation(obs, f"plan.observations[{i}]") for i, obs in enumerate(observations)]}


# --------------------------------------------------------------------------------------------
# reply


@dataclass
class ObservationError:
    """A result that is a failure for one observation (``{"error": why}``)."""

    message: str


PlanResult = Union[Trajectory, ObservationError]


@dataclass
class Reply:
    """A decoded ``reply``: one result per observation, in order."""

    id: int
    results: list[PlanResult]


def encode_result(trajectory: Trajectory) -> dict[str, Any]:
    """A Trajectory as a result map; raises ProtocolError naming what is wrong with it.

    Poses go out as Python floats: a float32 array's values widen exactly to float64, so what
    s2sim scores is what the policy computed.
    """
    if not isinstance(trajectory, Trajectory):
        raise ProtocolError(f"result: expected a Trajectory, got {type(trajectory).__name__}")
    try:
        poses = np.asarray(trajectory.poses)
    except Exception as error:  # noqa: BLE001 - anything that is not array-like
        raise ProtocolError(f"poses: not an array ({error})") from None
    if poses.dtype.kind not in "fiu":
        raise ProtocolError(f"poses: dtype {poses.dtype} is not numeric")
    if poses.ndim != 2 or poses.shape[1] != 3 or not 1 <= poses.shape[0] <= MAX_POSES:
        raise ProtocolError(f"poses: shape {poses.shape}, expected (n, 3) with n in 1..{MAX_POSES}")
    num_poses = trajectory.trajectory_sampling.num_poses
    if poses.shape[0] != num_poses:
        raise ProtocolError(
            f"poses: {poses.shape[0]} poses, but trajectory_sampling.num_poses is {num_poses}")
    wide = poses.astype(np.float64)
    if not np.all(np.isfinite(wide)):
        bad = int(np.argwhere(~np.isfinite(wide))[0][0])
        raise ProtocolError(f"poses[{bad}]: not finite ({wide[bad].tolist()})")
    interval = float(trajectory.trajectory_sampling.interval_length)
    if not math.isfinite(interval) or interval <= 0:
        raise ProtocolError(f"interval_s: {interval} is not > 0")
    result: dict[str, Any] = {"poses": wide.tolist(), "interval_s": interval}
    if trajectory.aux:
        aux: dict[str, Any] = {}
        if "bev_semantic" in trajectory.aux:
            bev = np.asarray(trajectory.aux["bev_semantic"])
            if bev.shape != BEV_SHAPE:
                raise ProtocolError(f"aux.bev_semantic: shape {bev.shape}, expected {BEV_SHAPE}")
            aux["bev_semantic"] = _to_bin(bev, "aux.bev_semantic", "u1")
        if "boxes" in trajectory.aux:
            boxes = np.asarray(trajectory.aux["boxes"], dtype=np.float64)
            if boxes.size == 0:
                boxes = boxes.reshape(0, 5)
            if boxes.ndim != 2 or boxes.shape[1] != 5:
                raise ProtocolError(f"aux.boxes: shape {boxes.shape}, expected (K, 5)")
            if not np.all(np.isfinite(boxes)):
                raise ProtocolError("aux.boxes: not finite")
            aux["boxes"] = boxes.tolist()
        if aux:
            result["aux"] = aux
    return result


def encode_reply(request_id: int, results: Sequence[Mapping[str, Any]]) -> dict[str, Any]:
    """A ``reply`` from already encoded results (``encode_result`` maps or ``{"error": ...}``)."""
    return {"type": "reply", "id": int(request_id), "results": list(results)}


def _decode_result(value: Any, path: str) -> PlanResult:
    """One result; a malformed one becomes that observation's error (as s2sim does)."""
    try:
        result = _as_map(value, path)
        if "error" in result:
            return ObservationError(_str(result, "error", path))
        items = _as_list(_get(result, "poses", path), f"{path}.poses")
        if not 1 <= len(items) <= MAX_POSES:
            raise ProtocolError(f"{path}.poses: {len(items)} poses, expected 1..{MAX_POSES}")
        poses = np.array([_numbers(p, 3, f"{path}.poses[{i}]") for i, p in enumerate(items)],
                         dtype=np.float64)
        if not np.all(np.isfinite(poses)):
            bad = int(np.argwhere(~np.isfinite(poses))[0][0])
            raise ProtocolError(f"{path}.poses[{bad}]: not finite")
        interval = _float(result, "interval_s", path)
        if not math.isfinite(interval) or interval <= 0:
            raise ProtocolError(f"{path}.interval_s: {interval} is not > 0")
        aux: dict[str, Any] = {}
        if "aux" in result:
            aux_map = _as_map(result["aux"], f"{path}.aux")
            if "bev_semantic" in aux_map:
                aux["bev_semantic"] = _bin(aux_map["bev_semantic"], f"{path}.aux.bev_semantic",
                                           "u1", BEV_SHAPE)
            if "boxes" in aux_map:
                boxes = _as_list(aux_map["boxes"], f"{path}.aux.boxes")
                aux["boxes"] = np.array(
                    [_numbers(b, 5, f"{path}.aux.boxes[{i}]") for i, b in enumerate(boxes)],
                    dtype=np.float64).reshape(-1, 5)
        return Trajectory(poses=poses, trajectory_sampling=TrajectorySampling(
            num_poses=len(items), interval_length=interval), aux=aux)
    except ProtocolError as error:
        return ObservationError(str(error))


def decode_reply(message: Mapping[str, Any], expected_id: Optional[int] = None,
                 expected_count: Optional[int] = None) -> Reply:
    """Validates a ``reply`` (the client side). A server ``error`` raises ServerError."""
    _raise_if_error(message)
    path = "reply"
    if _str(message, "type", path) != "reply":
        raise ProtocolError(f"reply.type: expected \"reply\", got {message['type']!r}")
    request_id = _int(message, "id", path, 0)
    if expected_id is not None and request_id != expected_id:
        raise ProtocolError(f"reply.id: {request_id}, expected {expected_id}")
    items = _as_list(_get(message, "results", path), "reply.results")
    if expected_count is not None and len(items) != expected_count:
        raise ProtocolError(f"reply.results: {len(items)} results for {expected_count} observations")
    return Reply(id=request_id, results=[_decode_result(item, f"reply.results[{i}]")
                                         for i, item in enumerate(items)])


# --------------------------------------------------------------------------------------------
# error, shutdown, bye


@dataclass
class ErrorMessage:
    """A decoded ``error``: the message and, for a failed request, its id."""

    message: str
    id: Optional[int] = None


class ServerError(Exception):
    """The server answered ``error`` where the client expected something else."""

    def __init__(self, error: ErrorMessage) -> None:
        super().__init__(error.message)
        self.error = error


def encode_error(message: str, request_id: Optional[int] = None) -> dict[str, Any]:
    """An ``error``: with an id, that request failed; without one, the server closes."""
    out: dict[str, Any] = {"type": "error", "message": str(message)}
    if request_id is not None:
        out["id"] = int(request_id)
    return out


def decode_error(message: Mapping[str, Any]) -> ErrorMessage:
    """Validates an ``error`` message."""
    path = "error"
    if _str(message, "type", path) != "error":
        raise ProtocolError(f"error.type: expected \"error\", got {message['type']!r}")
    request_id = _int(message, "id", path, 0) if "id" in message else None
    return ErrorMessage(message=_str(message, "message", path), id=request_id)


def _raise_if_error(message: Mapping[str, Any]) -> None:
    if message.get("type") == "error":
        raise ServerError(decode_error(message))


def encode_shutdown() -> dict[str, Any]:
    """The client's last message."""
    return {"type": "shutdown"}


def encode_bye() -> dict[str, Any]:
    """The server's answer to ``shutdown``."""
    return {"type": "bye"}


def decode_bye(message: Mapping[str, Any]) -> None:
    """Checks that ``message`` is a ``bye``."""
    _raise_if_error(message)
    kind = _str(message, "type", "bye")
    if kind != "bye":
        raise ProtocolError(f"bye.type: expected \"bye\", got {kind!r}")
