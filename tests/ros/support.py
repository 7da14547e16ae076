"""Helpers for tests that start real rclpy processes over Fast DDS."""
from __future__ import annotations

import os
import signal
import subprocess
import sys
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
    """Environment for a private graph: its own domain (one no participant here uses),
    discovery kept on this machine."""
    from hfv_bringup.domains import pick_domain

    env = dict(os.environ)
    env["ROS_DOMAIN_ID"] = str(pick_domain(domain))
    env["ROS_AUTOMATIC_DISCOVERY_RANGE"] = "LOCALHOST"
    env.pop("ROS_LOCALHOST_ONLY", None)
    env["PYTHONUNBUFFERED"] = "1"
    return env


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
