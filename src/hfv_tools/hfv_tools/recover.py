"""Recovery of an MCAP bag whose writer was killed (no footer, no metadata.yaml).

The file is read front to back with the `mcap` package's non-seeking StreamReader: every
complete chunk yields its messages, the first incomplete record ends the scan. The
messages are rewritten into a new, valid bag; the run's metadata comes from the
`hfv_run` MCAP metadata record that BagWriter writes when it opens the bag.
"""
from __future__ import annotations

import argparse
import sys
from pathlib import Path

from mcap.records import Channel, Message, Metadata, Schema
from mcap.stream_reader import StreamReader

from .bag_io import MCAP_RUN_RECORD, TOPICS, BagError, BagWriter, decode_custom_data


def _mcap_file(path: Path) -> Path:
    if not path.exists():
        raise BagError(path, "no such bag (path does not exist)")
    if path.is_file():
        if path.suffix != ".mcap":
            raise BagError(path, "not an MCAP file (recovery supports the mcap storage only)")
        return path
    files = sorted(path.glob("*.mcap"))
    if not files:
        if any(path.glob("*.db3")):
            raise BagError(path, "sqlite3 bag: recovery supports the mcap storage only")
        raise BagError(path, "no .mcap file in this directory")
    if len(files) > 1:
        raise BagError(path, f"several .mcap files ({', '.join(f.name for f in files)}); give one")
    return files[0]


def _scan(mcap: Path):
    """Records of the file up to the footer or the first incomplete record (the cut)."""
    with mcap.open("rb") as stream:
        records = StreamReader(stream, record_size_limit=1 << 30).records
        while True:
            try:
                record = next(records)
            except StopIteration:
                return
            except Exception:  # EndOfFile, struct.error, bad magic: the file ends here
                return
            yield record


def recover(path_in, path_out, storage: str = "mcap") -> dict:
    """Rewrite what survives of a killed MCAP bag into a new bag at path_out.

    Returns {"messages": n, "counts": {topic: n}, "end_ns": last stamp, "metadata": {...}}.
    """
    path_in, path_out = Path(path_in), Path(path_out)
    mcap = _mcap_file(path_in)
    if path_out.exists():
        raise BagError(path_out, "output exists already, not overwriting")
    schemas, channels, metadata = {}, {}, None
    writer = None
    end_ns = 0
    try:
        for record in _scan(mcap):
            if isinstance(record, Schema):
                schemas[record.id] = record.name
            elif isinstance(record, Channel):
                channels[record.id] = (record.topic, schemas.get(record.schema_id, ""))
            elif isinstance(record, Metadata) and record.name == MCAP_RUN_RECORD and metadata is None:
                metadata = decode_custom_data(record.metadata)
            elif isinstance(record, Message):
                topic, msgtype = channels.get(record.channel_id, ("", ""))
                if TOPICS.get(topic) != msgtype:
                    continue
                if writer is None:
                    meta = dict(metadata or {})
                    meta["recovered_from"] = str(path_in)
                    writer = BagWriter(path_out, meta, storage=storage).open()
                writer.write_raw(topic, record.log_time, record.data)
                end_ns = max(end_ns, record.log_time)
    except Exception:
        if writer is not None:
            writer.close()
        raise
    if writer is None:
        if not channels:
            raise BagError(path_in, "nothing recoverable: no complete chunk with channels")
        if not any(TOPICS.get(t) == m for t, m in channels.values()):
            raise BagError(path_in, "not an hfv bag: none of the hfv topics")
        meta = dict(metadata or {})
        meta["recovered_from"] = str(path_in)
        writer = BagWriter(path_out, meta, storage=storage).open()
    writer.close()
    return {"messages": writer.message_count, "counts": dict(writer.counts), "end_ns": end_ns,
            "metadata": writer.metadata}


def build_parser() -> argparse.ArgumentParser:
    """The command line (also read by scripts/docs.py for the reference pages)."""
    parser = argparse.ArgumentParser(prog="recover_bag.py", description=(
        "Recover an MCAP bag cut by SIGKILL (no footer, no metadata.yaml) into a new valid bag "
        "holding every message up to the last flushed chunk."))
    parser.add_argument("bag", help="bag directory (or its .mcap file)")
    parser.add_argument("--out", help="output bag directory (default: BAG_recovered)")
    return parser


def main(argv=None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    out = Path(args.out) if args.out else Path(str(Path(args.bag)).rstrip("/") + "_recovered")
    try:
        result = recover(args.bag, out)
    except BagError as err:
        print(f"error: {err}", file=sys.stderr)
        return 2
    counts = ", ".join(f"{t} {n}" for t, n in result["counts"].items() if n)
    print(f"recovered {result['messages']} messages up to t = {result['end_ns'] / 1e9:.3f} s "
          f"into {out} ({counts or 'no messages'})")
    return 0
