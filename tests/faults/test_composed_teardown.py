"""The end of a composed run (hfv_bringup.composed.end_run) closes the bag whatever the DDS
events of its teardown: the race behind `--composed --realtime` bags left unclosed after a lost
controller (docs/faults.md), provoked in tests/faults/teardown_race.py. Events come for the
plant-like reader's handlers during each teardown: its deadline (its channel silent, every
5 ms) and its liveliness (its writer destroyed). The former teardown (remove and destroy the
nodes, then drain) died there (SIGSEGV, or InvalidHandle raised from the drain) within 5
rounds in each of 6 trials; no flight, no timing."""
import subprocess
import sys
from pathlib import Path

from faults.harness import bag_messages
from ros.support import require_ros, ros_env

HERE = Path(__file__).resolve().parent


def test_the_bag_is_closed_with_every_message_while_the_teardown_has_events_coming(tmp_path):
    require_ros()
    from faults.teardown_race import COMMANDS, ROUNDS, TOPIC

    run = subprocess.run([sys.executable, str(HERE / "teardown_race.py"), str(tmp_path)], env=ros_env(),
                         capture_output=True, text=True, timeout=120)
    assert run.returncode == 0, run.stderr
    for i in range(ROUNDS):
        bag = tmp_path / f"round_{i}"
        assert (bag / "metadata.yaml").exists(), run.stderr
        assert [m.step for m in bag_messages(bag)[TOPIC]] == list(range(COMMANDS))
