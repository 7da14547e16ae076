"""bag_io: round trips, metadata, clean close on every way out, third-party readers, errors."""
import hashlib
import importlib.util
import random
import shutil
from operator import attrgetter
from pathlib import Path

import pytest
from rosbags.rosbag2 import Writer
from rosbags.typesys import Stores, get_typestore

from hfv_tools import bag_io
from hfv_tools.bag_io import TOPICS, BagError, BagWriter, open_bag

META = {"scenario": "step_v100_h2000", "laws": {"velocity": "hb", "altitude": "tbc"},
        "swaps": [{"t": 60.0, "channel": "velocity", "to": "tbc"}], "seed": 42, "uncertainty_start": 50.0}


def _random_fields(msgtype: str, rng: random.Random) -> dict:
    fields = {}
    for name, typ in bag_io.fields_of(msgtype):
        if typ == "string":
            fields[name] = "x" * rng.randint(0, 9)
        elif typ == "bool":
            fields[name] = rng.random() < 0.5
        elif typ.startswith("float"):
            fields[name] = rng.uniform(-1e4, 1e4)
        elif typ.startswith("int"):
            fields[name] = rng.randint(-10**6, 10**6)
    return fields


def _as_dict(msg) -> dict:
    return {name: getattr(msg, name) for name, typ in bag_io.fields_of(msg.__msgtype__) if "/" not in typ}


def _tree_hash(path: Path) -> str:
    h = hashlib.sha256()
    for f in sorted(path.rglob("*")):
        if f.is_file():
            h.update(str(f.relative_to(path)).encode() + f.read_bytes())
    return h.hexdigest()


def _write_sample(path, storage="mcap", n=20, seed=1):
    rng = random.Random(seed)
    written = []
    with BagWriter(path, META, storage=storage) as writer:
        for k in range(n):
            for topic, msgtype in TOPICS.items():
                fields = _random_fields(msgtype, rng)
                t_ns = k * 10_000_000 + 1
                writer.write(topic, t_ns, fields)
                written.append((topic, t_ns, fields))
    return written


@pytest.mark.parametrize("storage", ["mcap", "sqlite3"])
def test_round_trip_every_type(tmp_path, storage):
    written = _write_sample(tmp_path / "bag", storage)
    with open_bag(tmp_path / "bag") as reader:
        assert reader.counts == {topic: 20 for topic in TOPICS}
        got = list(reader.messages())
    assert len(got) == len(written)
    by_key = {(topic, t): _as_dict(msg) for topic, t, msg in got}
    for topic, t_ns, fields in written:
        assert by_key[(topic, t_ns)] == fields
    assert all(bag_io.stamp_ns(msg) == t for _, t, msg in got)
    times = [t for _, t, _ in got]
    assert times == sorted(times)


def test_metadata_and_defaults(tmp_path):
    with BagWriter(tmp_path / "bag", META) as writer:
        writer.write("/hfv/state", 5, {"velocity": 7846.0})
        writer.write("/clock", 5)
    meta = bag_io.read_metadata(tmp_path / "bag")
    assert {k: meta[k] for k in META} == META
    assert meta["package_version"] and "git_revision" in meta
    with open_bag(tmp_path / "bag") as reader:
        (_, _, state), (_, _, clock) = sorted(reader.messages(), key=lambda m: m[0] != "/hfv/state")
    assert state.velocity == 7846.0 and state.altitude == 0.0 and state.throttle_clipped is False
    assert state.header.frame_id == "" and clock.clock.nanosec == 5


def test_unknown_field_and_topic(tmp_path):
    with BagWriter(tmp_path / "bag", {}) as writer:
        with pytest.raises(ValueError, match="hfv_msgs/msg/State has no field.*velocty"):
            writer.write("/hfv/state", 0, {"velocty": 1.0})
        with pytest.raises(ValueError, match="unknown topic"):
            writer.write("/hfv/nope", 0, {})
    with pytest.raises(ValueError, match="storage"):
        BagWriter(tmp_path / "b2", {}, storage="rosbag1")


@pytest.mark.parametrize("storage", ["mcap", "sqlite3"])
@pytest.mark.parametrize("exc", [KeyboardInterrupt, RuntimeError])
def test_closed_on_interrupt_or_exception(tmp_path, storage, exc):
    bag = tmp_path / "bag"
    with pytest.raises(exc):
        with BagWriter(bag, META, storage=storage) as writer:
            for k in range(100):
                writer.write("/hfv/state", k, {"step": k})
            raise exc()
    with open_bag(bag) as reader:
        assert [m.step for _, _, m in reader.messages()] == list(range(100))
        assert reader.metadata["seed"] == 42


