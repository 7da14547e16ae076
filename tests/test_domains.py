"""hfv_bringup.domains: a new graph never picks a domain that a Fast DDS participant on this
machine uses, over shared memory (port files) or over UDP only (the graph's own transport,
hfv_bringup.processes.FASTDDS_PROFILE, which leaves no port files)."""
import socket
import subprocess
import sys

from hfv_bringup import domains
from hfv_bringup.processes import child_env
from ros.support import require_ros

#: a participant of the domain in the environment, up until its stdin closes
PARTICIPANT = ("import sys, rclpy\nrclpy.init()\nnode = rclpy.create_node('domain_probe')\n"
               "print('UP', flush=True)\nsys.stdin.read()\n")


def free_domain() -> int:
    return domains.pick_domain(None)


def test_a_bound_rtps_port_marks_its_domain_taken():
    d = free_domain()
    with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as s:
        # a participant's unicast metatraffic port, participant id 3: 7400 + 250 d + 10 + 2*3
        s.bind(("127.0.0.1", domains.PORT_BASE + domains.DOMAIN_GAIN * d + 16))
        assert d in domains.domains_in_use()
        assert all(domains.pick_domain(None) != d for _ in range(300))
    assert d not in domains.domains_in_use()


def test_ports_between_the_multicast_and_the_unicast_ones_are_no_participant():
    d = free_domain()
    with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as s:
        s.bind(("127.0.0.1", domains.PORT_BASE + domains.DOMAIN_GAIN * d + 5))
        assert d not in domains.domains_in_use()


def test_a_node_on_the_graphs_udp_only_transport_is_seen(tmp_path):
    require_ros()
    d = free_domain()
    p = subprocess.Popen([sys.executable, "-c", PARTICIPANT], env=child_env(d, tmp_path), stdin=subprocess.PIPE,
                         stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        assert p.stdout.readline().strip() == "UP", p.stderr.read()
        assert not [f for f, domain in domains.port_files().items() if domain == d]  # no shared memory
        assert d in domains.domains_in_use()
    finally:
        p.communicate(timeout=30)
