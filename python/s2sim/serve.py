"""Serves an AbstractAgent to s2sim over the remote-policy protocol (docs/protocol.md).

    python3 -m s2sim.serve MODULE:CLASS [--address ADDR] [--allow-remote] [--once]
                           [--config k=v ...]

One connection at a time (s2sim batches inside a request, so a second connection would only
compete for the same model). The server never trusts the client: a malformed frame is logged and
closes that connection only, and a failing or misbehaving agent costs the request (an ``error``
with its id) or the single observation (``{"error": ...}``), never the server.
"""

from __future__ import annotations

import argparse
import ctypes
import importlib
import ipaddress
import os
import signal
import socket
import stat
import sys
import threading
import traceback
from dataclasses import dataclass
from typing import Any, Callable, Optional, TextIO, Union

from s2sim.agent import AbstractAgent, Trajectory
from s2sim import protocol
from s2sim.protocol import ProtocolError

AgentFactory = Callable[..., AbstractAgent]
ADDRESS_ENV: str = "S2SIM_POLICY_ADDRESS"


@dataclass(frozen=True)
class Address:
    """A parsed ``unix:/path`` or ``tcp:HOST:PORT`` address."""

    kind: str  # "unix" or "tcp"
    path: str = ""
    host: str = ""
    port: int = 0

    def __str__(self) -> str:
        if self.kind == "unix":
            return f"unix:{self.path}"
        host = f"[{self.host}]" if ":" in self.host else self.host
        return f"tcp:{host}:{self.port}"


def parse_address(text: str) -> Address:
    """Parses an address; ValueError says what is wrong with it."""
    if text.startswith("unix:"):
        path = text[len("unix:"):]
        if not path:
            raise ValueError(f"address {text!r}: empty socket path")
        return Address(kind="unix", path=path)
    if text.startswith("tcp:"):
        rest = text[len("tcp:"):]
        if rest.startswith("["):
            host, sep, port_text = rest[1:].partition("]:")
            if not sep:
                raise ValueError(f"address {text!r}: expected tcp:[IPV6]:PORT")
        else:
            host, sep, port_text = rest.rpartition(":")
            if not sep:
                raise ValueError(f"address {text!r}: expected tcp:HOST:PORT")
        if not host:
            raise ValueError(f"address {text!r}: empty host")
        if not port_text.isdigit() or not 0 <= int(port_text) <= 65535:
            raise ValueError(f"address {text!r}: port {port_text!r} is not in 0..65535")
        return Address(kind="tcp", host=host, port=int(port_text))
    raise ValueError(f"address {text!r}: expected unix:/path or tcp:HOST:PORT")


def is_loopback(host: str) -> bool:
    """True for ``localhost`` and loopback IP literals; any other name counts as remote."""
    if host == "localhost":
        return True
    try:
        return ipaddress.ip_address(host).is_loopback
    except ValueError:
        return False


def _describe(error: BaseException) -> str:
    text = str(error)
    return f"{type(error).__name__}: {text}" if text else type(error).__name__


class _CloseConnection(Exception):
    """Ends the current connection (after a refusal, a protocol error or ``bye``)."""