def test_third_party_mcap_readers(tmp_path):
    from mcap.reader import make_reader
    from mcap_ros2.decoder import DecoderFactory

    written = _write_sample(tmp_path / "bag", n=5)
    expected = {(topic, t): fields for topic, t, fields in written}
    with open(tmp_path / "bag" / "bag.mcap", "rb") as f:
        reader = make_reader(f, decoder_factories=[DecoderFactory()])
        assert reader.get_summary().statistics.message_count == len(written)
        n = 0
        for schema, channel, message, decoded in reader.iter_decoded_messages():
            assert schema.name == TOPICS[channel.topic] and schema.encoding == "ros2msg"
            fields = expected[(channel.topic, message.log_time)]
            assert {k: getattr(decoded, k) for k in fields} == fields
            n += 1
        assert n == len(written)


def test_field_reader_matches_full_decoding(tmp_path):
    rng = random.Random(3)
    store = bag_io.typestore()
    for topic, msgtype in TOPICS.items():
        names = [n for n, _ in bag_io._flatten(store, msgtype)]
        reader = bag_io.FieldReader(msgtype, names)
        for _ in range(40):  # strings of every length mod 8 shift the later fields' alignment
            fields = _random_fields(msgtype, rng)
            t_ns = rng.randint(0, 10**12)
            data = bag_io.serialize(topic, t_ns, fields)
            msg = store.deserialize_cdr(data, msgtype)
            values = dict(zip(names, reader.read(data)))
            for name in names:
                assert values[name] == attrgetter(name)(msg), (msgtype, name)
    with pytest.raises(ValueError, match="no field"):
        bag_io.FieldReader("hfv_msgs/msg/State", ["speed"])


def test_field_reader_reads_any_choice_of_fields_in_any_order_and_either_endianness():
    """Subsets (strings among them or skipped), reordered, repeated; little- and big-endian
    CDR (the encapsulation header's byte 1 tells): against rosbags' decoder."""
    rng = random.Random(11)
    store = bag_io.typestore()
    for topic, msgtype in TOPICS.items():
        declared = [n for n, _ in bag_io._flatten(store, msgtype)]
        for _ in range(20):
            names = rng.sample(declared, rng.randint(1, len(declared)))
            names += rng.sample(names, min(len(names), rng.randint(0, 2)))
            reader = bag_io.FieldReader(msgtype, names)
            msg = store.deserialize_cdr(bag_io.serialize(topic, rng.randint(0, 10**12), _random_fields(msgtype, rng)),
                                        msgtype)
            want = [attrgetter(name)(msg) for name in names]
            for little in (True, False):
                data = bytes(store.serialize_cdr(msg, msgtype, little_endian=little))
                assert list(reader.read(data)) == want, (msgtype, names, little)
    with pytest.raises(ValueError, match="at least one field"):
        bag_io.FieldReader("hfv_msgs/msg/State", [])


@pytest.mark.skipif(importlib.util.find_spec("hfv_msgs") is None, reason="hfv_msgs (rosidl) not built/sourced")
def test_rclpy_cdr_decodes_with_our_types():
    from rclpy.serialization import deserialize_message, serialize_message
    import hfv_msgs.msg as msgs

    msg = msgs.VelocityCommand(step=12, throttle=0.25, law="tbc", saturated=True, tracking_error=-3.5)
    msg.header.stamp.sec, msg.header.stamp.nanosec = 3, 70
    data = serialize_message(msg)
    ours = bag_io.typestore().deserialize_cdr(data, "hfv_msgs/msg/VelocityCommand")
    assert (ours.step, ours.throttle, ours.law, ours.saturated, ours.tracking_error) == (12, 0.25, "tbc", True, -3.5)
    back = deserialize_message(bag_io.serialize("/hfv/velocity/command", 3_000_000_070,
                                                {"step": 12, "law": "tbc"}), msgs.VelocityCommand)
    assert back.law == "tbc" and back.header.stamp.nanosec == 70


