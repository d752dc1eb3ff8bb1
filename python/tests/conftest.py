"""Shared builders for the tests: observations with every field, and a tiny protocol client."""

from __future__ import annotations

import socket
import threading
from typing import Any, Iterator, Optional

import numpy as np
import pytest

from s2sim import protocol
from s2sim.agent import (
    AgentInput,
    Camera,
    Cameras,
    EgoStatus,
    Lidar,
    ObjectBox,
    PrivilegedMap,
)
from s2sim.serve import PolicyServer


def make_input(vx: float = 3.0, vy: float = 0.5, token: str = "scene-a",
               with_sensors: bool = False, seed: int = 0) -> AgentInput:
    """An AgentInput; with_sensors adds a camera, a cloud, every target, objects and a map."""
    rng = np.random.default_rng(seed)
    statuses = [
        EgoStatus(ego_pose=np.array([-1.5 * (3 - i) * vx, 0.0, 0.01 * i], dtype=np.float32),
                  ego_velocity=np.array([vx, vy], dtype=np.float32),
                  ego_acceleration=np.array([0.25, -0.125], dtype=np.float32),
                  driving_command=np.array([0, 1, 0, 0], dtype=np.float32))
        for i in range(4)]
    statuses[-1].ego_pose[:] = 0.0
    agent_input = AgentInput(ego_statuses=statuses, cameras=[Cameras() for _ in range(4)],
                             lidars=[Lidar() for _ in range(4)], token=token,
                             timestamp_us=1_700_000_000_123_456)
    if with_sensors:
        rotation = np.array([[0, 0, 1], [-1, 0, 0], [0, -1, 0]], dtype=np.float64)
        agent_input.cameras[3].cam_f0 = Camera(
            image=rng.integers(0, 256, size=(1080, 1920, 3), dtype=np.uint8),
            sensor2lidar_rotation=rotation,
            sensor2lidar_translation=np.array([1.5, 0.0, 1.6]),
            intrinsics=np.array([[1000.0, 0, 960], [0, 1000.0, 540], [0, 0, 1]]),
            distortion=np.array([-0.1, 0.01, 0.0, 0.0, 0.001]))
        agent_input.cameras[1].cam_l0 = Camera(
            image=rng.integers(0, 256, size=(4, 6, 3), dtype=np.uint8),
            sensor2lidar_rotation=np.eye(3), sensor2lidar_translation=np.zeros(3),
            intrinsics=np.eye(3), distortion=np.zeros(5))
        agent_input.lidars[3] = Lidar(lidar_pc=rng.normal(size=(6, 5000)).astype(np.float32))
        agent_input.lidars[0] = Lidar(lidar_pc=np.zeros((6, 0), dtype=np.float32))
        agent_input.targets = {
            "bev_semantic": rng.integers(0, 7, size=(128, 256), dtype=np.uint8),
            "agent_states": rng.normal(size=(30, 5)).astype(np.float32),
            "agent_labels": (np.arange(30) < 4).astype(np.uint8),
            "num_agents": np.array(4),
            "transfuser_camera": rng.integers(0, 256, size=(256, 1024, 3), dtype=np.uint8),
            "lidar_histogram": rng.random(size=(256, 256)).astype(np.float32),
        }
        agent_input.objects = [
            ObjectBox(token="car-1", type=0, x=12.5, y=-3.25, heading=0.1, length=4.5,
                      width=1.9, vx=5.0, vy=0.0),
            ObjectBox(token="ped-7", type=1, x=8.0, y=4.0, heading=-1.5, length=0.5, width=0.5,
                      vx=0.0, vy=1.2)]
        agent_input.map = PrivilegedMap(
            centerline_xy=np.stack([np.linspace(0, 50, 11), np.zeros(11)], axis=1),
            centerline_speed_limit_mps=np.full(11, 13.89),
            red_light_stop_xy=np.array([[30.0, 0.5]]))
    return agent_input


class Client:
    """A minimal s2sim stand-in: one connection, one message at a time."""

    def __init__(self, address: str) -> None:
        kind, _, rest = address.partition(":")
        if kind == "unix":
            self.sock = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
            self.sock.connect(rest)
        else:
            host, _, port = rest.rpartition(":")
            self.sock = socket.create_connection((host.strip("[]"), int(port)))
        # Only a guard against a hung server: a model's forward pass on a loaded 2-core CI
        # machine can take tens of seconds.
        self.sock.settimeout(120)

    def send(self, message: dict[str, Any]) -> None:
        protocol.write_message(self.sock, message)

    def send_raw(self, data: bytes) -> None:
        self.sock.sendall(data)

    def receive(self) -> Optional[dict[str, Any]]:
        return protocol.read_message(self.sock, protocol.MAX_REPLY_BYTES)

    def request(self, message: dict[str, Any]) -> dict[str, Any]:
        self.send(message)
        answer = self.receive()
        assert answer is not None, "the server closed the connection"
        return answer

    def hello(self, config: Optional[dict[str, str]] = None, version: int = 1) -> dict[str, Any]:
        hello = protocol.encode_client_hello(
            protocol.ClientHello(protocol=version, client="pytest", config=config or {}))
        return self.request(hello)

    def closed(self) -> bool:
        """True when the server has closed its end."""
        try:
            return self.sock.recv(1) == b""
        except ConnectionResetError:
            return True

    def close(self) -> None:
        self.sock.close()


class RunningServer:
    """A PolicyServer serving in a background thread."""

    def __init__(self, server: PolicyServer) -> None:
        self.server = server
        self.address = server.address
        self.thread = threading.Thread(target=server.serve_forever, daemon=True)
        self.thread.start()

    def client(self) -> Client:
        return Client(self.address)

    def stop(self) -> None:
        self.server.close()
        self.thread.join(timeout=5)
        assert not self.thread.is_alive()


@pytest.fixture
def start_server(tmp_path: Any) -> Iterator[Any]:
    """start_server(agent_or_factory, **kwargs) -> RunningServer on a Unix socket in tmp_path."""
    running: list[RunningServer] = []

    def start(agent_or_factory: Any, address: Optional[str] = None, **kwargs: Any) -> RunningServer:
        server = PolicyServer(agent_or_factory,
                              address or f"unix:{tmp_path}/policy-{len(running)}.sock", **kwargs)
        running.append(RunningServer(server))
        return running[-1]

    yield start
    for r in running:
        r.stop()
