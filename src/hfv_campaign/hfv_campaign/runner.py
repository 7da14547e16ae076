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
from concurrent.futures import Future, ThreadPoolExecutor
from pathlib import Path

import pyarrow as pa
import pyarrow.parquet as pq

from .engine import BOUND_COLUMNS, ENGINES, REFERENCE_COLUMNS, SCORE_COLUMNS, default_chunk, failed_row, run_rows
from .spec import Spec, SpecError, expand, parse_spec

MANIFEST = "campaign.json"
RESULTS = "results.parquet"
PARTS = "parts"


def schema(spec: Spec, runs: list | None = None) -> pa.Schema:
    """Columns of the results table: identity, every varied parameter, the score (``runs``:
    the spec's expanded runs, if at hand)."""
    paths = {}    # path -> a value (its type: list, name or number)
    for run in expand(spec) if runs is None else runs:
        for path, value in run["params"].items():
            paths.setdefault(path, value)
    fields = [("run_id", pa.int64()), ("sample", pa.int64()), ("seed", pa.int64()),
              ("velocity_law", pa.string()), ("altitude_law", pa.string()), ("plant", pa.string()),
              ("family", pa.string())]
    fields += [(p, pa.list_(pa.float64()) if isinstance(v, list) else pa.string() if isinstance(v, str) else pa.float64())
               for p, v in paths.items()]
    fields += [("bounded", pa.bool_()), ("departure_time", pa.float64()), ("reason", pa.string())]
    fields += [(c, pa.float64()) for c in SCORE_COLUMNS]
    fields += [(c, pa.bool_() if c == BOUND_COLUMNS[0] else pa.string() if c == "bound_reason" else pa.float64())
               for c in (REFERENCE_COLUMNS if spec.references else ())]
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


#: Dask settings of the worker processes a campaign starts (a LocalCluster's here, and
#: scripts/dask_worker.py's). The nanny's default MALLOC_TRIM_THRESHOLD_=65536 makes glibc
#: hand freed memory back at once and turns its adaptive mmap threshold off, so every
#: temporary above 128 KiB (a batch's (27, B) coefficient arrays, its (256, B) score blocks)
#: is a fresh mmap whose pages fault in again: a (27, 2000) product costs 6x, a (256, 2000)
#: reduction 3x, and a chunk of the robustness study about 1.3x the CPU of the same chunk
#: outside Dask (docs/campaigns.md, "Throughput"). None unsets it (the other pinned
#: variables, OMP/MKL/OPENBLAS_NUM_THREADS=1, stay: one thread per worker).
WORKER_CONFIG = {"distributed.nanny.pre-spawn-environ.MALLOC_TRIM_THRESHOLD_": None}
#: imported by every local worker as it starts, while this process plans the campaign
WORKER_PRELOAD = ("hfv_campaign.engine",)


def dask_client(workers: int | None, scheduler: str | None):
    """(client, cluster): the cluster at ``scheduler``, else a LocalCluster of ``workers``
    processes (every core if None); the cluster is None when not ours to close."""
    import dask
    from dask.distributed import Client, LocalCluster

    if scheduler:
        return Client(scheduler), None
    with dask.config.set(WORKER_CONFIG):
        cluster = LocalCluster(n_workers=workers or os.cpu_count() or 1, threads_per_worker=1, processes=True,
                               dashboard_address=":0", silence_logs=logging.ERROR, preload=list(WORKER_PRELOAD))
    return Client(cluster), cluster


def planned_workers(workers: int | None, scheduler: str | None) -> int:
    """The workers a default chunk is cut for: those asked for, else every local core (on a
    scheduler's cluster, whose size is not known before connecting, one: the largest chunk)."""
    return workers or (1 if scheduler else os.cpu_count() or 1)


def _close(client, cluster) -> None:
    for closable in (client, cluster):
        if closable is not None:
            try:
                closable.close()
            except Exception:  # closing a cluster being torn down can fail; the parts are safe
                pass


def _start_client(workers: int | None, scheduler: str | None) -> Future:
    """dask_client(workers, scheduler) on a thread of its own: the workers start (and import
    the engine, WORKER_PRELOAD) while this process expands and plans the campaign."""
    pool = ThreadPoolExecutor(1, thread_name_prefix="hfv-campaign-dask")
    try:
        return pool.submit(dask_client, workers, scheduler)
    finally:
        pool.shutdown(wait=False)


def _close_started(starting: Future) -> None:
    """Close what ``_start_client`` started (once it is up; a start that failed has nothing)."""
    try:
        client, cluster = starting.result()
    except Exception:
        return
    _close(client, cluster)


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
    starting = _start_client(workers, scheduler)
    try:
        runs = list(expand(spec))
        manifest = prepare(spec, out, chunk or default_chunk(engine, len(runs), planned_workers(workers, scheduler)))
    except BaseException:
        _close_started(starting)
        raise
    chunk = manifest["chunk"]
    chunks = [runs[i:i + chunk] for i in range(0, len(runs), chunk)]
    todo = [i for i in range(len(chunks)) if not _part(out, i).exists()]
    done = len(runs) - sum(len(chunks[i]) for i in todo)
    bar = tqdm(total=len(runs), initial=done, unit="run", file=sys.stderr, disable=not progress,
               desc=spec.name, dynamic_ncols=True)
    counts = {"departed": 0, "errors": 0}
    old = {s: signal.signal(s, _raise_interrupted) for s in (signal.SIGTERM, signal.SIGINT)}
    try:
        sch = schema(spec, runs)
        if todo:
            client = starting.result()[0]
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
        _close_started(starting)
        table = consolidate(spec, out)
    return table
