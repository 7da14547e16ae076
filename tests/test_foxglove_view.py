"""What the Foxglove bridge serves, without ROS: schemas decodable by an independent decoder,
derived signals against hand computation, and the layout in docs/foxglove against the contract."""
import json
import math
from pathlib import Path

import pytest

from hfv_tools.bag_io import TOPICS, fields_of, serialize
from hfv_tools.foxglove_view import (DERIVED, TOPIC_ADAPTIVE_ESTIMATE, TOPIC_TRACKING_ERROR, DerivedSignals, encode,
                                     ros2msg_schema)

LAYOUT = Path(__file__).resolve().parents[1] / "docs" / "foxglove" / "hfv-layout.json"
#: Message-path modifiers of Foxglove's Plot panel that the layout may use.
MODIFIERS = {"@rad2deg", "@sqrt", "@abs", "@negative"}


def _decode(msgtype: str, data: bytes):
    """mcap-ros2's decoder, built from the schema text alone."""
    from mcap.records import Schema
    from mcap_ros2.decoder import DecoderFactory

    schema = Schema(id=1, name=msgtype, encoding="ros2msg", data=ros2msg_schema(msgtype).encode())
    return DecoderFactory().decoder_for("cdr", schema)(data)


@pytest.mark.parametrize("topic", sorted(TOPICS))
def test_every_topic_decodes_with_its_schema_text_alone(topic):
    msgtype = TOPICS[topic]
    values = {}
    for name, typ in fields_of(msgtype):
        if typ.startswith("float"):
            values[name] = 1.0 + len(name) / 7
        elif typ.startswith("int"):
            values[name] = len(name) * 11
        elif typ == "string":
            values[name] = name[::-1]
        elif typ == "bool":
            values[name] = len(name) % 2 == 1
    msg = _decode(msgtype, serialize(topic, 1_230_000_000, values))
    stamp = msg.header.stamp if hasattr(msg, "header") else msg.clock
    assert (stamp.sec, stamp.nanosec) == (1, 230_000_000)
    assert {name: getattr(msg, name) for name in values} == values


def test_the_state_schema_names_its_dependencies_as_rosbag2_mcap_does():
    text = ros2msg_schema("hfv_msgs/msg/State")
    sections = text.split("=" * 80 + "\n")
    assert sections[0].startswith("std_msgs/Header header\nint64 step\nfloat64 velocity\n")
    assert {s.split("\n", 1)[0] for s in sections[1:]} == {"MSG: std_msgs/Header", "MSG: builtin_interfaces/Time"}


def _cdr(topic, step, **fields):
    return serialize(topic, step * 10_000_000, dict(step=step, **fields))


def test_tracking_error_is_state_minus_reference_at_the_same_step_in_either_order():
    d = DerivedSignals()
    assert d.reference(_cdr("/hfv/reference", 0, velocity=7846.4, altitude=85000.0)) is None
    e0 = d.state(_cdr("/hfv/state", 0, velocity=7846.5, altitude=84999.0), 0)
    assert e0["step"] == 0 and e0["header"] == {"stamp": {"sec": 0, "nsec": 0}}
    assert e0["velocity_error"] == 7846.5 - 7846.4 and e0["altitude_error"] == -1.0
    # a state before its reference (a late subscriber's first window): held until it comes
    assert d.state(_cdr("/hfv/state", 1, velocity=7850.0, altitude=85010.0), 10_000_000) is None
    e1 = d.reference(_cdr("/hfv/reference", 1, velocity=7848.0, altitude=85004.5))
    assert (e1["step"], e1["velocity_error"], e1["altitude_error"]) == (1, 2.0, 5.5)
    assert e1["header"] == {"stamp": {"sec": 0, "nsec": 10_000_000}}


def test_adaptive_estimates_of_a_step_once_both_commands_came():
    d = DerivedSignals()
    assert d.command("/hfv/altitude/command", _cdr("/hfv/altitude/command", 7, adaptive_estimate=4e-6), 7) is None
    a = d.command("/hfv/velocity/command", _cdr("/hfv/velocity/command", 7, adaptive_estimate=0.25), 7)
    assert (a["step"], a["phi_hat_velocity"], a["phi_hat_altitude"]) == (7, 0.25, 4e-6)
    assert a["weight_norm_velocity"] == 0.5 and a["weight_norm_altitude"] == pytest.approx(2e-3, rel=1e-15)
    b = d.command("/hfv/velocity/command", _cdr("/hfv/velocity/command", 8, adaptive_estimate=-1.0), 8)
    assert b is None  # the altitude command of step 8 has not come
    c = d.command("/hfv/altitude/command", _cdr("/hfv/altitude/command", 8, adaptive_estimate=0.0), 8)
    assert math.isnan(c["weight_norm_velocity"]) and json.loads(encode(c))["weight_norm_velocity"] is None


def _paths(node):
    """Every message path a panel config names (Plot series, RawMessages topic)."""
    if isinstance(node, dict):
        for key, value in node.items():
            if key in ("value", "topicPath") and isinstance(value, str):
                yield value
            else:
                yield from _paths(value)
    elif isinstance(node, list):
        for item in node:
            yield from _paths(item)


def _leaves(tree):
    if isinstance(tree, str):
        return [tree]
    return _leaves(tree["first"]) + _leaves(tree["second"])


def test_the_layout_is_valid_and_names_only_topics_and_fields_that_exist():
    layout = json.loads(LAYOUT.read_text())
    assert set(_leaves(layout["layout"])) == set(layout["configById"])  # every panel placed, none missing
    fields = {topic: {name for name, _ in fields_of(msgtype)} for topic, msgtype in TOPICS.items()}
    fields.update({topic: set(schema["properties"]) for topic, schema in DERIVED.items()})
    named = set()
    for path in _paths(layout["configById"]):
        topic, _, rest = path.partition(".")
        assert topic in fields, f"{path}: {topic} is not a topic of the contract nor a derived channel"
        parts = rest.split(".") if rest else []
        while parts and parts[-1] in MODIFIERS:
            parts.pop()
        assert len(parts) <= 1 and (not parts or parts[0] in fields[topic]), f"{path}: no such field"
        named.add(topic)
    # the panels of Figs. 3-8 and the events: every data topic and both derived channels
    assert named == set(TOPICS) - {"/clock"} | {TOPIC_TRACKING_ERROR, TOPIC_ADAPTIVE_ESTIMATE}
    titles = " ".join(c.get("foxglovePanelTitle", "") for c in layout["configById"].values())
    for fig in range(3, 9):
        assert f"Fig. {fig}" in titles