class PolicyServer:
    """A bound server socket plus the conversation logic; ``serve_forever`` runs it.

    ``agent_or_factory`` is either an AbstractAgent instance (shared by every connection; the
    client's config must then be empty) or a callable building one from the hello's config as
    keyword arguments (a new agent per connection, so each run gets its own config).
    ``default_config`` entries (the CLI's ``--config``) are merged under the hello's.
    """

    def __init__(self, agent_or_factory: Union[AbstractAgent, AgentFactory], address: str, *,
                 allow_remote: bool = False,
                 max_request_bytes: int = protocol.DEFAULT_MAX_REQUEST_BYTES,
                 default_config: Optional[dict[str, str]] = None,
                 log: Optional[TextIO] = None) -> None:
        if not isinstance(agent_or_factory, AbstractAgent) and not callable(agent_or_factory):
            raise TypeError("serve: expected an AbstractAgent or a callable that builds one")
        if isinstance(agent_or_factory, AbstractAgent) and default_config:
            raise ValueError("serve: default config needs an agent factory, not an instance")
        self._agent_or_factory = agent_or_factory
        self._max_request_bytes = max_request_bytes
        self._default_config = dict(default_config or {})
        self._log = log if log is not None else sys.stderr
        self._initialized_instance = False
        self._stopping = threading.Event()
        self._active: Optional[socket.socket] = None
        self._running = False
        self._cleaned = False
        self._requested = parse_address(address)
        if self._requested.kind == "tcp" and not is_loopback(self._requested.host) \
                and not allow_remote:
            raise ValueError(
                f"refusing to listen on non-loopback address {address}: the protocol has no "
                f"authentication or encryption; pass allow_remote=True (--allow-remote) to do it "
                f"anyway")
        self._listener, self.address = self._bind(self._requested)

    # ---------------------------------------------------------------- socket setup

    @staticmethod
    def _bind(address: Address) -> tuple[socket.socket, str]:
        if address.kind == "unix":
            try:
                if stat.S_ISSOCK(os.stat(address.path).st_mode):
                    os.unlink(address.path)  # a stale socket of an earlier server
            except FileNotFoundError:
                pass
            listener = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
            try:
                listener.bind(address.path)
            except OSError:
                listener.close()
                raise
            real = str(address)
        else:
            infos = socket.getaddrinfo(address.host, address.port, type=socket.SOCK_STREAM,
                                       flags=socket.AI_PASSIVE)
            family, _, _, _, sockaddr = infos[0]
            listener = socket.socket(family, socket.SOCK_STREAM)
            try:
                listener.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
                listener.bind(sockaddr)
            except OSError:
                listener.close()
                raise
            host, port = listener.getsockname()[:2]
            real = str(Address(kind="tcp", host=host, port=port))
        listener.listen(4)
        listener.settimeout(0.2)  # lets close() stop the accept loop promptly
        return listener, real

    def close(self) -> None:
        """Stops serving (ending an open connection too) and removes the Unix socket file.

        Safe to call from another thread: ``serve_forever`` notices within 0.2 s.
        """
        self._stopping.set()
        active = self._active
        if active is not None:
            try:
                active.shutdown(socket.SHUT_RDWR)  # wakes the blocked recv
            except OSError:
                pass
        if not self._running:
            self._cleanup()

    def _cleanup(self) -> None:
        if self._cleaned:
            return
        self._cleaned = True
        self._listener.close()
        if self._requested.kind == "unix":
            try:
                os.unlink(self._requested.path)
            except FileNotFoundError:
                pass

    # ---------------------------------------------------------------- serving

    def serve_forever(self, once: bool = False) -> None:
        """Accepts connections one at a time until ``close`` (or after one, with ``once``)."""
        self._running = True
        try:
            while not self._stopping.is_set():
                try:
                    conn, _ = self._listener.accept()
                except socket.timeout:
                    continue
                except OSError:
                    if self._stopping.is_set():
                        break
                    raise
                with conn:
                    conn.settimeout(None)
                    if conn.family in (socket.AF_INET, socket.AF_INET6):
                        conn.setsockopt(socket.IPPROTO_TCP, socket.TCP_NODELAY, 1)
                    self._active = conn
                    try:
                        self._handle(conn)
                    finally:
                        self._active = None
                if once:
                    break
        finally:
            self._running = False
            self._cleanup()

    def _say(self, text: str) -> None:
        print(f"s2sim.serve: {text}", file=self._log, flush=True)

    def _handle(self, conn: socket.socket) -> None:
        """One conversation; logs one line when it ends (plus one per failure)."""
        session = _Session(self, conn)
        try:
            session.run()
            outcome = "closed by the client" if not session.said_bye else "shutdown"
        except _CloseConnection as reason:
            outcome = str(reason)
        except ProtocolError as error:
            outcome = f"protocol error: {error}"
            session.try_send(protocol.encode_error(f"protocol error: {error}"))
        except OSError as error:
            outcome = f"connection error: {_describe(error)}"
        self._say(f"connection from {session.client or 'unknown client'}"
                  f" ({session.policy_name or 'no policy'}): {session.requests} requests, "
                  f"{session.observations} observations; {outcome}")

    def _make_agent(self, config: dict[str, str]) -> AbstractAgent:
        """The agent for a connection, or ``_Refusal`` with the message for the client."""
        if isinstance(self._agent_or_factory, AbstractAgent):
            if config:
                raise _Refusal(f"policy config: this server runs a fixed policy instance and "
                               f"takes no config (got {', '.join(sorted(config))})")
            agent = self._agent_or_factory
            if not self._initialized_instance:
                self._initialize(agent)
                self._initialized_instance = True
            return agent
        merged = {**self._default_config, **config}
        try:
            agent = self._agent_or_factory(**merged)
        except TypeError as error:
            raise _Refusal(f"policy config: {error}") from None
        except Exception as error:  # noqa: BLE001 - a bad value, a missing checkpoint, ...
            text = str(error) if isinstance(error, ValueError) else _describe(error)
            raise _Refusal(f"policy config: {text}") from None
        if not isinstance(agent, AbstractAgent):
            raise _Refusal(f"policy: the factory returned {type(agent).__name__}, "
                           f"not an AbstractAgent")
        self._initialize(agent)
        return agent

    @staticmethod
    def _initialize(agent: AbstractAgent) -> None:
        try:
            agent.initialize()
        except Exception as error:  # noqa: BLE001
            raise _Refusal(f"policy initialize: {_describe(error)}") from None


