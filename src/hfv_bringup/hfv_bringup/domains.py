"""ROS domains and run files: two graphs on one machine never share a domain, and other
tools (swap_controller.py) find a running graph by its run file."""
from __future__ import annotations

import fcntl
import json
import os
import random
import re
import time
from pathlib import Path

from .errors import GraphError

#: The checkout this module runs from (src/hfv_bringup/hfv_bringup/domains.py), or None when
#: it runs installed (e.g. ros2_ws/install/hfv_bringup/...): the children then import the
#: installed packages, and run files go to $ROS_HOME/hfv_graphs (default ~/.ros/hfv_graphs).
#: HFV_GRAPHS_DIR overrides either: a registry of one's own (tests that need to be the only
#: graph swap_controller sees while other tests fly graphs beside them).
_CHECKOUT = Path(__file__).resolve().parents[3]
REPO = _CHECKOUT if (_CHECKOUT / "scripts" / "_bootstrap.py").is_file() else None
GRAPHS_DIR = (Path(os.environ["HFV_GRAPHS_DIR"]) if os.environ.get("HFV_GRAPHS_DIR")
              else REPO / "ros2_ws" / "graphs" if REPO is not None
              else Path(os.environ.get("ROS_HOME") or Path.home() / ".ros") / "hfv_graphs")
MAX_DOMAIN = 232  # Fast DDS: "Calculated port number is too high" above


def _live(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:
        return True
    return True


def active_graphs() -> list:
    """Run files of graphs that are still running (stale ones are removed)."""
    out = []
    for path in sorted(GRAPHS_DIR.glob("*.json")):
        try:
            info = json.loads(path.read_text())
        except (OSError, ValueError):
            continue
        if _live(int(info.get("pid", -1))):
            out.append(info)
        else:
            path.unlink(missing_ok=True)
    return out


#: RTPS well-known ports (DDS-RTPS 9.6.1.1): 7400 + 250*domain + 0/1 (multicast), + 10/11 + 2*id
#: (a participant's unicast ports)
PORT_BASE, DOMAIN_GAIN = 7400, 250


def domain_of_port(port: int) -> int:
    """The domain whose block of RTPS ports holds ``port`` (UDP, and Fast DDS's shared-memory
    port files, which are numbered alike)."""
    return (port - PORT_BASE) // DOMAIN_GAIN


def port_files() -> dict:
    """/dev/shm path -> domain of the Fast DDS port files there (domain_of_port)."""
    out = {}
    for name in os.listdir("/dev/shm") if os.path.isdir("/dev/shm") else []:
        m = re.fullmatch(r"(?:sem\.)?fastrtps_port(\d+)(?:_el|_mutex)?", name)
        if m:
            out[f"/dev/shm/{name}"] = domain_of_port(int(m.group(1)))
    return out


def _domains_on_udp() -> set:
    """Domains whose RTPS ports some socket here has bound (/proc/net/udp*): the graph's nodes
    talk UDP only (processes.FASTDDS_PROFILE) and leave no port files in /dev/shm. Fast DDS's
    ephemeral sending sockets may mark a domain or two taken that is free: only fewer choices."""
    out = set()
    for table in ("/proc/net/udp", "/proc/net/udp6"):
        try:
            lines = Path(table).read_text().splitlines()[1:]
        except OSError:
            continue
        for line in lines:
            port = int(line.split()[1].rsplit(":", 1)[1], 16)
            offset = (port - PORT_BASE) % DOMAIN_GAIN
            if port >= PORT_BASE and (offset < 2 or offset >= 10):
                out.add(domain_of_port(port))
    return out


def domains_in_use() -> set:
    """Domains with a Fast DDS participant on this machine: port files in /dev/shm (shared
    memory), bound RTPS ports (UDP)."""
    return set(port_files().values()) | _domains_on_udp()


def pick_domain(requested: int | None) -> int:
    """The requested domain, or a random one used by no graph and no Fast DDS participant here."""
    if requested is not None:
        if not 1 <= requested <= MAX_DOMAIN:
            raise GraphError(f"--domain must be in 1..{MAX_DOMAIN}, got {requested}")
        return requested
    env_domain = os.environ.get("ROS_DOMAIN_ID", "")
    taken = {int(g["domain"]) for g in active_graphs()} | domains_in_use()
    if env_domain.isdigit():
        taken.add(int(env_domain))
    free = [d for d in range(1, MAX_DOMAIN + 1) if d not in taken]
    if not free:
        raise GraphError("no free ROS domain in 1..232: pass --domain")
    return random.choice(free)


class RunFile:
    """ros2_ws/graphs/<pid>.json, written under a lock so two graphs never share a domain."""

    def __init__(self, requested_domain: int | None, info: dict):
        GRAPHS_DIR.mkdir(parents=True, exist_ok=True)
        with (GRAPHS_DIR / ".lock").open("w") as lock:
            fcntl.flock(lock, fcntl.LOCK_EX)
            self.domain = pick_domain(requested_domain)
            clash = [g for g in active_graphs() if int(g["domain"]) == self.domain]
            if clash:
                raise GraphError(f"domain {self.domain} is used by the graph of pid {clash[0]['pid']}")
            self.path = GRAPHS_DIR / f"{os.getpid()}.json"
            self.info = dict(info, domain=self.domain, pid=os.getpid(), started=time.time())
            self.path.write_text(json.dumps(self.info, indent=1))

    def remove(self):
        self.path.unlink(missing_ok=True)
