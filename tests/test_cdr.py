"""hfv_runtime.cdr.FlatReader reads every field of every hfv message as rclpy's own
deserialization does (its C typesupport), whatever the strings' lengths, in either byte order
(big-endian bytes from rosbags' serializer); a message that is not flat is refused."""
import random
from operator import attrgetter

import pytest

from ros.support import require_ros

MESSAGES = ("State", "Reference", "VelocityCommand", "AltitudeCommand", "Event")


def _fill(msg, rng, prefix=""):
    """Random values in every primitive and string field of ``msg`` (nested messages too)."""
    from hfv_runtime.cdr import PRIMITIVES
    for name, typ in msg.get_fields_and_field_types().items():
        if typ == "double":
            setattr(msg, name, rng.choice([rng.uniform(-1e6, 1e6), float("nan"), -0.0, float("inf")]))
        elif typ == "boolean":
            setattr(msg, name, rng.random() < 0.5)
        elif typ == "string":
            setattr(msg, name, "".join(rng.choice("abcxyz_") for _ in range(rng.randint(0, 9))))
        elif typ in ("int64", "int32"):
            setattr(msg, name, rng.randint(-2 ** 31, 2 ** 31 - 1))
        elif typ == "uint32":
            setattr(msg, name, rng.randint(0, 2 ** 32 - 1))
        elif typ in PRIMITIVES:
            raise AssertionError(f"test has no values for {typ}")
        else:
            _fill(getattr(msg, name), rng)


def _values(msg, names):
    return tuple(attrgetter(dotted)(msg) for dotted in names)


def _same(a, b):
    return len(a) == len(b) and all(x == y or (x != x and y != y) for x, y in zip(a, b)) and \
        all(type(x) is type(y) for x, y in zip(a, b))


def test_every_message_reads_as_rclpy_deserializes_it():
    require_ros()
    import hfv_msgs.msg as msgs
    from rclpy.serialization import deserialize_message, serialize_message
    from hfv_runtime.cdr import FlatReader
    rng = random.Random(7)
    for name in MESSAGES:
        cls = getattr(msgs, name)
        reader = FlatReader(cls)
        assert reader.names[:3] == ("header.stamp.sec", "header.stamp.nanosec", "header.frame_id")
        for _ in range(30):
            msg = cls()
            _fill(msg, rng)
            data = serialize_message(msg)
            got = reader.read(data)
            assert _same(got, _values(deserialize_message(data, cls), reader.names)), name
        assert reader.read(data)[reader.index("header.frame_id")] == msg.header.frame_id


def test_big_endian_bytes_read_the_same():
    require_ros()
    import hfv_msgs.msg as msgs
    from rclpy.serialization import deserialize_message, serialize_message
    from hfv_runtime.cdr import FlatReader
    from hfv_tools.bag_io import typestore
    store = typestore()
    rng = random.Random(3)
    for name in ("State", "Event"):
        cls = getattr(msgs, name)
        msg = cls()
        _fill(msg, rng)
        little = serialize_message(msg)
        big = bytes(store.serialize_cdr(store.deserialize_cdr(little, f"hfv_msgs/msg/{name}"),
                                        f"hfv_msgs/msg/{name}", little_endian=False))
        assert big[1] & 1 == 0 and big != little
        reader = FlatReader(cls)
        assert _same(reader.read(big), _values(deserialize_message(little, cls), reader.names))


def test_a_message_that_is_not_flat_is_refused():
    require_ros()
    from std_msgs.msg import Float64MultiArray
    from hfv_runtime.cdr import FlatReader
    with pytest.raises(ValueError, match="MultiArrayLayout.dim is a sequence<std_msgs/MultiArrayDimension>"):
        FlatReader(Float64MultiArray)
