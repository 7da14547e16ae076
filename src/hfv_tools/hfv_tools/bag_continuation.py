"""Continuing a bag after its recorder died: one rosbag2 bag made of several MCAP files.

A restarted recorder must neither lose the bag its predecessor wrote nor need
recover_bag.py afterwards. So, before it records anything (``prepare``):

1. every MCAP file of the bag directory that metadata.yaml does not list (the file of a
   SIGKILLed recorder: no footer) is recovered (hfv_tools.recover: every complete chunk)
   into a valid file of the bag, and so is the part file of a continuation that was itself
   killed;
2. metadata.yaml is rewritten to list every file (``relative_file_paths``, ``files``,
   summed counts): from here on the bag is complete and readable as it is;
3. ``disk_index`` counts what is on disk by (topic, digest of the CDR bytes).

The new recorder writes its own part (a BagWriter bag in a hidden ``.part-N`` directory of
the bag) and ``merge`` moves that file into the bag and lists it once it is closed. The
messages it missed come from the publishers' TRANSIENT_LOCAL history (node_runtime.DATA_QOS):
resent byte for byte, so a message whose (topic, digest) is on disk already is dropped, once
per copy on disk (a multiset: two identical messages on disk drop two resent ones, no more).
Pure Python, no rclpy.
"""
from __future__ import annotations

import collections
import hashlib
import json
import shutil
from pathlib import Path

import yaml

from .bag_io import BagError, open_bag
from .recover import recover

PART_PREFIX = ".part-"
CONTINUED_KEY = "hfv_continued"  # custom_data: JSON list of the files and how each was made


def _info(bag: Path) -> dict | None:
    meta = bag / "metadata.yaml"
    if not meta.exists():
        return None
    return yaml.safe_load(meta.read_text())["rosbag2_bagfile_information"]


def _write_info(bag: Path, info: dict) -> None:
    tmp = bag / "metadata.yaml.tmp"
    tmp.write_text(yaml.safe_dump({"rosbag2_bagfile_information": info}, default_flow_style=False))
    tmp.replace(bag / "metadata.yaml")


def merged_info(parts: list[tuple[dict, list[str]]]) -> dict:
    """One metadata dict for a bag of several files, from (metadata, how each of its files
    was made) of each piece (a piece may list several files already).

    Counts are summed per topic, the time span is the union; custom_data is the first
    piece's (the run's metadata) with CONTINUED_KEY listing each file and how it was made.
    """
    first = parts[0][0]
    files, sources, topics = [], [], {}
    for info, made_by in parts:
        files += info["files"]
        sources += made_by
        for entry in info["topics_with_message_count"]:
            name = entry["topic_metadata"]["name"]
            topics.setdefault(name, {"topic_metadata": entry["topic_metadata"], "message_count": 0})
            topics[name]["message_count"] += entry["message_count"]
    counted = [f for f in files if f["message_count"]]
    start = min((f["starting_time"]["nanoseconds_since_epoch"] for f in counted), default=0)
    end = max((f["starting_time"]["nanoseconds_since_epoch"] + f["duration"]["nanoseconds"] for f in counted),
              default=0)
    custom = {k: v for k, v in (first.get("custom_data") or {}).items() if k not in ("recovered_from", CONTINUED_KEY)}
    custom[CONTINUED_KEY] = json.dumps([{"file": f["path"], "made_by": s} for f, s in zip(files, sources)])
    return dict(first, relative_file_paths=[f["path"] for f in files], files=files,
                message_count=sum(f["message_count"] for f in files),
                starting_time={"nanoseconds_since_epoch": start}, duration={"nanoseconds": max(0, end - start)},
                topics_with_message_count=list(topics.values()), custom_data=custom)


def made_by(info: dict) -> list[str]:
    """How each file of a bag came to be: 'recorder', 'recovered' or 'continuation'."""
    text = (info.get("custom_data") or {}).get(CONTINUED_KEY)
    if text:
        return [entry["made_by"] for entry in json.loads(text)]
    return ["recorder"] * len(info["relative_file_paths"])


def _adopt(bag: Path, part_dir: Path, name: str) -> dict:
    """Move the one MCAP file of a closed part bag into ``bag`` as ``name``: its metadata."""
    info = _info(part_dir)
    (part_dir / info["relative_file_paths"][0]).replace(bag / name)
    for f in info["files"]:
        f["path"] = name
    info["relative_file_paths"] = [name]
    shutil.rmtree(part_dir)
    return info


def _next_name(bag: Path) -> str:
    i = 1
    while (bag / f"{bag.name}_{i}.mcap").exists():
        i += 1
    return f"{bag.name}_{i}.mcap"


class Continuation:
    """The bookkeeping of one continuing recorder (see the module docstring)."""

    def __init__(self, bag):
        self.bag = Path(bag)
        self.part_dir = None
        self.recovered = []  # names of the files rebuilt from cut ones

    def prepare(self) -> Path:
        """Make the bag complete as it is (recovering cut files); the directory for the new part."""
        bag = self.bag
        if not bag.is_dir():
            raise BagError(bag, "no bag to continue (not a directory)")
        info = _info(bag)
        listed = set(info["relative_file_paths"]) if info else set()
        parts = [(info, made_by(info))] if info else []
        cut = sorted(p for p in bag.glob("*.mcap") if p.name not in listed)
        for part in sorted(bag.glob(PART_PREFIX + "*")):
            if (part / "metadata.yaml").exists():  # a continuation closed but not merged
                parts.append((_adopt(bag, part, _next_name(bag)), ["continuation"]))
            else:
                cut += sorted(part.glob("*.mcap"))
        for mcap in cut:
            tmp = bag / ".recovering"
            shutil.rmtree(tmp, ignore_errors=True)
            recover(mcap, tmp)
            name = _next_name(bag)
            parts.append((_adopt(bag, tmp, name), ["recovered"]))
            self.recovered.append(name)
            mcap.unlink()
        for part in bag.glob(PART_PREFIX + "*"):
            shutil.rmtree(part)
        if len(parts) > 1 or self.recovered:
            _write_info(bag, merged_info(parts))
        n = 1
        while (bag / f"{PART_PREFIX}{n}").exists():
            n += 1
        self.part_dir = bag / f"{PART_PREFIX}{n}"
        return self.part_dir

    def merge(self) -> None:
        """After the new part's writer has closed: move its file into the bag and list it."""
        info = _info(self.bag)
        part = (_adopt(self.bag, self.part_dir, _next_name(self.bag)), ["continuation"])
        _write_info(self.bag, merged_info(([(info, made_by(info))] if info else []) + [part]))


def disk_index(bag) -> tuple[collections.Counter, dict]:
    """(topic, digest of the CDR bytes) -> copies in the bag's files; topic -> its last stamp (ns)."""
    index, last = collections.Counter(), {}
    if _info(Path(bag)) is None:
        return index, last
    with open_bag(bag) as reader:
        for topic, t_ns, data in reader.raw():
            index[message_key(topic, data)] += 1
            last[topic] = max(t_ns, last.get(topic, 0))
    return index, last


def message_key(topic: str, data) -> tuple:
    """The key a resent message is recognised by: its topic and a digest of its CDR bytes."""
    return topic, hashlib.blake2b(bytes(data), digest_size=16).digest()
