"""The server, driven over real sockets by a minimal client (conftest.Client)."""

from __future__ import annotations

import os
import struct
import subprocess
import sys
import time
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from conftest import Client, make_input
from s2sim import protocol
from s2sim.agent import (
    AbstractAgent,
    AgentInput,
    Checkpoint,
    SensorConfig,
    Trajectory,
    TrajectorySampling,
)
from s2sim.examples.constant_velocity import ConstantVelocityAgent
from s2sim.serve import PolicyServer, parse_address

PYTHON_DIR = Path(__file__).resolve().parents[1]
CV = "s2sim.examples.constant_velocity:ConstantVelocityAgent"


class ScriptedAgent(AbstractAgent):
    """Returns what the test tells it to, and records what it was given."""

    def __init__(self, **config: str) -> None:
        super().__init__(TrajectorySampling(num_poses=2, interval_length=0.5))
        self.config = config
        self.inputs: list[AgentInput] = []
        self.behaviour: Any = None  # callable(inputs) -> results
        self.initialized = 0

    def name(self) -> str:
        return "scripted"

    def initialize(self) -> None:
        self.initialized += 1

    def get_sensor_config(self) -> SensorConfig:
        return SensorConfig(cam_f0=[3], lidar_pc=[3], targets=["bev_semantic", "agents"])

    def privileged_inputs(self) -> list[str]:
        return ["privileged_objects"]

    def max_batch(self) -> int:
        return 4

    def checkpoint(self) -> Checkpoint:
        return Checkpoint(path="/weights/scripted.pt", sha256="0123456789abcdef" * 4)

    def compute_trajectory(self, agent_input: AgentInput) -> Trajectory:
        raise NotImplementedError

    def compute_trajectories(self, agent_inputs: list[AgentInput]) -> list[Any]:
        self.inputs.extend(agent_inputs)
        return self.behaviour(agent_inputs)


def good(x: float) -> Trajectory:
    return Trajectory(np.array([[x, 0, 0], [2 * x, 0, 0]], dtype=np.float32),
                      TrajectorySampling(2, 0.5))


def plan(request_id: int, *inputs: AgentInput) -> dict:
    return protocol.encode_plan(request_id, list(inputs))


def test_conversation_with_constant_velocity(start_server) -> None:
    server = start_server(ConstantVelocityAgent)
    client = server.client()
    hello = client.hello()
    assert hello == {"type": "hello", "protocol": 1, "policy": "constant_velocity",
                     "sensors": {}, "inputs": [], "max_batch": 32,
                     "sampling": {"num_poses": 8, "interval_s": 0.5}}
    # A batch of three: one result each, in order (speeds 5, 10 and 0 m/s).
    reply = client.request(plan(1, make_input(3, 4, "a"), make_input(6, -8, "b"),
                                make_input(0, 0, "c")))
    assert reply["type"] == "reply" and reply["id"] == 1
    assert [r["poses"][0][0] for r in reply["results"]] == [2.5, 5.0, 0.0]
    assert reply["results"][1]["poses"][7] == [40.0, 0.0, 0.0]
    assert all(r["interval_s"] == 0.5 for r in reply["results"])
    assert client.request(plan(2, make_input(1, 0)))["id"] == 2
    assert client.request(protocol.encode_shutdown()) == {"type": "bye"}
    assert client.closed()


def test_hello_config_reaches_the_factory(start_server) -> None:
    server = start_server(ConstantVelocityAgent)
    hello = server.client().hello({"num_poses": "3", "interval": "0.25"})
    assert hello["sampling"] == {"num_poses": 3, "interval_s": 0.25}


def test_hello_of_another_version_is_refused_politely(start_server) -> None:
    server = start_server(ConstantVelocityAgent)
    client = server.client()
    answer = client.hello(version=2)
    assert answer["type"] == "error" and "id" not in answer
    assert answer["message"] == ("protocol version 2 is not supported: this server speaks "
                                 "protocol version 1")
    assert client.closed()
    assert server.client().hello()["type"] == "hello"  # the server keeps serving


def test_unknown_config_key_is_an_error(start_server) -> None:
    server = start_server(ConstantVelocityAgent)
    client = server.client()
    answer = client.hello({"checkpoint": "/x.pt"})
    assert answer["type"] == "error" and "id" not in answer
    assert answer["message"].startswith("policy config: ")
    assert "checkpoint" in answer["message"]
    assert client.closed()
    bad_value = server.client().hello({"num_poses": "many"})
    assert bad_value["message"] == ("policy config: num_poses: expected an integer in 1..80, "
                                    "got 'many'")


def test_instance_takes_no_config_and_is_initialized_once(start_server) -> None:
    agent = ScriptedAgent()
    server = start_server(agent)
    answer = server.client().hello({"device": "cpu"})
    assert answer == {"type": "error", "message": "policy config: this server runs a fixed "
                      "policy instance and takes no config (got device)"}
    first, second = server.client(), None
    assert first.hello()["type"] == "hello"
    first.request(protocol.encode_shutdown())
    second = server.client()
    assert second.hello()["type"] == "hello"
    assert agent.initialized == 1


