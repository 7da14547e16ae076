"""Running a campaign: chunks of runs on Dask workers, one Parquet part per finished chunk.

The runs of a spec are cut into chunks of ``chunk`` runs (fixed when the campaign starts and
kept in DIR/campaign.json). Each finished chunk is written by this process as
DIR/parts/chunk-NNNNNN.parquet, to a temporary name first and renamed (atomic on POSIX), so
a killed campaign (Ctrl-C, SIGTERM or SIGKILL) leaves only whole parts; started again with the
same DIR it skips the chunks whose part exists. DIR/results.parquet is consolidated from
the parts (again via a temporary name) at the end and on an interruption.

Each task flies its chunk with the engine's ``run_rows`` (hfv_campaign.engine: batched by
default, so a chunk is one batch of hundreds of runs per worker; ``engine="scalar"`` runs the
simulator run by run). Local cores: a Dask LocalCluster of worker processes (one thread each: the runs are pure
Python). ``scheduler``: the address of a running Dask scheduler; the same tasks go there.
"""
from __future__ import annotations

import json
import logging
import os
import signal
import sys
from pathlib import Path

import pyarrow as pa
import pyarrow.parquet as pq

from .engine import ENGINES, SCORE_COLUMNS, default_chunk, failed_row, run_rows
from .spec import Spec, SpecError, expand, parse_spec

MANIFEST = "campaign.json"
RESULTS = "results.parquet"
PARTS = "parts"


def schema(spec: Spec) -> pa.Schema:
    """Columns of the results table: identity, every varied parameter, the score."""
    paths = {}    # path -> a value (its type: list, name or number)
    for run in expand(spec):
        for path, value in run["params"].items():
            paths.setdefault(path, value)
    fields = [("run_id", pa.int64()), ("sample", pa.int64()), ("seed", pa.int64()),
              ("velocity_law", pa.string()), ("altitude_law", pa.string()), ("plant", pa.string())]
    fields += [(p, pa.list_(pa.float64()) if isinstance(v, list) else pa.string() if isinstance(v, str) else pa.float64())
               for p, v in paths.items()]
    fields += [("bounded", pa.bool_()), ("departure_time", pa.float64()), ("reason", pa.string())]
    fields += [(c, pa.float64()) for c in SCORE_COLUMNS]
    return pa.schema(fields)


def _write_atomic(table: pa.Table, path: Path) -> None:
    tmp = path.with_name(f".{path.name}.{os.getpid()}.tmp")
    pq.write_table(table, tmp)
    os.replace(tmp, path)


def _part(out: Path, index: int) -> Path:
    return out / PARTS / f"chunk-{index:06d}.parquet"


def prepare(spec: Spec, out: Path, chunk: int) -> dict:
    """Create DIR (or check it holds this very campaign) and return its manifest."""
    manifest = {"spec": spec.raw, "source": spec.name, "chunk": chunk}
    path = out / MANIFEST
    if path.exists():
        old = json.loads(path.read_text())
        if old["spec"] != json.loads(json.dumps(spec.raw)):
            raise SpecError(f"--out {out} holds another campaign ({old['source']}): choose another --out")
        return old
    (out / PARTS).mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(f".{MANIFEST}.tmp")
    tmp.write_text(json.dumps(manifest, indent=1))
    os.replace(tmp, path)
    return manifest


def load_manifest(out: Path) -> tuple:
    """(Spec, manifest) of the campaign in DIR."""
    try:
        manifest = json.loads((out / MANIFEST).read_text())
    except OSError:
        raise SpecError(f"{out} holds no campaign ({MANIFEST} missing)") from None
    return parse_spec(manifest["spec"], manifest["source"]), manifest


def consolidate(spec: Spec, out: Path) -> pa.Table:
    """results.parquet from every part, sorted by run_id."""
    parts = sorted((out / PARTS).glob("chunk-*.parquet"))
    sch = schema(spec)
    table = pa.concat_tables([pq.read_table(p).cast(sch) for p in parts]) if parts else sch.empty_table()
    table = table.sort_by("run_id")
    _write_atomic(table, out / RESULTS)
    return table


class Interrupted(Exception):
    """SIGTERM (or SIGINT) while the campaign runs."""


def _raise_interrupted(signum, frame):
    raise Interrupted(signal.Signals(signum).name)


def dask_client(workers: int | None, scheduler: str | None):
    """(client, cluster): the cluster at ``scheduler``, else a LocalCluster of ``workers``
    processes (every core if None); the cluster is None when not ours to close."""
    from dask.distributed import Client, LocalCluster

    if scheduler:
        return Client(scheduler), None
    cluster = LocalCluster(n_workers=workers or os.cpu_count() or 1, threads_per_worker=1, processes=True,
                           dashboard_address=":0", silence_logs=logging.ERROR)
    return Client(cluster), cluster


def planned_workers(workers: int | None, scheduler: str | None) -> int:
    """The workers a default chunk is cut for: those asked for, else every local core (on a
    scheduler's cluster, whose size is not known before connecting, one: the largest chunk)."""
    return workers or (1 if scheduler else os.cpu_count() or 1)


def run_campaign(spec: Spec, out: Path, workers: int | None = None, scheduler: str | None = None,
                 chunk: int | None = None, progress: bool = True, engine: str | None = None) -> pa.Table:
    """Run (or resume) the campaign into ``out``; returns the consolidated table. ``chunk``
    (runs per task and part) defaults to engine.default_chunk; a resumed campaign keeps its own."""
    from dask.distributed import as_completed
    from tqdm import tqdm

    out = Path(out)
    engine = engine or spec.engine
    if engine not in ENGINES:
        raise ValueError(f"engine must be one of {', '.join(ENGINES)}, got {engine!r}")
    runs = list(expand(spec))
    manifest = prepare(spec, out, chunk or default_chunk(engine, len(runs), planned_workers(workers, scheduler)))
    chunk = manifest["chunk"]
    chunks = [runs[i:i + chunk] for i in range(0, len(runs), chunk)]
    todo = [i for i in range(len(chunks)) if not _part(out, i).exists()]
    sch = schema(spec)
    done = len(runs) - sum(len(chunks[i]) for i in todo)
    bar = tqdm(total=len(runs), initial=done, unit="run", file=sys.stderr, disable=not progress,
               desc=spec.name, dynamic_ncols=True)
    counts = {"departed": 0, "errors": 0}
    old = {s: signal.signal(s, _raise_interrupted) for s in (signal.SIGTERM, signal.SIGINT)}
    client = cluster = None
    try:
        if todo:
            client, cluster = dask_client(workers, scheduler)
            futures = {client.submit(run_rows, spec, chunks[i], engine, key=f"{spec.name}-chunk-{i}", pure=False): i
                       for i in todo}
            for fut in as_completed(futures):
                i = futures[fut]
                try:
                    rows = fut.result()
                except Exception as exc:  # the worker died or the task could not run
                    rows = [failed_row(r, f"error: task failed: {type(exc).__name__}: {exc}") for r in chunks[i]]
                _write_atomic(pa.Table.from_pylist(rows, schema=sch), _part(out, i))
                for r in rows:
                    counts["errors" if r["reason"].startswith("error") else "departed"] += not r["bounded"]
                bar.update(len(rows))
                bar.set_postfix(counts, refresh=False)
    finally:
        for s, h in old.items():
            signal.signal(s, h)
        bar.close()
        for closable in (client, cluster):
            if closable is not None:
                try:
                    closable.close()
                except Exception:  # closing a cluster being torn down can fail; the parts are safe
                    pass
        table = consolidate(spec, out)
    return table
