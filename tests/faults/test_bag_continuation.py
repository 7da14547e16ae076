"""A bag continued after its recorder died (hfv_tools.bag_continuation), without ROS: a
writer abandoned after a flush leaves exactly what a SIGKILL leaves (no footer, no
metadata.yaml); the continuation recovers it, drops resent duplicates, and the result is
one bag of several files that reads as if one recorder had written it all."""
import yaml

from hfv_tools.bag_continuation import Continuation, disk_index, made_by, message_key
from hfv_tools.bag_io import BagWriter, open_bag, serialize

DT_NS = 10_000_000
META = {"scenario": "continuation", "rate": 100.0}


def _state(k):
    return serialize("/hfv/state", k * DT_NS, {"step": k, "velocity": 7846.0 + k})


def _killed(bag, steps):
    """A bag whose writer stopped (as if SIGKILLed) right after a flush."""
    w = BagWriter(bag, META).open()
    for k in steps:
        w.write_raw("/hfv/state", k * DT_NS, _state(k))
    w.flush()
    return w  # never closed


def _continue(bag, steps):
    """A continuing writer as the recorder runs it: every resent message checked against the disk."""
    cont = Continuation(bag)
    part = cont.prepare()
    on_disk, last = disk_index(bag)
    w = BagWriter(part, META).open()
    dropped = 0
    for k in steps:
        key = message_key("/hfv/state", _state(k))
        if on_disk[key]:
            on_disk[key] -= 1
            dropped += 1
            continue
        w.write_raw("/hfv/state", k * DT_NS, _state(k))
    return cont, w, dropped, last


def _steps(bag):
    with open_bag(bag) as b:
        return [m.step for _, _, m in b.messages(["/hfv/state"])], b.counts, b.metadata


def test_a_killed_bag_is_recovered_in_place_and_continued_without_duplicates(tmp_path):
    bag = tmp_path / "run"
    _killed(bag, range(300))
    assert not (bag / "metadata.yaml").exists()
    cont, w, dropped, last = _continue(bag, range(250, 600))  # the history overlaps what is on disk
    assert cont.recovered == ["run_1.mcap"] and last["/hfv/state"] == 299 * DT_NS
    steps, counts, _ = _steps(bag)  # readable as it is, before the new part is closed
    assert steps == list(range(300))
    w.close()
    cont.merge()
    steps, counts, meta = _steps(bag)
    assert dropped == 50
    assert steps == list(range(600)) and counts["/hfv/state"] == 600
    assert meta["scenario"] == "continuation" and "recovered_from" not in meta
    info = yaml.safe_load((bag / "metadata.yaml").read_text())["rosbag2_bagfile_information"]
    assert info["relative_file_paths"] == ["run_1.mcap", "run_2.mcap"]
    assert made_by(info) == ["recovered", "continuation"]
    assert info["message_count"] == 600
    assert info["starting_time"]["nanoseconds_since_epoch"] == 0 and info["duration"]["nanoseconds"] == 599 * DT_NS
    assert sorted(p.name for p in bag.iterdir()) == ["metadata.yaml", "run_1.mcap", "run_2.mcap"]


def test_a_closed_bag_and_a_killed_continuation_are_continued_too(tmp_path):
    bag = tmp_path / "run"
    with BagWriter(bag, META) as w:  # closed cleanly (e.g. a recorder that failed in a callback)
        for k in range(100):
            w.write_raw("/hfv/state", k * DT_NS, _state(k))
    cont, w, dropped, _ = _continue(bag, range(100, 200))
    assert cont.recovered == [] and dropped == 0
    w.flush()  # this continuation dies too
    cont, w, dropped, _ = _continue(bag, range(150, 300))
    assert cont.recovered == ["run_1.mcap"] and dropped == 50
    w.close()
    cont.merge()
    steps, counts, _ = _steps(bag)
    assert steps == list(range(300)) and counts["/hfv/state"] == 300
    info = yaml.safe_load((bag / "metadata.yaml").read_text())["rosbag2_bagfile_information"]
    assert made_by(info) == ["recorder", "recovered", "continuation"]
    assert info["relative_file_paths"][0] == "run.mcap"


def test_identical_messages_are_dropped_once_per_copy_on_disk(tmp_path):
    bag = tmp_path / "run"
    _killed(bag, [0, 1, 1, 2])  # step 1 twice on disk
    cont, w, dropped, _ = _continue(bag, [1, 1, 1, 2, 3])  # three copies resent: one is new
    w.close()
    cont.merge()
    assert dropped == 3
    assert _steps(bag)[0] == [0, 1, 1, 1, 2, 3]
