"""The hfv bag format: rosbag2 bags (rosbags library) with the hfv_msgs types.

Pure Python, no rclpy. Writing goes through :class:`BagWriter`, which always closes the
bag (rosbags' own context manager discards an unclosed bag on any exception); reading
goes through :class:`BagReader`, which streams messages in time order, never writes to
the bag and turns every failure into a one-line :class:`BagError`.
"""
from __future__ import annotations

import functools
import heapq
import json
import struct
import subprocess
from operator import itemgetter
from pathlib import Path
from typing import Iterable, Iterator

from rosbags.interfaces import Qos, QosDurability, QosHistory, QosLiveliness, QosReliability, QosTime
from rosbags.rosbag2 import Reader, StoragePlugin, Writer
from rosbags.typesys import Stores, get_typestore, get_types_from_msg

from hfv_runtime.cdr import PRIMITIVES, CdrReader
from hfv_runtime.contract import QOS, TOPICS

HFV_TYPES = ("State", "Reference", "VelocityCommand", "AltitudeCommand", "Event")
STORAGES = {"mcap": StoragePlugin.MCAP, "sqlite3": StoragePlugin.SQLITE3}
# rosbag2 in Jazzy writes metadata version 8 (version 9 is Kilted's QoS serialization).
JAZZY_BAG_VERSION = 8
# Name of the MCAP metadata record written when the bag is opened, so that the run's
# metadata survives a SIGKILL (metadata.yaml and rosbags' own record come only at close).
MCAP_RUN_RECORD = "hfv_run"
FORMAT_KEY = "hfv_bag_format"
FORMAT_VERSION = "1"

REPO_ROOT = Path(__file__).resolve().parents[3]


class BagError(Exception):
    """A bag that cannot be used, with its path and the problem, on one line."""

    def __init__(self, path, problem: str):
        self.path = str(path)
        self.problem = " ".join(str(problem).split())
        super().__init__(f"{self.path}: {self.problem}")


# ---------------------------------------------------------------------------------------
# types
def msg_dir() -> Path:
    """Directory of the hfv_msgs .msg files: the installed share dir, else the source tree."""
    try:
        from ament_index_python.packages import get_package_share_directory

        installed = Path(get_package_share_directory("hfv_msgs")) / "msg"
        if (installed / "State.msg").is_file():
            return installed
    except Exception:  # not installed, or ament_index not importable: use the sources
        pass
    return REPO_ROOT / "src" / "hfv_msgs" / "msg"


@functools.lru_cache(maxsize=1)
def hfv_typedefs() -> dict:
    """rosbags type definitions of the hfv_msgs messages, parsed from their .msg texts."""
    defs = {}
    folder = msg_dir()
    for name in HFV_TYPES:
        defs.update(get_types_from_msg((folder / f"{name}.msg").read_text(), f"hfv_msgs/msg/{name}"))
    return defs


@functools.lru_cache(maxsize=1)
def typestore():
    """Jazzy typestore with the hfv_msgs types registered (shared: do not register into it)."""
    store = get_typestore(Stores.ROS2_JAZZY)
    store.register(hfv_typedefs())
    return store


def typestore_for(msgdefs: dict):
    """Typestore for reading a bag: the hfv types as embedded in that bag, else ours.

    Old bags keep decoding after fields are added to the .msg files.
    """
    defs = {}
    for msgtype, text in msgdefs.items():
        if msgtype.startswith("hfv_msgs/"):
            defs.update({k: v for k, v in get_types_from_msg(text, msgtype).items() if k.startswith("hfv_msgs/")})
    ours = hfv_typedefs()
    if all(ours.get(k) == v for k, v in defs.items()):
        return typestore()
    for msgtype, typedef in ours.items():
        defs.setdefault(msgtype, typedef)
    store = get_typestore(Stores.ROS2_JAZZY)
    store.register(defs)
    return store


_DEFAULTS = {"bool": False, "string": ""}


def fields_of(msgtype: str, store=None) -> list[tuple[str, str]]:
    """(name, type) of a message's top-level fields; type is a base type or a type name."""
    store = store or typestore()
    out = []
    for name, (_, desc) in store.fielddefs[msgtype][1]:
        out.append((name, desc[0] if isinstance(desc, tuple) else desc))
    return out


def _stamp(store, t_ns: int):
    sec, nanosec = divmod(int(t_ns), 1_000_000_000)
    return store.types["builtin_interfaces/msg/Time"](sec=sec, nanosec=nanosec)


