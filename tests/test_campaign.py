"""Campaigns (hfv_campaign): specs refused in one line, rows that reproduce from their seed,
resume after SIGKILL, and the Dask path on a real scheduler equal to the local one.
Tiny studies (1-2 s runs) keep this fast; processes are waited on through files, never sleeps."""
import json
import math
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pyarrow.parquet as pq
import pytest
import yaml

from hfv_campaign import cli
from hfv_sim.equality import same
from hfv_campaign.engine import REFERENCE_COLUMNS, TIMING_COLUMNS, TRACE_COLUMNS, run_rows
from hfv_campaign.runner import RESULTS
from hfv_campaign.spec import SpecError, expand, load_spec, parse_spec, scenario_of, studies
from hfv_plant.params import UNCERTAIN_COEFFICIENTS
from hfv_tools.score import score_bag

ROOT = Path(__file__).resolve().parents[1]
SCRIPTS = ROOT / "scripts"
TINY = {"name": "tiny", "scenario": "paper", "duration": 1.0, "seed": 7, "samples": 2,
        "uncertainty_mode": "independent",
        "laws": [{"velocity": "hb", "altitude": "hb"}, {"velocity": "tbc", "altitude": "tbc"}],
        "vary": {"uncertainty.start": 0.4, "uncertainty.amplitude": {"uniform": [0.0, 0.4]},
                 "uncertainty.frequency": {"uniform": [0.1, 1.0]},
                 "uncertainty.phase": {"uniform": [0.0, 6.28]}, "uncertainty.ramp": 0.2}}


def _spec_file(tmp_path, **changes) -> Path:
    path = tmp_path / "spec.yaml"
    path.write_text(yaml.safe_dump({**TINY, **changes}))
    return path


def _wait(predicate, timeout=240.0, what=""):
    end = time.monotonic() + timeout
    while not predicate():
        if time.monotonic() > end:
            pytest.fail(f"timed out waiting for {what}")
        time.sleep(0.05)


def _rows(path) -> list:
    """The table's rows without the wall-time columns, NaN spelt 'nan' so that equal rows compare equal."""
    return [{k: "nan" if isinstance(v, float) and math.isnan(v) else v for k, v in r.items() if k not in TIMING_COLUMNS}
            for r in pq.read_table(path).to_pylist()]