class _Refusal(Exception):
    """The hello is refused with this message (an ``error`` without id, then close)."""


class _Session:
    """The state of one connection: hello first, then plans until shutdown."""

    def __init__(self, server: PolicyServer, conn: socket.socket) -> None:
        self.server = server
        self.conn = conn
        self.agent: Optional[AbstractAgent] = None
        self.max_batch = 1
        self.client = ""
        self.policy_name = ""
        self.requests = 0
        self.observations = 0
        self.said_bye = False
        self._tracebacks_shown = 0

    def send(self, message: dict[str, Any]) -> None:
        protocol.write_message(self.conn, message)

    def try_send(self, message: dict[str, Any]) -> None:
        """Best effort (the peer may be gone already)."""
        try:
            self.send(message)
        except OSError:
            pass

    def receive(self) -> Optional[dict[str, Any]]:
        return protocol.read_message(self.conn, self.server._max_request_bytes)

    def run(self) -> None:
        message = self.receive()
        if message is None:
            return
        self.hello(message)
        while True:
            message = self.receive()
            if message is None:
                return
            kind = protocol.message_type(message)
            if kind == "plan":
                self.plan(message)
            elif kind == "shutdown":
                self.send(protocol.encode_bye())
                self.said_bye = True
                return
            else:
                raise ProtocolError(f"message.type: unexpected {kind!r} after the hello")

    def hello(self, message: dict[str, Any]) -> None:
        kind = protocol.message_type(message)
        if kind != "hello":
            raise ProtocolError(f"message.type: expected \"hello\" first, got {kind!r}")
        version = protocol.peek_protocol(message)
        if version is not None and version != protocol.PROTOCOL_VERSION:
            self.client = str(message.get("client", ""))
            text = protocol.version_mismatch_message(version)
            self.try_send(protocol.encode_error(text))
            raise _CloseConnection(f"refused: {text}")
        hello = protocol.decode_client_hello(message)
        self.client = hello.client
        try:
            agent = self.server._make_agent(hello.config)
            server_hello = protocol.ServerHello(
                policy=agent.name(),
                sensors=agent.get_sensor_config(),
                inputs=list(agent.privileged_inputs()),
                max_batch=agent.max_batch(),
                sampling=agent.trajectory_sampling,
                checkpoint=agent.checkpoint(),
            )
            reply = protocol.encode_server_hello(server_hello)
        except _Refusal as refusal:
            self.try_send(protocol.encode_error(str(refusal)))
            raise _CloseConnection(f"refused: {refusal}") from None
        except Exception as error:  # noqa: BLE001 - the agent's own methods or its hello
            text = f"policy: {_describe(error)}"
            self.try_send(protocol.encode_error(text))
            raise _CloseConnection(f"refused: {text}") from None
        self.agent = agent
        self.max_batch = server_hello.max_batch
        self.policy_name = server_hello.policy
        self.send(reply)

    def plan(self, message: dict[str, Any]) -> None:
        assert self.agent is not None
        request_id = message.get("id")
        if isinstance(request_id, int) and not isinstance(request_id, bool):
            observations = message.get("observations")
            if isinstance(observations, list) and not 1 <= len(observations) <= self.max_batch:
                # Well-formed but the wrong size: that request fails, the connection stays usable.
                self.send(protocol.encode_error(
                    f"plan: {len(observations)} observations, expected 1..{self.max_batch} "
                    f"(max_batch)", request_id))
                return
        request = protocol.decode_plan(message, self.max_batch)
        self.requests += 1
        self.observations += len(request.observations)
        try:
            returned = self.agent.compute_trajectories(request.observations)
            results = list(returned)
        except Exception as error:  # noqa: BLE001 - the model raised: this request fails
            self._report(error)
            self.send(protocol.encode_error(_describe(error), request.id))
            return
        if len(results) != len(request.observations):
            self.send(protocol.encode_error(
                f"policy: compute_trajectories returned {len(results)} results for "
                f"{len(request.observations)} observations", request.id))
            return
        self.send(protocol.encode_reply(request.id, [encode_agent_result(r) for r in results]))

    def _report(self, error: BaseException) -> None:
        """The first failure of a connection with its traceback, later ones in one line."""
        if self._tracebacks_shown == 0:
            traceback.print_exception(type(error), error, error.__traceback__,
                                      file=self.server._log)
        else:
            self.server._say(f"request failed: {_describe(error)}")
        self._tracebacks_shown += 1


