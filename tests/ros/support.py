"""Helpers for tests that start real rclpy processes over Fast DDS."""
from __future__ import annotations

import atexit
import functools
import os
import shutil
import signal
import subprocess
import sys
import tempfile
from pathlib import Path

import pytest

HERE = Path(__file__).resolve().parent


def ros_missing() -> str:
    """Why rclpy, rosgraph_msgs or the built hfv_msgs cannot be imported ('' when they can)."""
    try:
        import rclpy  # noqa: F401
        import hfv_msgs.msg  # noqa: F401
        import rosgraph_msgs.msg  # noqa: F401
    except ImportError as exc:
        return f"ROS 2 environment not available ({exc}); run the tests with python scripts/run_tests.py"
    return ""


def require_ros():
    """Skip (with the reason) when the ROS 2 environment is not importable."""
    reason = ros_missing()
    if reason:
        pytest.skip(reason)


def ros_env(domain: int | None = None) -> dict:
    """Environment for a test's own participants: the graph's children's (hfv_bringup.processes
    .child_env: UDP on 127.0.0.1 only, no shared memory, the checkout's sources), in a domain
    no participant here uses, or ``domain`` (a graph's, to join it)."""
    from hfv_bringup.domains import pick_domain
    from hfv_bringup.processes import child_env

    return child_env(pick_domain(domain), _profile_dir())


@functools.lru_cache(maxsize=None)
def _profile_dir() -> Path:
    """Where child_env writes the Fast DDS profile of the tests' participants (one per run)."""
    path = Path(tempfile.mkdtemp(prefix="hfv-tests-dds-"))
    atexit.register(shutil.rmtree, path, True)
    return path


def start(script: str, *args: str, env: dict) -> subprocess.Popen:
    """Start tests/ros/<script> in its own process group."""
    return subprocess.Popen([sys.executable, str(HERE / script), *args], env=env,
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                            start_new_session=True)


def stop(proc: subprocess.Popen, timeout: float = 5.0) -> tuple[str, str]:
    """SIGINT, then SIGKILL if it does not go; returns its output."""
    if proc.poll() is None:
        os.killpg(proc.pid, signal.SIGINT)
    try:
        return proc.communicate(timeout=timeout)
    except subprocess.TimeoutExpired:
        os.killpg(proc.pid, signal.SIGKILL)
        return proc.communicate()
