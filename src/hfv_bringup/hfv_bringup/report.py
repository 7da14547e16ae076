"""What run_graph prints: the progress line, the end-of-run summary and the score."""
from __future__ import annotations

import json
import shlex
import sys
import time
from pathlib import Path

from hfv_runtime.contract import external_controller

#: The environment variables a node joining the graph needs (processes.child_env sets them for ours)
JOIN_VARS = ("ROS_DOMAIN_ID", "ROS_AUTOMATIC_DISCOVERY_RANGE", "FASTRTPS_DEFAULT_PROFILES_FILE")

class Progress:
    """One status line while flying: sim time and real-time factor."""

    def __init__(self, duration: float, quiet: bool):
        self.duration = duration
        self.quiet = quiet
        self.tty = sys.stderr.isatty()
        self.last_print = 0.0

    def __call__(self, p: dict):
        if self.quiet:
            return
        text = f"  t = {p['sim_time']:7.2f} / {self.duration:g} s   {p['rtf']:6.1f}x real time"
        if self.tty:
            print("\r" + text, end="", file=sys.stderr, flush=True)
        elif time.monotonic() - self.last_print > 2.0:
            self.last_print = time.monotonic()
            print(text, file=sys.stderr, flush=True)

    def end(self):
        if self.tty and not self.quiet:
            print(file=sys.stderr)


def load_scorer() -> None:
    """Import the scorer and build its typestore (while the nodes stop: it costs a fraction of a second)."""
    from hfv_tools.bag_io import typestore
    from hfv_tools import score  # noqa: F401

    typestore()


def print_score(bag: Path) -> None:
    from hfv_tools.bag_io import BagError
    from hfv_tools.score import format_single, score_bag

    try:
        print(format_single(score_bag(bag)))
    except BagError as exc:
        print(f"run_graph: cannot score the bag: {exc}", file=sys.stderr)


def _ros_arg(name: str, value) -> str:
    """``-p name:=value`` as shell words (the value as YAML: strings bare, lists as JSON)."""
    text = json.dumps(value) if isinstance(value, (list, bool)) else str(value)
    return f"-p {shlex.quote(f'{name}:={text}')}"


def external_instructions(config, env: dict, params_file: Path) -> str:
    """What run_graph --external prints: per external channel the contract a node of the user's own
    must honour (hfv_runtime.contract.external_controller), the environment to join, and the
    command that starts our own controller in its place with this run's parameters."""
    join = " ".join(f"{k}={shlex.quote(env[k])}" for k in JOIN_VARS if env.get(k))
    params = config.node_parameters()
    deadline = params["plant"]["command_deadline"] if config.realtime else 0.0
    lines = []
    for ch in config.external:
        node = f"{ch}_controller"
        args = " ".join(_ros_arg(k, v) for k, v in sorted(params[node].items()) if v != "")  # "": the default
        lines += [f"run_graph: external {ch} controller: start a node named {node} in this environment:",
                  f"    {join}",
                  f"  It must (hfv_runtime.contract.external_controller):"]
        lines += [f"    - {item}" for item in external_controller(ch, config.steps, config.rate, deadline)]
        lines += [f"  Its parameters in this run (ours takes them all): {args}",
                  f"  Ours in its place: {join} ros2 run hfv_control {node} --ros-args {args}",
                  f"    or: {join} python -m hfv_control.{node}_node --ros-args --params-file {params_file}"]
    lines.append(f"run_graph: waiting up to {config.external_timeout:g} s for the external node(s) to match "
                 "(--external-timeout)")
    return "\n".join(lines)