def make_message(msgtype: str, t_ns: int, fields: dict, store=None):
    """Message object with its header (or /clock's clock) from t_ns, others zero/empty by default."""
    store = store or typestore()
    known = fields_of(msgtype, store)
    names = {name for name, _ in known}
    unknown = sorted(set(fields) - names)
    if unknown:
        raise ValueError(f"{msgtype} has no field(s) {', '.join(unknown)}; fields are {', '.join(sorted(names))}")
    values = {}
    for name, typ in known:
        if name in fields:
            values[name] = fields[name]
        elif typ == "std_msgs/msg/Header":
            values[name] = store.types[typ](stamp=_stamp(store, t_ns), frame_id="")
        elif typ == "builtin_interfaces/msg/Time":
            values[name] = _stamp(store, t_ns)
        elif typ in _DEFAULTS:
            values[name] = _DEFAULTS[typ]
        elif typ.startswith("float"):
            values[name] = 0.0
        else:
            values[name] = 0
    return store.types[msgtype](**values)


def serialize(topic: str, t_ns: int, fields: dict) -> bytes:
    """CDR bytes of a message of one of TOPICS."""
    msgtype = TOPICS[topic]
    return bytes(typestore().serialize_cdr(make_message(msgtype, t_ns, fields), msgtype))


def stamp_ns(msg) -> int:
    """Simulation time of a decoded message: its header stamp, or /clock's clock."""
    stamp = msg.header.stamp if hasattr(msg, "header") else msg.clock
    return stamp.sec * 1_000_000_000 + stamp.nanosec


_STAMP_LE = struct.Struct("<iI")
_STAMP_BE = struct.Struct(">iI")


def cdr_stamp_ns(data) -> int:
    """Sim time of a serialized hfv message or Clock, without decoding: their first field is
    a Time (header.stamp, or Clock.clock), int32 sec and uint32 nanosec right after the
    4-byte encapsulation header, whose byte 1 tells the endianness."""
    sec, nanosec = (_STAMP_LE if data[1] & 1 else _STAMP_BE).unpack_from(data, 4)
    return sec * 1_000_000_000 + nanosec


# ---------------------------------------------------------------------------------------
# fast field extraction
def _flatten(store, msgtype: str, prefix: str = "") -> list[tuple[str, str]]:
    out = []
    for name, typ in fields_of(msgtype, store):
        if typ in PRIMITIVES or typ == "string":
            out.append((prefix + name, typ))
        elif typ in store.fielddefs:
            out.extend(_flatten(store, typ, f"{prefix}{name}."))
        else:
            raise ValueError(f"FieldReader cannot read {msgtype}.{name} of type {typ}")
    return out


class FieldReader(CdrReader):
    """Reads chosen fields of a bag's message type straight from its CDR bytes, the layout
    from the typestore (no rclpy): the controllers' reader (hfv_runtime.cdr), far faster
    than full decoding; validated against rosbags' decoder in the tests."""

    def __init__(self, msgtype: str, names: Iterable[str], store=None):
        super().__init__(_flatten(store or typestore(), msgtype), tuple(names), msgtype)
        self.msgtype = msgtype


# ---------------------------------------------------------------------------------------
# metadata
def _package_version() -> str:
    try:
        text = (REPO_ROOT / "src" / "hfv_tools" / "package.xml").read_text()
        return text.split("<version>", 1)[1].split("</version>", 1)[0].strip()
    except (OSError, IndexError):
        try:
            from importlib.metadata import version

            return version("hfv_tools")
        except Exception:
            return ""


def _git_revision() -> str:
    try:
        out = subprocess.run(["git", "-C", str(REPO_ROOT), "rev-parse", "HEAD"], capture_output=True,
                             text=True, timeout=5, check=False)
        return out.stdout.strip() if out.returncode == 0 else ""
    except (OSError, subprocess.SubprocessError):
        return ""


def run_metadata(metadata: dict | None) -> dict:
    """The run's metadata completed with the package version and git revision (if known)."""
    meta = dict(metadata or {})
    meta.setdefault("package_version", _package_version())
    meta.setdefault("git_revision", _git_revision())
    return meta


def encode_custom_data(metadata: dict) -> dict[str, str]:
    """rosbag2 custom_data holds strings: every value is stored as JSON text."""
    data = {FORMAT_KEY: FORMAT_VERSION}
    for key, value in metadata.items():
        data[str(key)] = json.dumps(value, sort_keys=True, allow_nan=True)
    return data