def test_sensor_agent_hello_and_inputs(start_server) -> None:
    agents: list[ScriptedAgent] = []

    def factory(**config: str) -> ScriptedAgent:
        agent = ScriptedAgent(**config)
        agent.behaviour = lambda inputs: [good(1.0) for _ in inputs]
        agents.append(agent)
        return agent

    server = start_server(factory)
    client = server.client()
    hello = client.hello({"seed": "7"})
    assert hello["sensors"] == {"cameras": {"cam_f0": [3]}, "lidar": [3],
                                "targets": ["bev_semantic", "agents"]}
    assert hello["inputs"] == ["privileged_objects"] and hello["max_batch"] == 4
    assert hello["checkpoint"] == {"path": "/weights/scripted.pt",
                                   "sha256": "0123456789abcdef" * 4}
    sent = make_input(with_sensors=True)
    reply = client.request(plan(1, sent))
    assert reply["results"] == [{"poses": [[1.0, 0.0, 0.0], [2.0, 0.0, 0.0]], "interval_s": 0.5}]
    (agent,) = agents
    assert agent.config == {"seed": "7"} and agent.initialized == 1
    (got,) = agent.inputs
    np.testing.assert_array_equal(got.cameras[3].cam_f0.image, sent.cameras[3].cam_f0.image)
    np.testing.assert_array_equal(got.lidars[3].lidar_pc, sent.lidars[3].lidar_pc)
    assert got.objects[0].token == "car-1" and got.objects[1].vy == 1.2
    # Too many observations: that request fails with its id, the connection stays usable.
    too_many = client.request(plan(2, *[make_input() for _ in range(5)]))
    assert too_many == {"type": "error", "id": 2,
                        "message": "plan: 5 observations, expected 1..4 (max_batch)"}
    empty = client.request({"type": "plan", "id": 3, "observations": []})
    assert empty["id"] == 3 and empty["message"].startswith("plan: 0 observations")
    assert client.request(plan(4, make_input()))["type"] == "reply"


def test_close_ends_an_idle_connection(start_server) -> None:
    server = start_server(ConstantVelocityAgent)
    client = server.client()
    client.hello()
    server.stop()  # must not hang on the open connection
    assert client.closed()


def test_unknown_keys_are_ignored(start_server) -> None:
    server = start_server(ConstantVelocityAgent)
    client = server.client()
    hello = protocol.encode_client_hello(protocol.ClientHello(client="newer"))
    hello["features"] = ["x"]
    assert client.request(hello)["type"] == "hello"
    request = plan(1, make_input(3, 4))
    request["priority"] = 1
    request["observations"][0]["weather"] = {"rain": 0.5}
    assert client.request(request)["results"][0]["poses"][0][0] == 2.5


def test_agent_raising_fails_the_request_only(start_server) -> None:
    agent = ScriptedAgent()
    server = start_server(agent)
    client = server.client()
    client.hello()

    def explode(inputs: list[AgentInput]) -> list[Any]:
        raise RuntimeError("CUDA out of memory")

    agent.behaviour = explode
    answer = client.request(plan(1, make_input(), make_input()))
    assert answer == {"type": "error", "id": 1, "message": "RuntimeError: CUDA out of memory"}
    agent.behaviour = lambda inputs: [good(3.0)]
    assert client.request(plan(2, make_input()))["results"][0]["poses"][0] == [3.0, 0.0, 0.0]
    agent.behaviour = lambda inputs: [good(3.0)]  # one result for two observations
    answer = client.request(plan(3, make_input(), make_input()))
    assert answer == {"type": "error", "id": 3, "message": "policy: compute_trajectories "
                      "returned 1 results for 2 observations"}


def test_bad_returns_fail_single_observations(start_server) -> None:
    agent = ScriptedAgent()
    server = start_server(agent)
    client = server.client()
    client.hello()
    nan = good(1.0)
    nan.poses[1, 1] = np.nan
    agent.behaviour = lambda inputs: [
        nan,
        Trajectory(np.zeros((2, 2)), TrajectorySampling(2, 0.5)),
        ValueError("no route to follow"),
        good(4.0),
    ]
    results = client.request(plan(1, *[make_input() for _ in range(4)]))["results"]
    assert results[0] == {"error": "invalid trajectory: poses[1]: not finite ([2.0, nan, 0.0])"}
    assert results[1] == {"error": "invalid trajectory: poses: shape (2, 2), expected (n, 3) "
                                   "with n in 1..80"}
    assert results[2] == {"error": "ValueError: no route to follow"}
    assert results[3]["poses"] == [[4.0, 0.0, 0.0], [8.0, 0.0, 0.0]]
    agent.behaviour = lambda inputs: ["not a trajectory"]
    only = client.request(plan(2, make_input()))["results"]
    assert only == [{"error": "policy returned str, not a Trajectory"}]


