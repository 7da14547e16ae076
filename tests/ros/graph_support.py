"""Helpers for tests that run scripts/run_graph.py and scripts/swap_controller.py."""
from __future__ import annotations

import os
import re
import shutil
import signal
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
SCRIPTS = ROOT / "scripts"


def start_script(name: str, *args: str, env: dict | None = None, prefix=()) -> subprocess.Popen:
    """scripts/<name> with the test's Python (already inside the project environment);
    ``prefix``: a command to run it under (e.g. setpriv)."""
    env = dict(os.environ if env is None else env)
    env["PYTHONUNBUFFERED"] = "1"
    return subprocess.Popen([*prefix, sys.executable, str(SCRIPTS / name), *args], env=env, stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True, start_new_session=True)


def run_script(name: str, *args: str, timeout: float = 60.0, prefix=()) -> subprocess.CompletedProcess:
    return wait_script(start_script(name, *args, prefix=prefix), timeout)


def wait_script(proc: subprocess.Popen, timeout: float = 60.0) -> subprocess.CompletedProcess:
    """Its output once it has exited (its process group is gone either way)."""
    try:
        out, err = proc.communicate(timeout=timeout)
    finally:
        kill_group(proc)
    return subprocess.CompletedProcess(proc.args, proc.returncode, out, err)


def kill_group(proc: subprocess.Popen) -> None:
    """Make sure a script started here and its process group are gone (test clean-up)."""
    if proc.poll() is None:
        try:
            os.killpg(proc.pid, signal.SIGINT)
            proc.wait(timeout=20)
        except (ProcessLookupError, subprocess.TimeoutExpired):
            os.killpg(proc.pid, signal.SIGKILL)
            proc.wait()


def domain_of(stdout: str) -> int:
    m = re.search(r"ROS domain (\d+)", stdout)
    assert m, f"run_graph did not print its domain:\n{stdout}"
    return int(m.group(1))


def processes_in_domain(domain: int) -> list:
    """Live processes (other than this one) whose environment has ROS_DOMAIN_ID=domain."""
    want = f"ROS_DOMAIN_ID={domain}".encode()
    found = []
    for proc in Path("/proc").iterdir():
        if not proc.name.isdigit() or int(proc.name) == os.getpid():
            continue
        try:
            env = (proc / "environ").read_bytes().split(b"\0")
            cmd = (proc / "cmdline").read_bytes().replace(b"\0", b" ").decode(errors="replace")
        except OSError:
            continue
        if want in env:
            found.append(f"{proc.name} {cmd}")
    return found


_FIFO_PROBE = [sys.executable, "-c", "import os\ntry:\n    os.sched_setscheduler(0, os.SCHED_FIFO, os.sched_param(10))\n"
                                     "except PermissionError:\n    print('refused')"]


def fifo_refused_under(prefix: list) -> bool:
    """Is SCHED_FIFO 10 refused (EPERM) to a process started under ``prefix``?"""
    run = subprocess.run(prefix + _FIFO_PROBE, capture_output=True, text=True)
    return run.returncode == 0 and run.stdout.strip() == "refused"


def fifo_permitted() -> bool:
    return not fifo_refused_under([])


def sched_fifo_refused_prefix() -> list | None:
    """A command prefix under which SCHED_FIFO is refused, or None if none is found.

    [] where it is refused already (a non-root user, a container without CAP_SYS_NICE); as
    root, setpriv without CAP_SYS_NICE in the bounding set (refused where root's
    RLIMIT_RTPRIO is 0, as here: nothing else grants it)."""
    if fifo_refused_under([]):
        return []
    setpriv = shutil.which("setpriv")
    if setpriv and fifo_refused_under([setpriv, "--bounding-set", "-sys_nice"]):
        return [setpriv, "--bounding-set", "-sys_nice"]
    return None
