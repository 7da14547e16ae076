"""Serving a run to Foxglove: what run_graph and replay add for ``--foxglove [PORT]``.

The server is its own node process (hfv_tools.foxglove_bridge_node), started beside the
others and stopped last, at normal priority. Measured with a client watching every channel
(lockstep, 4 pairs of 30 s runs each, docs/foxglove/README.md): niced 10, the bridge lagged
and the flight ran at 0.65-0.82 of its speed without; SCHED_FIFO 3 (below the recorder), it
took 42 % of a core and 0.55; at normal priority 0.85-0.91. It does not count among the peers the other nodes wait for: it
subscribes only once they are all ready (the line ``start`` on its stdin), and the flight
starts once its subscriptions have matched (a few ms: the participants know each other by
then), so a client that connects before the start sees the whole run.
"""
from __future__ import annotations

import json
import socket
import sys
import time

from hfv_runtime.contract import FOXGLOVE_PORT, FOXGLOVE_URL, READY

NODE = "foxglove_bridge"
MODULE = "hfv_tools.foxglove_bridge_node"
DEFAULT_PORT = FOXGLOVE_PORT
HOST = "127.0.0.1"
LAYOUT = "docs/foxglove/hfv-layout.json"


def check_port(port: int, host: str = HOST) -> None:
    """ValueError unless ``port`` can be served on ``host`` (0: any free port)."""
    if not 0 <= port <= 65535:
        raise ValueError(f"--foxglove: port must be in 0..65535, got {port}")
    if port == 0:
        return
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as s:
        s.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
        try:
            s.bind((host, port))
        except OSError as err:
            raise ValueError(f"--foxglove: cannot serve on {host}:{port} ({err.strerror}); choose another port") from None


def parameters(port: int, expect_publishers: dict, wait_for_client: bool) -> dict:
    """ROS parameters of the bridge node."""
    return {"host": HOST, "port": int(port), "autostart": False, "wait_for_client": bool(wait_for_client),
            "expect_publishers": [f"{topic}={n}" for topic, n in expect_publishers.items()]}


def announce(payload: str, prog: str) -> None:
    """Print where to point Foxglove (the bridge's HFV_FOXGLOVE line)."""
    info = json.loads(payload)
    print(f"{prog}: Foxglove: open connection {info['url']} (Foxglove WebSocket), layout {LAYOUT}"
          + (f"; or {info['app_url']}" if info.get("app_url") else ""), flush=True)


def start_and_wait(child, is_ready, interrupted, wake, wait_for_client: bool, timeout: float) -> bool:
    """Tell the bridge to subscribe and wait until it reports ready (its subscriptions
    matched; with ``wait_for_client``, also a client subscribed to /hfv/state, however long).

    ``is_ready()``: has the bridge printed HFV_READY; ``interrupted()``: stop waiting (False
    returned); ``wake``: the Event set on each line of a child. Raises RuntimeError if the
    bridge exits or, without ``wait_for_client``, is not ready within ``timeout``.
    """
    child.send_and_close("start")
    if wait_for_client:
        print("waiting for a Foxglove client to subscribe /hfv/state before the start", file=sys.stderr, flush=True)
    deadline = time.monotonic() + timeout
    while not is_ready():
        if interrupted():
            return False
        if not child.alive():
            raise RuntimeError(f"{NODE} exited (exit {child.proc.returncode})\n{child.tail()}")
        if not wait_for_client and time.monotonic() > deadline:
            raise RuntimeError(f"{NODE}: its subscriptions did not match within {timeout:.0f} s")
        wake.wait(0.05)
        wake.clear()
    return True


class Bridge:
    """The bridge as the child of a tool other than run_graph (replay): started, told to
    subscribe once the tool's publishers exist, stopped (SIGINT) when the tool is done."""

    def __init__(self, port: int, expect_publishers: dict, wait_for_client: bool, prog: str):
        import os
        import threading

        from .graph import Child

        check_port(port)
        self.prog = prog
        self.ready = threading.Event()
        self.wake = threading.Event()
        params = parameters(port, expect_publishers, wait_for_client)
        args = [item for name, value in params.items()
                for item in ("-p", f"{name}:={json.dumps(value) if isinstance(value, list) else value}")]
        cmd = [sys.executable, "-m", MODULE, "--ros-args", "--log-level", "warn", *args]
        env = dict(os.environ, PYTHONUNBUFFERED="1")
        self.wait_for_client = wait_for_client
        self.child = Child(NODE, cmd, env, self._on_line)

    def _on_line(self, child, line: str) -> None:
        kind, _, rest = line.partition(" ")
        if kind == FOXGLOVE_URL:
            announce(rest.partition(" ")[2], self.prog)
        elif kind == READY:
            self.ready.set()
        self.wake.set()

    def start(self, interrupted, timeout: float = 30.0) -> bool:
        """Subscribe and wait until ready (False if ``interrupted()`` first)."""
        return start_and_wait(self.child, self.ready.is_set, interrupted, self.wake, self.wait_for_client, timeout)

    def stop(self, timeout: float = 10.0) -> int:
        """SIGINT, SIGKILL if it does not go; its exit status."""
        import signal
        import subprocess

        self.child.signal(signal.SIGINT)
        try:
            return self.child.proc.wait(timeout=timeout)
        except subprocess.TimeoutExpired:
            self.child.signal(signal.SIGKILL)
            return self.child.proc.wait()
        finally:
            self.child.wait_threads()