def test_malformed_frames_close_the_connection_not_the_server(start_server) -> None:
    server = start_server(ConstantVelocityAgent, max_request_bytes=1 << 20)
    for garbage in (b"\0\0\0\0",                             # zero length
                    struct.pack(">I", 2 << 20),              # over max_request_bytes
                    struct.pack(">I", 3) + b"\x93\x01\x02",  # a list, not a map
                    protocol.encode_frame(protocol.encode_plan(1, [make_input()]))):  # no hello
        client = server.client()
        client.send_raw(garbage)
        answer = client.receive()  # a best-effort error, then the server closes
        assert answer["type"] == "error" and answer["message"].startswith("protocol error: ")
        assert "id" not in answer
        assert client.closed()
    # A malformed plan after a good hello: same, and the server keeps serving.
    client = server.client()
    client.hello()
    broken = protocol.encode_plan(1, [make_input()])
    del broken["observations"][0]["driving_command"]
    answer = client.request(broken)
    assert answer["message"] == ("protocol error: plan.observations[0].driving_command: missing")
    assert client.closed()
    assert server.client().hello()["type"] == "hello"


def test_non_loopback_bind_is_refused_without_allow_remote(tmp_path: Path) -> None:
    for address in ("tcp:0.0.0.0:0", "tcp:192.0.2.10:0", "tcp:example.org:9000"):
        with pytest.raises(ValueError, match="non-loopback.*allow_remote"):
            PolicyServer(ConstantVelocityAgent, address)


def test_tcp_port_zero_on_loopback(start_server) -> None:
    server = start_server(ConstantVelocityAgent, "tcp:127.0.0.1:0")
    kind, host, port = server.address.split(":")
    assert (kind, host) == ("tcp", "127.0.0.1") and int(port) > 0
    client = server.client()
    assert client.hello()["policy"] == "constant_velocity"
    assert client.request(plan(1, make_input(3, 4)))["results"][0]["poses"][1][0] == 5.0


def test_parse_address() -> None:
    assert str(parse_address("tcp:[::1]:8080")) == "tcp:[::1]:8080"
    assert parse_address("tcp:[::1]:8080").host == "::1"
    assert parse_address("unix:/run/p.sock").path == "/run/p.sock"
    for bad in ("udp:1.2.3.4:5", "tcp:127.0.0.1", "tcp:127.0.0.1:70000", "unix:", "tcp::80"):
        with pytest.raises(ValueError):
            parse_address(bad)


def run_cli(*args: str, env: dict[str, str], timeout: float = 10) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "s2sim.serve", *args], env=env,
                          capture_output=True, text=True, timeout=timeout)


def cli_env(**extra: str) -> dict[str, str]:
    env = dict(os.environ, PYTHONPATH=str(PYTHON_DIR))
    env.pop("S2SIM_POLICY_ADDRESS", None)
    env.update(extra)
    return env


def test_cli_from_env_address_with_once(tmp_path: Path) -> None:
    socket_path = tmp_path / "cli.sock"
    env = cli_env(S2SIM_POLICY_ADDRESS=f"unix:{socket_path}")
    process = subprocess.Popen([sys.executable, "-m", "s2sim.serve", CV, "--once",
                                "--config", "num_poses=3", "interval=0.2"],
                               env=env, stderr=subprocess.PIPE, text=True)
    try:
        deadline = time.monotonic() + 10
        while True:
            try:
                client = Client(f"unix:{socket_path}")
                break
            except (FileNotFoundError, ConnectionRefusedError):
                assert time.monotonic() < deadline, "the server did not start"
                time.sleep(0.05)
        # The hello's config overrides --config; the rest of --config stays.
        hello = client.hello({"interval": "0.25"})
        assert hello["sampling"] == {"num_poses": 3, "interval_s": 0.25}
        assert client.request(protocol.encode_shutdown()) == {"type": "bye"}
        assert process.wait(timeout=10) == 0  # --once: exits after the first connection
    finally:
        if process.poll() is None:
            process.kill()
    log = process.stderr.read().strip().splitlines()
    assert log[0] == f"s2sim.serve: serving {CV} on unix:{socket_path}"
    assert log[1] == ("s2sim.serve: connection from pytest (constant_velocity): 0 requests, "
                      "0 observations; shutdown")
    assert len(log) == 2
    assert not socket_path.exists()  # removed on exit


def test_cli_usage_errors_exit_2(tmp_path: Path) -> None:
    refused = run_cli(CV, "--address", "tcp:0.0.0.0:0", env=cli_env())
    assert refused.returncode == 2 and "--allow-remote" in refused.stderr
    missing = run_cli(CV, env=cli_env())
    assert missing.returncode == 2 and "S2SIM_POLICY_ADDRESS" in missing.stderr
    unknown = run_cli("s2sim.examples.constant_velocity:Nope", "--address",
                      f"unix:{tmp_path}/x.sock", env=cli_env())
    assert unknown.returncode == 2 and "Nope" in unknown.stderr