def decode_custom_data(custom: dict | None) -> dict:
    """Inverse of encode_custom_data; values that are not JSON stay strings."""
    meta = {}
    for key, value in (custom or {}).items():
        if key == FORMAT_KEY:
            continue
        try:
            meta[key] = json.loads(value)
        except (TypeError, ValueError):
            meta[key] = value
    return meta


_POLICY = {"history": QosHistory, "reliability": QosReliability, "durability": QosDurability}


def _qos_for(topic: str) -> list:
    """The QoS the graph offers on ``topic`` (hfv_runtime.contract.QOS), for the bag's metadata:
    what ``ros2 bag play`` then offers again."""
    infinite = QosTime(sec=2147483647, nsec=4294967295)
    q = QOS[topic]
    policy = {key: getattr(enum, q[key].upper()) for key, enum in _POLICY.items()}
    return [Qos(depth=q["depth"], **policy, deadline=infinite, lifespan=infinite,
                liveliness=QosLiveliness.AUTOMATIC, liveliness_lease_duration=infinite,
                avoid_ros_namespace_conventions=False)]


# ---------------------------------------------------------------------------------------
# writing
class BagWriter:
    """Writes an hfv bag; closes it cleanly on every way out of its context.

    rosbags' Writer aborts (loses) the bag when its context exits with an exception, and
    writes metadata.yaml only at close: this class never aborts, so a KeyboardInterrupt
    or an exception in the caller leaves a complete, readable bag holding what was
    written. flush() bounds what a SIGKILL can lose (MCAP: the data since the last flush).
    """

    def __init__(self, path, metadata: dict | None = None, storage: str = "mcap",
                 version: int = JAZZY_BAG_VERSION):
        if storage not in STORAGES:
            raise ValueError(f"storage must be one of {', '.join(STORAGES)}, not {storage!r}")
        self.path = Path(path)
        self.storage = storage
        self.metadata = run_metadata(metadata)
        self.counts = {topic: 0 for topic in TOPICS}
        self._writer = Writer(self.path, version=version, storage_plugin=STORAGES[storage])
        for key, value in encode_custom_data(self.metadata).items():
            self._writer.set_custom_data(key, value)
        self._connections = {}
        self._open = False

    def open(self) -> "BagWriter":
        """Create the bag and its connections (one per topic of TOPICS)."""
        store = typestore()
        self._writer.open()
        self._open = True
        if self.storage == "mcap":
            self._write_mcap_run_record()
        for topic, msgtype in TOPICS.items():
            self._connections[topic] = self._writer.add_connection(
                topic, msgtype, typestore=store, offered_qos_profiles=_qos_for(topic))
        self.flush()
        return self

    def _write_mcap_run_record(self):
        """An MCAP Metadata record right after the header, before any chunk."""
        rec = bytearray()
        name = MCAP_RUN_RECORD.encode()
        rec += struct.pack("<I", len(name)) + name
        body = bytearray()
        for key, value in encode_custom_data(self.metadata).items():
            for text in (key.encode(), value.encode()):
                body += struct.pack("<I", len(text)) + text
        rec += struct.pack("<I", len(body)) + body
        self._writer.storage.bio.write(b"\x0c" + struct.pack("<Q", len(rec)) + rec)

    def __enter__(self) -> "BagWriter":
        return self.open()

    def __exit__(self, exc_type, exc, tb):
        self.close()
        return False

    def write(self, topic: str, t_ns: int, fields: dict | None = None) -> None:
        """Write one message of `topic` at sim time t_ns (header stamp from t_ns)."""
        if topic not in TOPICS:
            raise ValueError(f"unknown topic {topic!r}; topics are {', '.join(TOPICS)}")
        self.write_raw(topic, t_ns, serialize(topic, t_ns, fields or {}))

    def write_raw(self, topic: str, t_ns: int, cdr) -> None:
        """Write already serialized CDR bytes (as received from rclpy) without decoding."""
        if not self._open:
            raise RuntimeError(f"bag {self.path} is not open")
        connection = self._connections.get(topic)
        if connection is None:
            raise ValueError(f"unknown topic {topic!r}; topics are {', '.join(TOPICS)}")
        self._writer.write(connection, int(t_ns), cdr)
        self.counts[topic] += 1

    def flush(self) -> None:
        """Push everything written so far to the file (MCAP: close the pending chunk).

        Uses rosbags' storage internals (close_chunk, bio, conn); they are stable across
        rosbags 0.9-0.11 and checked by the recovery tests.
        """
        storage = self._writer.storage
        if storage is None:
            return
        if self.storage == "mcap":
            if storage.chunk.bio.tell():
                storage.close_chunk()
            storage.bio.flush()
        else:
            storage.conn.commit()

    def close(self) -> None:
        """Write the index, the footer and metadata.yaml. Idempotent."""
        if not self._open:
            return
        self._open = False
        self._writer.close()

    @property
    def message_count(self) -> int:
        return sum(self.counts.values())