def encode_agent_result(result: Any) -> dict[str, Any]:
    """What the agent returned for one observation as a result map (never raises)."""
    if isinstance(result, BaseException):
        return {"error": _describe(result)}
    if not isinstance(result, Trajectory):
        return {"error": f"policy returned {type(result).__name__}, not a Trajectory"}
    try:
        return protocol.encode_result(result)
    except ProtocolError as error:
        return {"error": f"invalid trajectory: {error}"}


def keep_large_buffers_in_heap() -> None:
    """Makes glibc keep buffers up to 256 MiB on the heap (and 1 GiB of freed heap for reuse).

    Every request (6 MB per 1920x1080 camera) is otherwise a fresh mmap, zero-filled and faulted
    in by the kernel and unmapped again: with it a batch of 8 camera observations costs about 6
    ms per observation instead of 13 (tests/bench/bench_remote). Does nothing where the C library
    is not glibc.
    """
    try:
        libc = ctypes.CDLL(None)
        mallopt = libc.mallopt
    except (OSError, AttributeError):
        return
    m_trim_threshold, m_mmap_threshold = -1, -3  # glibc's <malloc.h>
    mallopt(m_mmap_threshold, 256 << 20)
    mallopt(m_trim_threshold, 1 << 30)


def serve(agent_or_factory: Union[AbstractAgent, AgentFactory], address: str, *,
          allow_remote: bool = False, max_request_bytes: int = protocol.DEFAULT_MAX_REQUEST_BYTES,
          once: bool = False, default_config: Optional[dict[str, str]] = None) -> None:
    """Binds ``address``, logs the real address (port 0 picks one) and serves until killed."""
    keep_large_buffers_in_heap()
    server = PolicyServer(agent_or_factory, address, allow_remote=allow_remote,
                          max_request_bytes=max_request_bytes, default_config=default_config)
    server._say(f"listening on {server.address}")
    server.serve_forever(once=once)


# ------------------------------------------------------------------------------------ CLI


def load_object(spec: str) -> Any:
    """``MODULE:NAME`` -> the object (an agent class, factory or instance)."""
    module_name, sep, attribute = spec.partition(":")
    if not sep or not module_name or not attribute:
        raise ValueError(f"{spec!r}: expected MODULE:CLASS, e.g. "
                         f"s2sim.examples.constant_velocity:ConstantVelocityAgent")
    module = importlib.import_module(module_name)
    target: Any = module
    for part in attribute.split("."):
        target = getattr(target, part)
    return target


def _parse_config(entries: list[str]) -> dict[str, str]:
    config: dict[str, str] = {}
    for entry in entries:
        key, sep, value = entry.partition("=")
        if not sep or not key:
            raise ValueError(f"--config {entry!r}: expected KEY=VALUE")
        config[key] = value
    return config


def main(argv: Optional[list[str]] = None) -> int:
    """The CLI; exit code 2 for a usage error (bad address, refused bind, unknown class)."""
    parser = argparse.ArgumentParser(
        prog="python3 -m s2sim.serve",
        description="Serve a NAVSIM-style policy to s2sim (docs/protocol.md).")
    parser.add_argument("agent", metavar="MODULE:CLASS",
                        help="the AbstractAgent subclass (or factory, or instance) to serve")
    parser.add_argument("--address", default=None,
                        help=f"unix:/path or tcp:HOST:PORT (PORT 0 picks one); default: "
                             f"${ADDRESS_ENV}")
    parser.add_argument("--allow-remote", action="store_true",
                        help="allow a non-loopback TCP address (no authentication!)")
    parser.add_argument("--once", action="store_true",
                        help="exit when the first connection ends")
    parser.add_argument("--config", nargs="+", action="extend", default=[], metavar="KEY=VALUE",
                        help="config entries under the client's --policy-config ones")
    parser.add_argument("--max-request-bytes", type=int, default=protocol.DEFAULT_MAX_REQUEST_BYTES,
                        help="refuse larger request frames (default 1 GiB)")
    args = parser.parse_args(argv)

    address = args.address or os.environ.get(ADDRESS_ENV, "")
    if not address:
        parser.error(f"no address: pass --address or set {ADDRESS_ENV}")
    keep_large_buffers_in_heap()
    try:
        config = _parse_config(args.config)
        target = load_object(args.agent)
        server = PolicyServer(target, address, allow_remote=args.allow_remote,
                              max_request_bytes=args.max_request_bytes, default_config=config)
    except (ValueError, TypeError, ImportError, AttributeError, OSError) as error:
        print(f"s2sim.serve: {error}", file=sys.stderr)
        return 2

    def stop(signum: int, _frame: Any) -> None:
        raise SystemExit(128 + signum)

    signal.signal(signal.SIGTERM, stop)
    server._say(f"serving {args.agent} on {server.address}")
    try:
        server.serve_forever(once=args.once)
    except KeyboardInterrupt:
        return 130
    return 0


if __name__ == "__main__":
    sys.exit(main())