@pytest.mark.parametrize("change, message", [
    ({"wobble": 1}, "unknown key 'wobble'; allowed: name, description"),
    ({"vary": {"gains.velocity.hb.K_X": 1.0}}, "velocity law 'hb' has no numeric gain 'K_X'; allowed: K_V1, K_V2"),
    ({"vary": {"uncertainty.amplitude": {"uniform": [0.3, 0.1]}}}, "uniform: min 0.3 > max 0.1"),
    ({"vary": {"initial.mach": 6.0}}, "unknown key 'mach'; allowed: velocity, altitude, flight_path_deg"),
    ({"plants": ["wooden"]}, "plants must be a non-empty list of flexible, rigid"),
    ({"laws": [{"velocity": "nosuch", "altitude": "hb"}]}, "unknown law 'nosuch'; allowed: bound, hb, hb_oracle, "),  # tbc, tbc_oracle and plug-ins follow
    ({"vary": {"gains.*.hb.N": {"grid": [2, 1]}}}, "gains.*.hb.N: law 'hb': gain 'N' must be an integer >= 2, got 1"),
    ({"vary": {"gains.velocity.hb.N": 2.5}}, "velocity law 'hb': gain 'N' must be an integer >= 2, got 2.5"),
    ({"vary": {"gains.*.hb.centres": {"grid": ["lattice", "hex"]}}},
     "gains.*.hb.centres: 'hex' unknown; allowed: lattice, halton, random"),
    ({"vary": {"gains.*.pid.N": 5}}, "no channel flies a law 'pid' with a gain 'N'"),
    ({"references": "no"}, "references must be true or false, got 'no'"),
])
def test_a_bad_spec_is_one_line_and_exit_2(tmp_path, capsys, change, message):
    out = tmp_path / "out"
    assert cli.main([str(_spec_file(tmp_path, **change)), "--out", str(out)]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and message in err, err
    assert not out.exists()   # nothing ran, nothing was written


def test_an_unknown_study_through_the_script(tmp_path):
    proc = subprocess.run([sys.executable, str(SCRIPTS / "campaign.py"), "robustnes", "--out", str(tmp_path / "o")],
                          capture_output=True, text=True, timeout=300)
    assert proc.returncode == 2
    last = proc.stderr.strip().splitlines()[-1]
    assert last == ("campaign.py: error: unknown study 'robustnes'; allowed: " + ", ".join(studies())
                    + " or a YAML file")


def test_built_in_studies_parse_and_scale():
    assert set(studies()) >= {"robustness", "stability_velocity", "stability_altitude"}
    rob = load_spec("robustness")
    runs = list(expand(rob))
    assert rob.samples >= 200 and len(runs) == 2 * rob.samples
    a = np.array([r["params"]["uncertainty.amplitude_i"] for r in runs])
    assert a.shape == (len(runs), len(UNCERTAIN_COEFFICIENTS)) and 0 <= a.min() and a.max() <= 0.4
    assert runs[0]["params"] == runs[1]["params"] and runs[0]["seed"] == runs[1]["seed"]   # paired
    assert runs[0]["velocity_law"] == "hb" and runs[1]["velocity_law"] == "tbc"
    vel = load_spec("stability_velocity")
    grid = [r for r in expand(vel) if r["velocity_law"] == "hb" and r["plant"] == "rigid"]
    k1 = sorted({r["params"]["gains.velocity.hb.K_V1"] for r in grid})
    assert len(grid) == len(k1) ** 2 and k1[0] < 0.5 < 0.8 < k1[-1]   # small to past the paper's


def test_runs_rebuild_from_the_seed_and_reach_the_plant():
    spec = parse_spec(TINY)
    first, again = list(expand(spec)), list(expand(parse_spec(TINY)))
    assert first == again
    assert first[0]["params"] != first[2]["params"]   # another sample, other draws
    unc = scenario_of(spec, first[0]).uncertainty.make()
    p = first[0]["params"]
    t = 0.9
    want = [1 + a * math.sin(w * t + ph) for a, w, ph in
            zip(p["uncertainty.amplitude_i"], p["uncertainty.frequency_i"], p["uncertainty.phase_i"])]
    assert unc.factors(t) == pytest.approx(want, rel=1e-14)


def _campaign(spec, out, *extra):
    """The campaign through its script (worker processes need a __main__ that is not pytest's)."""
    proc = subprocess.run(_campaign_cmd(spec, out, *extra), capture_output=True, text=True, timeout=600)
    assert proc.returncode == 0, proc.stderr
    return pq.read_table(out / RESULTS)


def test_a_row_reproduces_from_its_seed(tmp_path, capsys):
    out = tmp_path / "out"
    table = _campaign(_spec_file(tmp_path), out, "--workers", "1")
    assert table.column("run_id").to_pylist() == [0, 1, 2, 3]
    row = _rows(out / RESULTS)[3]
    bag = tmp_path / "bag"
    assert cli.main(["--rerun", str(out), "3", "--bag", str(bag)]) == 0
    assert "rerun equals the row" in capsys.readouterr().out
    score = score_bag(bag)   # the bag's own score, read independently of the row
    # the row is the batched engine's; the bag the scalar simulator's: equal under the one rule
    steps = score["states"]
    assert same(score["altitude"]["rms_error"]["uncertain"], row["altitude_rms_uncertain"], steps)
    assert same(score["velocity"]["max_abs_error"]["nominal"], row["velocity_max_nominal"], steps)
    assert json.loads(json.dumps(score["metadata"]))["seed"] == row["seed"]


def test_every_bounded_row_of_a_robustness_campaign_reruns(tmp_path, capsys):
    """``campaign.py robustness --runs 10``: 20 runs of 100 s, both laws; --rerun re-flies
    each bounded row on the scalar simulator and finds it equal under the one equality rule
    (row 0 of ``--runs 4`` used to fail it at 2.6e-12 relative against a fixed 1e-12).
    ``--no-references``: the rule is about the laws' rows; the oracle bound's columns (on the
    numpy engine, three quarters of each rerun's time) are test_every_row_says_what_its_draw_allows's."""
    out = tmp_path / "out"
    proc = subprocess.run([sys.executable, str(SCRIPTS / "campaign.py"), "robustness", "--runs", "10", "--out",
                           str(out), "--no-progress", "--workers", "1", "--no-references"],
                          capture_output=True, text=True, timeout=900)
    assert proc.returncode == 0, proc.stderr
    rows = pq.read_table(out / RESULTS).to_pylist()
    bounded = [r for r in rows if r["bounded"]]
    assert len(rows) == 20 and {r["velocity_law"] for r in bounded} == {"hb", "tbc"}
    assert not set(REFERENCE_COLUMNS) & set(rows[0])   # the laws' rows only: no bound was flown
    for r in bounded:
        code = cli.main(["--rerun", str(out), str(r["run_id"]), "--bag", str(tmp_path / f"bag{r['run_id']}")])
        assert code == 0 and "rerun equals the row" in capsys.readouterr().out, r["run_id"]


def test_a_chunk_the_batch_refuses_flies_on_the_scalar_engine_and_says_so(monkeypatch, capsys):
    from hfv_campaign import engine

    def refuse(specs, **options):
        raise ValueError("a refusal for the test")

    monkeypatch.setattr(engine, "run_batch", refuse)
    spec = parse_spec({**TINY, "duration": 1.0, "samples": 1}, "t")
    runs = list(expand(spec))
    rows = run_rows(spec, runs)
    assert [r["run_id"] for r in rows] == [r["run_id"] for r in runs]
    assert all(math.isfinite(r["elevator_hf_rms_nominal"]) for r in rows)   # the scalar engine's trace column
    err = capsys.readouterr().err
    assert f"batched engine refused a chunk of {len(runs)} runs (a refusal for the test)" in err


def _same_rows(batched: list, scalar: list, rate: float) -> None:
    """The batched engine's rows are the scalar engine's under the one equality rule
    (hfv_sim.equality), wall time and step costs aside; no trace columns in a batched row."""
    for b, s in zip(batched, scalar):
        assert b.keys() == s.keys()
        assert math.isnan(b["velocity_step_us"]) and s["velocity_step_us"] > 0   # only the scalar engine times a run
        steps = round(s["simulated_s"] * rate) + 1
        for k in b:
            if k in TIMING_COLUMNS:
                continue
            if k in TRACE_COLUMNS:   # only the scalar engine keeps delta_e's trace
                assert math.isnan(b[k]), k
                continue
            assert same(b[k], s[k], steps), (k, b[k], s[k])


def test_the_batched_engine_gives_the_scalar_rows():
    """Both laws, independent per-coefficient factors with onset ramp and phase, rigid and flexible
    plants in one chunk, strong draws that make runs depart mid-batch: the default (batched)
    engine's rows are the scalar engine's."""
    spec = parse_spec({**TINY, "duration": 5.0, "samples": 2, "plants": ["flexible", "rigid"],
                       "vary": {**TINY["vary"], "uncertainty.start": 1.0, "uncertainty.amplitude": {"uniform": [0, 0.9]},
                                "uncertainty.frequency": {"uniform": [0.1, 8.0]}, "uncertainty.ramp": 0.3}})
    runs = list(expand(spec))
    batched, scalar = run_rows(spec, runs), run_rows(spec, runs, "scalar")
    departed = [r["run_id"] for r in scalar if not r["bounded"]]
    assert 0 < len(departed) < len(runs) and {r["plant"] for r in scalar} == {"flexible", "rigid"}
    assert batched[0]["wall_time"] == batched[2]["wall_time"]   # one batch (flexible, both laws): its time per run
    _same_rows(batched, scalar, scenario_of(spec, runs[0]).rate)


def test_drawn_onsets_share_one_batch_per_plant(monkeypatch):
    """A common factor (eq. 60's form) with drawn amplitude, frequency, phase and onset, both
    laws, flexible and rigid: one batch per plant whatever the onsets (the onset is the run's,
    the score's phase split too), every row the scalar engine's. (Grouped by onset, each draw
    flew a batch of its own: B = 2, the whole per-step cost for two runs.)"""
    from hfv_sim import batch

    widths = []
    fly = batch._run_group
    monkeypatch.setattr(batch, "_run_group", lambda runs, *engine: widths.append(len(runs)) or fly(runs, *engine))
    spec = parse_spec({**TINY, "duration": 2.0, "samples": 3, "uncertainty_mode": "common",
                       "plants": ["flexible", "rigid"],
                       "vary": {"uncertainty.start": {"uniform": [0.5, 1.5]},
                                "uncertainty.amplitude": {"uniform": [0.0, 0.4]},
                                "uncertainty.frequency": {"uniform": [0.1, 1.0]},
                                "uncertainty.phase": {"uniform": [0.0, 6.28]}}})
    runs = list(expand(spec))
    assert len({r["params"]["uncertainty.start"] for r in runs}) == 3 and len(runs) == 12
    batched = run_rows(spec, runs, references=False)   # the laws' batches only (not the bound's)
    assert sorted(widths) == [6, 6]
    scalar = run_rows(spec, runs, "scalar", references=False)
    assert all(r["bounded"] for r in scalar)
    _same_rows(batched, scalar, scenario_of(spec, runs[0]).rate)


def test_a_run_that_raises_is_a_row_with_its_reason(tmp_path):
    # a climb so large the trim fails at this altitude: every run raises, none is lost
    table = _campaign(_spec_file(tmp_path, samples=1, vary={"initial.altitude": 1.0e6}), tmp_path / "out",
                      "--workers", "1")
    rows = table.to_pylist()
    assert len(rows) == 2 and not any(r["bounded"] for r in rows)
    assert all(r["reason"].startswith("error: ") for r in rows)


def _campaign_cmd(spec, out, *extra):
    return [sys.executable, str(SCRIPTS / "campaign.py"), str(spec), "--out", str(out), "--no-progress", *extra]


def test_resume_after_sigkill_redoes_nothing_and_loses_nothing(tmp_path):
    spec = _spec_file(tmp_path, samples=10)      # 20 runs, one per part
    out = tmp_path / "out"
    proc = subprocess.Popen(_campaign_cmd(spec, out, "--workers", "1", "--chunk", "1"),
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, start_new_session=True)
    parts = out / "parts"
    try:
        _wait(lambda: len(list(parts.glob("chunk-*.parquet"))) >= 3, what="three finished parts")
    finally:
        os.killpg(proc.pid, signal.SIGKILL)
        proc.wait()
    before = {p.name: (p.stat().st_ino, p.stat().st_mtime_ns) for p in parts.glob("chunk-*.parquet")}
    assert 3 <= len(before) < 20
    for p in parts.glob("chunk-*.parquet"):
        pq.read_table(p)                           # every part on disk is whole
    done = subprocess.run(_campaign_cmd(spec, out, "--workers", "1"), capture_output=True, text=True, timeout=600)
    assert done.returncode == 0, done.stderr
    after = {p.name: (p.stat().st_ino, p.stat().st_mtime_ns) for p in parts.glob("chunk-*.parquet")}
    assert {k: after[k] for k in before} == before      # finished chunks were not flown again
    rows = _rows(out / RESULTS)
    assert [r["run_id"] for r in rows] == list(range(20))
    assert not list(parts.glob(".*tmp"))


@pytest.fixture
def dask_cluster(tmp_path):
    """A scheduler and two worker processes from scripts/, as a user starts them."""
    info = tmp_path / "scheduler.json"
    procs = [subprocess.Popen([sys.executable, str(SCRIPTS / "dask_scheduler.py"), "--port", "0",
                               "--no-dashboard", "--scheduler-file", str(info)],
                              stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, start_new_session=True)]
    try:
        _wait(lambda: info.exists() and info.stat().st_size > 0, what="the scheduler file")
        address = json.loads(info.read_text())["address"]
        procs.append(subprocess.Popen([sys.executable, str(SCRIPTS / "dask_worker.py"), address, "--nworkers", "2",
                                       "--no-dashboard"], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                                      start_new_session=True))
        yield address
    finally:
        for p in reversed(procs):
            os.killpg(p.pid, signal.SIGTERM)
        for p in reversed(procs):
            try:
                p.wait(timeout=30)
            except subprocess.TimeoutExpired:
                os.killpg(p.pid, signal.SIGKILL)
                p.wait()


def test_the_dask_path_gives_the_local_table(tmp_path, dask_cluster):
    spec = _spec_file(tmp_path)
    local = subprocess.run(_campaign_cmd(spec, tmp_path / "local", "--workers", "2"), capture_output=True,
                           text=True, timeout=600)
    assert local.returncode == 0, local.stderr
    remote = subprocess.run(_campaign_cmd(spec, tmp_path / "remote", "--scheduler", dask_cluster),
                            capture_output=True, text=True, timeout=600)
    assert remote.returncode == 0, remote.stderr
    assert _rows(tmp_path / "remote" / RESULTS) == _rows(tmp_path / "local" / RESULTS)


def test_another_campaign_in_the_same_out_is_refused(tmp_path, capsys):
    out = tmp_path / "out"
    _campaign(_spec_file(tmp_path, samples=1), out, "--workers", "1")
    assert cli.main([str(_spec_file(tmp_path, samples=1, seed=8)), "--out", str(out)]) == 2
    assert "holds another campaign" in capsys.readouterr().err
    with pytest.raises(SpecError):
        parse_spec({**TINY, "seed": -1})


def test_a_tiny_fwnn_size_campaign_has_the_step_cost_and_its_figure(tmp_path):
    """The built-in study cut to 2 sizes and 1 s: N and the layout reach both laws (scenario_of),
    every row carries each channel's median step cost, and the figure is written."""
    raw = load_spec("fwnn_size").raw
    raw = {**raw, "duration": 1.0, "vary": {"gains.*.hb.N": {"grid": [2, 10]}},
           "laws": [raw["laws"][0], {**raw["laws"][1], "vary": {**raw["laws"][1]["vary"],
                                                                 "gains.*.hb.centre_seed": 3}}]}
    spec = parse_spec(raw)
    runs = list(expand(spec))
    assert len(runs) == 2 * 2 + 2
    gains = scenario_of(spec, runs[-1]).gains
    want = {"N": 10.0, "centres": "random", "centre_seed": 3.0}
    assert gains["velocity"]["hb"] == want and gains["altitude"]["hb"] == want
    out = tmp_path / "out"
    path = tmp_path / "fwnn.yaml"
    path.write_text(yaml.safe_dump(raw))
    rows = _campaign(path, out, "--workers", "1").to_pylist()
    assert [(r["gains.*.hb.N"], r["gains.*.hb.centres"]) for r in rows] == [
        (2.0, "lattice"), (2.0, "halton"), (10.0, "lattice"), (10.0, "halton"), (2.0, "random"), (10.0, "random")]
    for r in rows:
        assert r["bounded"] and 0 < r["velocity_step_us"] < 1e5 and 0 < r["altitude_step_us"] < 1e5
    assert (out / "fwnn_size.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_the_default_chunk_is_capped_and_gives_every_worker_a_task():
    """At most DEFAULT_CHUNK runs per task (a larger batch is cheaper per run), a multiple of
    the workers' number of tasks, as equal as can be (2000 runs on 2 workers: 1000 each; 10000:
    six tasks, none flown alone at the end), at least one run; an explicit scheduler's size is
    unknown, so one worker is planned for."""
    from hfv_campaign.engine import DEFAULT_CHUNK, default_chunk
    from hfv_campaign.runner import planned_workers

    big = DEFAULT_CHUNK["batch"]
    assert default_chunk("batch", 2 * big, 2) == big
    assert default_chunk("batch", big, 2) == big // 2
    for runs, workers in ((5 * big, 2), (5 * big + 1, 2), (3 * big, 1), (7 * big, 3)):
        chunk = default_chunk("batch", runs, workers)
        tasks = -(-runs // chunk)
        assert chunk <= big and tasks % workers == 0, (runs, workers, chunk)
        assert runs - (tasks - 1) * chunk > chunk - tasks     # the last chunk is (nearly) as large as the others
    assert default_chunk("batch", 5 * big, 2) == -(-5 * big // 6)
    assert default_chunk("batch", 7, 2) == 4 and default_chunk("batch", 1, 8) == 1
    assert default_chunk("scalar", 100, 2) == DEFAULT_CHUNK["scalar"]
    assert planned_workers(3, None) == 3 and planned_workers(None, "tcp://h:1") == 1


def _worker_view():
    return os.environ.get("MALLOC_TRIM_THRESHOLD_"), os.environ.get("OMP_NUM_THREADS"), "hfv_campaign.engine" in sys.modules


def test_local_workers_keep_the_adaptive_allocator_one_thread_and_the_engine_imported(monkeypatch):
    """A LocalCluster's worker: no MALLOC_TRIM_THRESHOLD_ (the nanny's default, which makes every
    large numpy temporary a fresh mmap; runner.WORKER_CONFIG), BLAS/OpenMP pinned to one
    thread (the nanny's own setting, kept), the engine imported as it started (WORKER_PRELOAD)."""
    from hfv_campaign.runner import dask_client

    monkeypatch.delenv("MALLOC_TRIM_THRESHOLD_", raising=False)
    client, cluster = dask_client(1, None)
    try:
        assert list(client.run(_worker_view).values()) == [(None, "1", True)]
    finally:
        client.close()
        cluster.close()
    assert "MALLOC_TRIM_THRESHOLD_" not in os.environ      # not left in this process's environment either


def test_every_row_says_what_its_draw_allows():
    """The bound and the screen of each draw on every row (REFERENCE_COLUMNS), the same for the
    law pairs that fly one draw; every coefficient x 0.4 from 1 s needs delta_e beyond +20 deg:
    beyond authority from the first instant after the onset."""
    spec = parse_spec({**TINY, "duration": 2.0, "samples": 2}, "t")
    runs = list(expand(spec))
    rows = run_rows(spec, runs)
    for row in rows:
        assert set(REFERENCE_COLUMNS) <= set(row)
        assert row["flyable"] is True and row["bound_reason"] == "" and math.isnan(row["bound_departure_time"])
        assert row["bound_altitude_rms_nominal"] < 1.0 and row["screen_elevator_high_margin_deg"] > 0
    by_sample = {}
    for row in rows:
        by_sample.setdefault(row["sample"], []).append({c: row[c] for c in REFERENCE_COLUMNS})
    assert all(a == b for a, b in by_sample.values())
    weak = {"uncertainty.start": 1.0, "uncertainty.ramp": 0.0, "uncertainty.amplitude": 0.6,
            "uncertainty.frequency": 0.0, "uncertainty.phase": -1.5707963267948966}
    beyond = parse_spec({**TINY, "duration": 2.0, "samples": 1, "uncertainty_mode": "common", "vary": weak}, "t")
    row = run_rows(beyond, list(expand(beyond))[:1])[0]
    assert row["screen_beyond_t"] == 1.5 and row["screen_elevator_high_margin_deg"] < 0