# ---------------------------------------------------------------------------------------
# reading
class BagReader:
    """Streams the messages of an hfv bag in time order; never modifies the bag.

    Every problem (missing path, interrupted or truncated bag, foreign bag, undecodable
    data) raises BagError, also from inside the iteration.
    """

    def __init__(self, path):
        self.path = Path(path)
        self._reader = None
        self._check_path()

    def _check_path(self):
        path = self.path
        if not path.exists():
            raise BagError(path, "no such bag (path does not exist)")
        if path.is_dir() and not (path / "metadata.yaml").exists():
            if any(path.glob("*.mcap")):
                raise BagError(path, "no metadata.yaml: the recording was interrupted; "
                               "recover it with scripts/recover_bag.py")
            raise BagError(path, "not a rosbag2 bag (no metadata.yaml)")

    def open(self) -> "BagReader":
        try:
            self._custom = None
            self._reader = Reader(self._storage_path())
            self._reader.open()
        except BagError:
            raise
        except Exception as err:  # rosbags raises ReaderError, FileNotFoundError, sqlite3 errors
            self._reader = None
            raise BagError(self.path, f"unreadable bag ({_describe(err)})") from None
        try:
            self._inspect()
        except BagError:
            self.close()
            raise
        return self

    def _storage_path(self) -> Path:
        """What rosbags should open: the single uncompressed .mcap file itself when
        metadata.yaml says so (parsed here with libyaml: rosbags' ruamel parse costs more
        than scoring a short bag), else the bag directory."""
        if not self.path.is_dir():
            return self.path
        try:
            import yaml

            loader = getattr(yaml, "CSafeLoader", yaml.SafeLoader)
            info = yaml.load((self.path / "metadata.yaml").read_text(), Loader=loader)["rosbag2_bagfile_information"]
            files = [Path(f).name for f in info["relative_file_paths"]]
        except Exception:  # let rosbags report what is wrong with it
            return self.path
        if (info.get("storage_identifier") == "mcap" and len(files) == 1 and files[0].endswith(".mcap")
                and not info.get("compression_mode") and int(info.get("version", 0)) <= 9):
            self._custom = info.get("custom_data") or {}
            return self.path / files[0]
        return self.path

    def _inspect(self):
        reader = self._reader
        self.connections = {}
        msgdefs = {}
        for conn in reader.connections:
            if conn.topic in TOPICS and conn.msgtype == TOPICS[conn.topic]:
                self.connections[conn.topic] = conn
                if conn.msgdef.data:
                    msgdefs[conn.msgtype] = conn.msgdef.data
        if not any(t in self.connections for t in TOPICS if t != "/clock"):
            found = ", ".join(sorted({c.topic for c in reader.connections})) or "none"
            raise BagError(self.path, f"not an hfv bag: none of the hfv topics (topics found: {found})")
        try:
            self.store = typestore_for(msgdefs)
        except Exception as err:
            raise BagError(self.path, f"bad message definitions ({_describe(err)})") from None
        custom = self._custom if self._custom is not None else reader.storage.metadata.custom
        self.metadata = decode_custom_data(custom)
        self.counts = {topic: conn.msgcount for topic, conn in self.connections.items()}
        self.start_ns = reader.start_time if reader.message_count else 0
        self.end_ns = reader.end_time if reader.message_count else 0
        self.message_count = reader.message_count

    def close(self):
        if self._reader is not None:
            try:
                self._reader.close()
            except Exception:
                pass
            self._reader = None

    def __enter__(self) -> "BagReader":
        return self.open()

    def __exit__(self, exc_type, exc, tb):
        self.close()
        return False

    def msgtype(self, topic: str) -> str:
        return TOPICS[topic]

    def raw(self, topics: Iterable[str] | None = None) -> Iterator[tuple[str, int, memoryview]]:
        """(topic, bag time ns, CDR bytes) of the chosen topics, in time order (also across the
        files of a continued bag, hfv_tools.bag_continuation: rosbags reads them one after the other)."""
        wanted = list(self.connections) if topics is None else [t for t in topics if t in self.connections]
        if not wanted:
            return
        conns = [self.connections[t] for t in wanted]
        try:
            chunks = self._plain_mcap_chunks()
            files = getattr(self._reader.storage, "storages", [])
            if chunks is not None:
                yield from self._scan_chunks(*chunks, set(wanted))
            elif len(files) > 1 and not self._reader.compression_mode:
                yield from heapq.merge(*(_file_messages(f, set(wanted)) for f in files), key=itemgetter(1))
            else:
                for conn, t_ns, data in self._reader.messages(connections=conns):
                    yield conn.topic, t_ns, data
        except BagError:
            raise
        except Exception as err:
            raise BagError(self.path, f"truncated or corrupt bag ({_describe(err)})") from None

    def _plain_mcap_chunks(self):
        """(file, chunk index, channel id -> topic) when a plain chunk scan gives rosbags'
        order: one MCAP file, uncompressed chunks that do not overlap in time. Else None.

        Reuses the index rosbags has parsed (McapReader.chunks, .bio): internals, so any
        surprise falls back to rosbags' own (slower, heap-merging) iteration.
        """
        try:
            storage = self._reader.storage
            storages = getattr(storage, "storages", [storage])
            if len(storages) != 1 or self._reader.compression_mode:
                return None
            mcap = storages[0]
            chunks = mcap.chunks
            if not chunks or any(c.compression for c in chunks):
                return None
            if any(b.message_start_time < a.message_end_time for a, b in zip(chunks, chunks[1:])):
                return None
            return mcap.bio, chunks, {c.id: c.topic for c in mcap.connections}
        except AttributeError:
            return None

    def _scan_chunks(self, bio, chunks, channels, wanted):
        """Messages of the wanted topics, chunk after chunk, each chunk sorted by time
        (stable, as rosbags does)."""
        ids = {cid: topic for cid, topic in channels.items() if topic in wanted}
        head = struct.Struct("<BQ")
        msg_head = struct.Struct("<HIQ")
        for chunk in chunks:
            if not any(chunk.channel_count.get(cid, 0) for cid in ids):
                continue
            bio.seek(chunk.chunk_start_offset + 49 + len(chunk.compression))
            data = bio.read(chunk.compressed_size)
            if len(data) != chunk.uncompressed_size:
                raise BagError(self.path, f"truncated chunk at offset {chunk.chunk_start_offset}")
            view = memoryview(data)
            out, pos, end, last, ordered = [], 0, len(data), -1, True
            while pos < end:
                op, size = head.unpack_from(data, pos)
                if op == 0x05:
                    cid, _, log_time = msg_head.unpack_from(data, pos + 9)
                    topic = ids.get(cid)
                    if topic is not None:
                        out.append((topic, log_time, view[pos + 31: pos + 9 + size]))
                        ordered = ordered and log_time >= last
                        last = log_time
                pos += 9 + size
            if not ordered:
                out.sort(key=lambda m: m[1])
            yield from out

    def messages(self, topics: Iterable[str] | None = None) -> Iterator[tuple[str, int, object]]:
        """(topic, bag time ns, decoded message) of the chosen topics, in time order."""
        store = self.store
        for topic, t_ns, data in self.raw(topics):
            try:
                msg = store.deserialize_cdr(data, TOPICS[topic])
            except Exception as err:
                raise BagError(self.path, f"undecodable {topic} message at t={t_ns} ns ({_describe(err)})") from None
            yield topic, t_ns, msg

    def field_reader(self, topic: str, names: Iterable[str]) -> FieldReader:
        """A FieldReader for this bag's layout of `topic`'s type."""
        return FieldReader(TOPICS[topic], names, self.store)


def _file_messages(storage, wanted: set):
    """(topic, t_ns, data) of one file of a multi-file bag (rosbags storage reader)."""
    conns = [c for c in storage.connections if c.topic in wanted]
    for conn, t_ns, data in storage.messages(conns, None, None):
        yield conn.topic, t_ns, data


def _describe(err: BaseException) -> str:
    text = " ".join(str(err).split()) or type(err).__name__
    return f"{type(err).__name__}: {text}" if type(err).__name__ not in text else text


def open_bag(path) -> BagReader:
    """Open a bag for reading (use as a context manager)."""
    return BagReader(path).open()


def read_messages(path, topics: Iterable[str] | None = None) -> Iterator[tuple[str, int, object]]:
    """Decoded (topic, t_ns, message) of a bag, streamed in time order."""
    with open_bag(path) as bag:
        yield from bag.messages(topics)


def read_metadata(path) -> dict:
    """The run's metadata stored in a bag's custom data."""
    with open_bag(path) as bag:
        return dict(bag.metadata)
