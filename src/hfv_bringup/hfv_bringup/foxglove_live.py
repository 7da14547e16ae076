"""Serving a run to Foxglove: what run_graph and replay add for ``--foxglove [PORT]``.

The server is its own node process (hfv_tools.foxglove_bridge_node), started beside the
others and stopped last. It does not count among the peers the other nodes wait for: it
subscribes only once they are all ready (the line ``start`` on its stdin), and the flight
starts once its subscriptions have matched (a few ms: the participants know each other by
then), so a client that connects before the start sees the whole run.
"""
from __future__ import annotations

import json
import socket
import sys
import time

NODE = "foxglove_bridge"
MODULE = "hfv_tools.foxglove_bridge_node"
DEFAULT_PORT = 8765  # hfv_tools.foxglove_bridge_node.DEFAULT_PORT (not imported: rclpy)
HOST = "127.0.0.1"
#: Niced like the reference: below everything on the round trip's path.
NICE = 10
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