def test_missing_foreign_truncated_and_unchanged(tmp_path):
    with pytest.raises(BagError, match="does not exist") as err:
        open_bag(tmp_path / "absent")
    assert str(tmp_path / "absent") in str(err.value) and "\n" not in str(err.value)

    foreign = tmp_path / "foreign"
    store = get_typestore(Stores.ROS2_JAZZY)
    with Writer(foreign, version=8) as writer:
        conn = writer.add_connection("/chatter", "std_msgs/msg/String", typestore=store)
        writer.write(conn, 1, store.serialize_cdr(store.types["std_msgs/msg/String"](data="hi"), "std_msgs/msg/String"))
    with pytest.raises(BagError, match=r"not an hfv bag.*/chatter"):
        open_bag(foreign)

    _write_sample(tmp_path / "good", n=400)
    truncated = tmp_path / "truncated"
    shutil.copytree(tmp_path / "good", truncated)
    mcap = truncated / "good.mcap"
    mcap.write_bytes(mcap.read_bytes()[: mcap.stat().st_size // 2])
    before = _tree_hash(truncated)
    with pytest.raises(BagError, match="unreadable bag") as err:
        with open_bag(truncated) as reader:
            list(reader.messages())
    assert "\n" not in str(err.value)
    assert _tree_hash(truncated) == before

    (tmp_path / "notabag").mkdir()
    with pytest.raises(BagError, match="no metadata.yaml"):
        open_bag(tmp_path / "notabag")


def test_sqlite3_bag_unchanged_after_read(tmp_path):
    _write_sample(tmp_path / "bag", "sqlite3", n=30)
    before = _tree_hash(tmp_path / "bag")
    with open_bag(tmp_path / "bag") as reader:
        assert len(list(reader.messages(["/hfv/state"]))) == 30
    assert _tree_hash(tmp_path / "bag") == before


def test_msg_dir_finds_the_definitions():
    assert (bag_io.msg_dir() / "State.msg").is_file()


def test_cdr_stamp_without_decoding():
    for topic in TOPICS:
        assert bag_io.cdr_stamp_ns(bag_io.serialize(topic, 12_345_678_901, {})) == 12_345_678_901
    big_endian = b"\x00\x00\x00\x00" + (3).to_bytes(4, "big") + (7).to_bytes(4, "big")
    assert bag_io.cdr_stamp_ns(big_endian) == 3_000_000_007


def test_chunk_scan_matches_rosbags_order(tmp_path):
    """The plain chunk scan gives exactly rosbags' sequence; overlapping chunks fall back."""
    rng = random.Random(9)
    for name, jitter in (("ordered", 0), ("late", 30)):
        path = tmp_path / name
        with BagWriter(path, {}) as writer:
            for k in range(400):
                t = 1000 + k * 10 - (rng.randint(0, jitter) if k % 7 == 0 else 0)  # a few late ones
                writer.write("/hfv/state" if k % 2 else "/hfv/reference", t, {"step": k})
                if k % 50 == 49:
                    writer.flush()
        with open_bag(path) as reader:
            assert (reader._plain_mcap_chunks() is None) == (jitter > 0)
            ours = [(topic, t, bytes(d)) for topic, t, d in reader.raw()]
            theirs = [(c.topic, t, bytes(d)) for c, t, d in
                      reader._reader.messages(connections=list(reader.connections.values()))]
        assert ours == theirs
        assert [t for _, t, _ in ours] == sorted(t for _, t, _ in ours)


def test_metadata_records_the_qos_the_graph_offers(tmp_path):
    """metadata.yaml's offered_qos_profiles: what `ros2 bag play` offers again."""
    import yaml

    from hfv_tools.bag_io import BagWriter

    with BagWriter(tmp_path / "bag", {}) as w:
        w.write("/hfv/state", 0, {"step": 0})
    info = yaml.safe_load((tmp_path / "bag" / "metadata.yaml").read_text())["rosbag2_bagfile_information"]
    offered = {t["topic_metadata"]["name"]: yaml.safe_load(t["topic_metadata"]["offered_qos_profiles"])[0]
               for t in info["topics_with_message_count"]}
    # rosbag2's enum numbers (rmw_qos_*_policy_e): reliability 1 reliable, durability 1 transient
    # local / 2 volatile, history 1 keep last
    assert offered["/hfv/reference"]["durability"] == 1 and offered["/hfv/reference"]["reliability"] == 1
    assert offered["/clock"]["reliability"] == 1 and offered["/clock"]["durability"] == 1
    assert all(q["history"] == 1 and q["depth"] == 10000 for q in offered.values())
    # every topic TRANSIENT_LOCAL: a restarted recorder is resent what it missed (bag_continuation)
    assert all(q["durability"] == 1 for q in offered.values())
