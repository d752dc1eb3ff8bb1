#!/usr/bin/python3
"""A policy server for the remote-policy client's tests (docs/protocol.md): stdlib + msgpack.

It answers every observation with 8 poses at 0.5 s: pose k = ((k + 1) * 0.5 * vx, vx, 0) where
vx is the observation's current ego velocity, so a test can tell whose answer a caller got.

It misbehaves when asked. Request numbers count `plan` requests over every process that shares
--state (so a restarted server carries on counting):
  --die-at N          SIGKILL itself on receiving request N (repeatable)
  --die-on-token T    SIGKILL itself on any request holding scene token T
  --hang-at N         never answer request N (repeatable)
  --reply-at N:KIND   answer request N with KIND: garbage (not msgpack), wrong-id, short
                      (one result too few), not-map, nan (NaN in the first result), error
                      (an `error` message for the request), error-no-id (an `error` naming no
                      request, then the connection closes), result-error (first result fails)
  --exit-before-listen CODE    exit with CODE without listening
  --slow-start S      sleep S seconds before listening
  --refuse-hello      answer the hello with an `error`
  --protocol V        announce protocol version V in the hello
  --max-batch N       the hello's max_batch (default 8)
  --sleep-ms MS       sleep before each reply (lets batches fill)
  --ignore-shutdown   after `shutdown`, send nothing and keep running (SIGTERM ends it)
  --ignore-sigterm    ignore SIGTERM too (only SIGKILL ends it)
Each start is logged as "start <pid> <address>", each hello as "hello <config>", and every
request's batch size and tokens are appended to --log as "plan <n> <size> <tokens>".
"""

import argparse
import os
import signal
import socket
import struct
import sys
import time

import msgpack


def parse_args():
    p = argparse.ArgumentParser()
    p.add_argument("--address", default=os.environ.get("S2SIM_POLICY_ADDRESS", ""))
    p.add_argument("--state", default="")
    p.add_argument("--log", default="")
    p.add_argument("--die-at", type=int, action="append", default=[])
    p.add_argument("--die-on-token", default="")
    p.add_argument("--hang-at", type=int, action="append", default=[])
    p.add_argument("--reply-at", action="append", default=[])
    p.add_argument("--exit-before-listen", type=int, default=None)
    p.add_argument("--slow-start", type=float, default=0.0)
    p.add_argument("--refuse-hello", action="store_true")
    p.add_argument("--protocol", type=int, default=1)
    p.add_argument("--max-batch", type=int, default=8)
    p.add_argument("--sleep-ms", type=float, default=0.0)
    p.add_argument("--ignore-shutdown", action="store_true")
    p.add_argument("--ignore-sigterm", action="store_true")
    return p.parse_args()


def log(args, line):
    if args.log:
        with open(args.log, "a") as f:
            f.write(line + "\n")


def next_request_number(args):
    if not args.state:
        args.local_count = getattr(args, "local_count", 0) + 1
        return args.local_count
    n = 0
    if os.path.exists(args.state):
        with open(args.state) as f:
            n = int(f.read().strip() or "0")
    n += 1
    with open(args.state, "w") as f:
        f.write(str(n))
    return n


def recv_exact(conn, n):
    data = b""
    while len(data) < n:
        chunk = conn.recv(n - len(data))
        if not chunk:
            return None
        data += chunk
    return data


def recv_frame(conn):
    head = recv_exact(conn, 4)
    if head is None:
        return None
    (n,) = struct.unpack(">I", head)
    body = recv_exact(conn, n)
    if body is None:
        return None
    return msgpack.unpackb(body, raw=False)


def send_raw(conn, payload):
    conn.sendall(struct.pack(">I", len(payload)) + payload)


def send(conn, message):
    send_raw(conn, msgpack.packb(message, use_bin_type=True))


def die():
    os.kill(os.getpid(), signal.SIGKILL)


def answer(obs):
    vx = float(obs["ego_history"][-1]["velocity"][0])
    return {"poses": [[(k + 1) * 0.5 * vx, vx, 0.0] for k in range(8)], "interval_s": 0.5}


def listen(address):
    if address.startswith("unix:"):
        path = address[5:]
        if os.path.exists(path):
            os.unlink(path)
        s = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
        s.bind(path)
    elif address.startswith("tcp:"):
        host, port = address[4:].rsplit(":", 1)
        host = host.strip("[]")
        family = socket.AF_INET6 if ":" in host else socket.AF_INET
        s = socket.socket(family, socket.SOCK_STREAM)
        s.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
        s.bind((host, int(port)))
    else:
        sys.exit("fake_server: bad address " + address)
    s.listen(4)
    return s


def serve(args, conn):
    hello = recv_frame(conn)
    if hello is None or hello.get("type") != "hello":
        return
    log(args, "hello " + " ".join(f"{k}={v}" for k, v in sorted(hello.get("config", {}).items())))
    if args.refuse_hello:
        send(conn, {"type": "error", "message": "fake server refuses: no checkpoint given"})
        return
    send(conn, {"type": "hello", "protocol": args.protocol, "policy": "fake", "sensors": {},
                "inputs": [], "max_batch": args.max_batch,
                "sampling": {"num_poses": 8, "interval_s": 0.5},
                "checkpoint": {"path": "/weights/fake.pt", "sha256": "ab" * 32}})
    replies = {}
    for spec in args.reply_at:
        n, kind = spec.split(":", 1)
        replies[int(n)] = kind
    while True:
        msg = recv_frame(conn)
        if msg is None:
            return False
        if msg["type"] == "shutdown":
            if args.ignore_shutdown:
                while True:
                    time.sleep(1)
            send(conn, {"type": "bye"})
            return True
        n = next_request_number(args)
        observations = msg["observations"]
        tokens = [o["token"] for o in observations]
        log(args, f"plan {n} {len(observations)} {','.join(tokens)}")
        if n in args.die_at or (args.die_on_token and args.die_on_token in tokens):
            die()
        if n in args.hang_at:
            while True:
                time.sleep(1)
        if args.sleep_ms:
            time.sleep(args.sleep_ms / 1000.0)
        results = [answer(o) for o in observations]
        kind = replies.get(n, "")
        reply = {"type": "reply", "id": msg["id"], "results": results}
        if kind == "garbage":
            send_raw(conn, b"\xc1\xc1\xc1")
        elif kind == "wrong-id":
            reply["id"] = msg["id"] + 7
            send(conn, reply)
        elif kind == "short":
            reply["results"] = results[:-1]
            send(conn, reply)
        elif kind == "not-map":
            send_raw(conn, msgpack.packb([1, 2, 3]))
        elif kind == "nan":
            results[0]["poses"][2][1] = float("nan")
            send(conn, reply)
        elif kind == "error":
            send(conn, {"type": "error", "id": msg["id"], "message": "model raised: CUDA OOM"})
        elif kind == "error-no-id":
            send(conn, {"type": "error", "message": "fake server: fatal, closing"})
            return False
        elif kind == "result-error":
            results[0] = {"error": "no route for this scene"}
            send(conn, reply)
        else:
            send(conn, reply)


def main():
    args = parse_args()
    log(args, f"start {os.getpid()} {args.address}")
    if args.ignore_sigterm:
        signal.signal(signal.SIGTERM, signal.SIG_IGN)
    if args.exit_before_listen is not None:
        sys.exit(args.exit_before_listen)
    if args.slow_start:
        time.sleep(args.slow_start)
    server = listen(args.address)
    while True:
        conn, _ = server.accept()
        with conn:
            if serve(args, conn):
                return  # a server s2sim started exits after `bye`


if __name__ == "__main__":
    main()
