"""The fields of a flat message straight from its CDR bytes: one reader for the controllers
(an rclpy raw subscription) and for the bags (hfv_tools.bag_io.FieldReader).

A subscription that takes messages lets rclpy build a Python message object per sample: its
C conversion runs the class's constructor and a property setter per field (a State: 14 us
on this machine, per reader and step). A controller needs the numbers only, so it takes the
serialized bytes and ``FlatReader`` unpacks every field with one precompiled struct. The
layout comes from the message class itself (``get_fields_and_field_types``, nested message
types resolved through their packages), or for a bag from its typestore (rosbags, no
rclpy), so the contract stays written once, in the .msg.

CDR (XCDR1, as Fast DDS writes it): a 4-byte encapsulation header whose byte 1 tells the
endianness, then the fields in declaration order, each aligned to its own size counted from
the end of that header; a string is a uint32 length (its NUL included), the bytes and the
NUL. A layout depends on the strings' lengths only, so each combination met (in practice
one: the empty frame_id) gets its own struct.
"""
from __future__ import annotations

import struct
from importlib import import_module
from operator import itemgetter

#: struct code and size of the fixed-size primitives, by rosidl's Python type names (boolean,
#: double, ...) and by the .msg names rosbags uses (bool, float64, ...)
PRIMITIVES = {
    "boolean": ("?", 1), "bool": ("?", 1), "octet": ("B", 1), "byte": ("B", 1), "char": ("B", 1),
    "uint8": ("B", 1), "int8": ("b", 1), "int16": ("h", 2), "uint16": ("H", 2), "int32": ("i", 4),
    "uint32": ("I", 4), "int64": ("q", 8), "uint64": ("Q", 8), "float": ("f", 4), "float32": ("f", 4),
    "double": ("d", 8), "float64": ("d", 8),
}


def flat_fields(msg_class, prefix: str = "") -> list:
    """[(dotted name, type)] of a message's primitive and string fields, nested messages
    expanded in place; a ValueError for anything else (sequences, arrays, bounded strings)."""
    out = []
    for name, typ in msg_class.get_fields_and_field_types().items():
        if typ in PRIMITIVES or typ == "string":
            out.append((prefix + name, typ))
        elif typ.count("/") == 1 and not any(c in typ for c in "<[]"):
            package, cls = typ.split("/")
            out.extend(flat_fields(getattr(import_module(f"{package}.msg"), cls), f"{prefix}{name}."))
        else:
            raise ValueError(f"FlatReader: {msg_class.__name__}.{name} is a {typ}, not a field of a flat message")
    return out


class CdrReader:
    """``read(data)``: the fields ``names`` (dotted; default: all, in declaration order) of a
    flat message whose fields are ``fields`` [(dotted name, type)], from its CDR bytes, as a
    tuple; strings as str. Only the message up to the last field asked for is read."""

    def __init__(self, fields, names=None, what: str = "the message"):
        self.fields = list(fields)
        declared = [name for name, _ in self.fields]
        self.names = tuple(declared if names is None else names)
        missing = [n for n in self.names if n not in declared]
        if not self.names:
            raise ValueError(f"a reader of {what} needs at least one field")
        if missing:
            raise ValueError(f"{what} has no field(s) {', '.join(missing)}")
        self._layout = self.fields[:max(declared.index(n) for n in self.names) + 1]
        self._chosen = set(self.names)
        # the unpacked tuple has the chosen fields in declaration order; names may differ
        unpacked = [name for name, _ in self._layout if name in self._chosen]
        at = [unpacked.index(n) for n in self.names]
        self._pick = (None if at == list(range(len(unpacked))) else
                      itemgetter(*at) if len(at) > 1 else (lambda values, i=at[0]: (values[i],)))
        types = dict(self.fields)
        self._strings = tuple(i for i, n in enumerate(self.names) if types[n] == "string")
        self._plans = {}

    def index(self, name: str) -> int:
        """Position of field ``name`` in ``read``'s tuple."""
        return self.names.index(name)

    def _plan(self, order: str, lengths: tuple):
        """(offset of the next string's length, None) while a length is unknown, else
        (None, unpack_from of the message up to the last chosen field)."""
        fmt, pos, k = order, 0, 0
        for name, typ in self._layout:
            keep = name in self._chosen
            if typ == "string":
                pad = -pos % 4
                if k == len(lengths):
                    return 4 + pos + pad, None
                n = lengths[k]
                k += 1
                # the length (known), the bytes, the NUL
                fmt += f"{pad + 4}x{n - 1}sx" if keep else f"{pad + 4 + n}x"
                pos += pad + 4 + n
            else:
                code, size = PRIMITIVES[typ]
                pad = -pos % size
                fmt += f"{pad}x{code}" if keep else f"{pad + size}x"
                pos += pad + size
        return None, struct.Struct(fmt).unpack_from

    def read(self, data) -> tuple:
        order = "<" if data[1] & 1 else ">"
        plans, lengths = self._plans, (order,)
        while True:
            plan = plans.get(lengths)
            if plan is None:
                plan = plans[lengths] = self._plan(order, lengths[1:])
            at, unpack = plan
            if unpack is None:
                lengths += struct.unpack_from(order + "I", data, at)
                continue
            values = unpack(data, 4)
            if self._pick is not None:
                values = self._pick(values)
            if not self._strings:
                return values
            values = list(values)
            for i in self._strings:
                values[i] = values[i].decode()
            return tuple(values)


class FlatReader(CdrReader):
    """A CdrReader of an rclpy message class (every field unless ``names`` says which)."""

    def __init__(self, msg_class, names=None):
        super().__init__(flat_fields(msg_class), names, msg_class.__name__)
