"""score: values against closed forms, phases, fallbacks, the verdict, tables, JSON, memory.

Its speed is a benchmark figure (benchmarks/bag_tools.py), not asserted here."""
import json
import math
import random
import tracemalloc

import numpy as np
import pytest

from hfv_sim import scoring
from hfv_tools import bag_io, score, synthetic

A_V, A_H = (1.0, 3.0), (10.0, 30.0)  # error amplitudes (nominal, uncertain) of the synthetic runs


@pytest.fixture(scope="module")
def run100(tmp_path_factory):
    """100 s at 100 Hz: errors are sines of 2 s period, 200 samples per period."""
    path = tmp_path_factory.mktemp("score") / "run100"
    synthetic.write_run(path, 100.0, error_nominal=(A_V[0], A_H[0]), error_uncertain=(A_V[1], A_H[1]))
    return path


def _closed_form(a_nominal, a_uncertain):
    """RMS of the sampled sine: sum of sin^2 over a full period of 200 samples is exactly 100.

    Nominal t <= 50 s is k = 0..5000: 25 periods plus one zero sample; uncertain is
    k = 5001..10000: 25 full periods.
    """
    nominal = a_nominal * math.sqrt(2500 / 5001)
    uncertain = a_uncertain * math.sqrt(0.5)
    whole = math.sqrt(2500 * (a_nominal ** 2 + a_uncertain ** 2) / 10001)
    return {"nominal": nominal, "uncertain": uncertain, "whole": whole}


def test_values_match_closed_forms(run100):
    r = score.score_bag(run100)
    assert r["uncertainty_start"] == 50.0 and r["states"] == 10001
    for channel, (an, au) in (("velocity", A_V), ("altitude", A_H)):
        expected = _closed_form(an, au)
        for phase in scoring.PHASES:
            assert r[channel]["rms_error"][phase] == pytest.approx(expected[phase], rel=1e-9)
        assert r[channel]["max_abs_error"]["nominal"] == pytest.approx(an, rel=1e-9)
        assert r[channel]["max_abs_error"]["uncertain"] == pytest.approx(au, rel=1e-9)
    # commands: 0.2 + 0.01 sin and 0.1 + 0.002 sin; total variation 4 x amplitude per period
    th, el = r["throttle"], r["elevator"]
    assert th["total_variation"] == pytest.approx(50 * 0.04, rel=1e-9)
    assert th["total_variation_by_phase"]["nominal"] == pytest.approx(1.0, rel=1e-9)
    assert th["total_variation_by_phase"]["uncertain"] == pytest.approx(1.0, rel=1e-9)
    assert el["total_variation"] == pytest.approx(50 * 0.008, rel=1e-9)
    assert th["mean"]["whole"] == pytest.approx(0.2, abs=1e-12)
    assert th["rms"]["uncertain"] == pytest.approx(math.sqrt(0.2 ** 2 + 0.01 ** 2 / 2), rel=1e-9)
    assert th["time_saturated"] == {"nominal": pytest.approx(2.0), "uncertain": 0.0, "whole": pytest.approx(2.0)}
    assert el["time_saturated"]["whole"] == 0.0
    assert th["law"] == el["law"] == "hb" and r["label"] == "hb"
    assert r["flexible"]["eta1"]["whole"] == pytest.approx(0.5) and r["flexible"]["eta2"]["uncertain"] == pytest.approx(0.25)
    assert r["bounded"]["ok"] and r["bounded"]["reason"] == ""


def test_phase_boundary_from_metadata(tmp_path):
    synthetic.write_run(tmp_path / "b", 10.0, t_u=4.0)
    r = score.score_bag(tmp_path / "b")
    assert r["uncertainty_start"] == 4.0
    # nominal k = 0..400: 2 periods plus a zero sample; uncertain k = 401..1000: 3 periods
    assert r["velocity"]["rms_error"]["nominal"] == pytest.approx(math.sqrt(200 / 401), rel=1e-9)
    assert r["velocity"]["rms_error"]["uncertain"] == pytest.approx(3.0 * math.sqrt(0.5), rel=1e-9)
    assert scoring.uncertainty_start({}) == 50.0
    assert scoring.uncertainty_start({"scenario": {"uncertainty": {"start": 60}}}) == 60.0


def test_errors_from_commands_without_references(tmp_path):
    path = tmp_path / "noref"
    with bag_io.BagWriter(path, {"uncertainty_start": 50.0}) as writer:
        for k in range(10001):
            fields = synthetic.signals(k, 100.0, 50.0)
            t_ns = k * 10_000_000
            for topic in ("/hfv/state", "/hfv/velocity/command", "/hfv/altitude/command"):
                writer.write(topic, t_ns, fields[topic])
    r = score.score_bag(path)
    assert r["velocity"]["error_source"] == "command tracking_error"
    assert r["velocity"]["rms_error"]["nominal"] == pytest.approx(_closed_form(*A_V)["nominal"], rel=1e-9)
    assert r["altitude"]["max_abs_error"]["uncertain"] == pytest.approx(A_H[1], rel=1e-9)


def test_matches_full_decoding_with_odd_layouts(tmp_path):
    """The struct fast path against rosbags' decoder: frame_ids and laws of varied lengths,
    references published before or after their state, random signals."""
    rng = random.Random(5)
    path = tmp_path / "odd"
    with bag_io.BagWriter(path, {"uncertainty_start": 1.0}) as writer:
        store = bag_io.typestore()
        for k in range(300):
            t_ns = k * 10_000_000
            order = ["/hfv/reference", "/hfv/state"] if k % 3 else ["/hfv/state", "/hfv/reference"]
            for topic in order + ["/hfv/velocity/command", "/hfv/altitude/command"]:
                msgtype = bag_io.TOPICS[topic]
                fields = {name: rng.uniform(7800, 7900) if typ == "float64" else 0
                          for name, typ in bag_io.fields_of(msgtype) if typ in ("float64",)}
                fields.update(step=k, altitude=rng.uniform(84000, 86000))
                if topic.endswith("command"):
                    fields.update(law="x" * rng.randint(0, 7), saturated=rng.random() < 0.2)
                    fields.pop("altitude")
                msg = bag_io.make_message(msgtype, t_ns, fields)
                msg.header.frame_id = "f" * rng.randint(0, 9)
                if topic == "/hfv/state":
                    msg.flight_path_angle = msg.pitch = msg.pitch_rate = msg.angle_of_attack = 0.01
                writer.write_raw(topic, t_ns, bytes(store.serialize_cdr(msg, msgtype)))
    r = score.score_bag(path)
    states, refs, cmds = {}, {}, {"/hfv/velocity/command": [], "/hfv/altitude/command": []}
    for topic, t, msg in bag_io.read_messages(path):
        if topic == "/hfv/state":
            states[msg.step] = (t / 1e9, msg.velocity, msg.altitude, msg.eta1)
        elif topic == "/hfv/reference":
            refs[msg.step] = (msg.velocity, msg.altitude)
        else:
            cmds[topic].append((t / 1e9, getattr(msg, "throttle", getattr(msg, "elevator", 0.0)), msg.saturated))
    t = np.array([states[k][0] for k in range(300)])
    ev = np.array([states[k][1] - refs[k][0] for k in range(300)])
    u = np.array([c[1] for c in cmds["/hfv/velocity/command"]])
    for phase, mask in (("nominal", t <= 1.0), ("uncertain", t > 1.0), ("whole", t >= 0)):
        assert r["velocity"]["rms_error"][phase] == pytest.approx(math.sqrt(np.mean(ev[mask] ** 2)), rel=1e-12)
        assert r["velocity"]["max_abs_error"][phase] == pytest.approx(np.max(np.abs(ev[mask])), rel=1e-12)
        assert r["throttle"]["rms"][phase] == pytest.approx(math.sqrt(np.mean(u[mask] ** 2)), rel=1e-12)
    assert r["throttle"]["total_variation"] == pytest.approx(np.sum(np.abs(np.diff(u))), rel=1e-12)
    n_sat = sum(c[2] for c in cmds["/hfv/velocity/command"])
    assert r["throttle"]["time_saturated"]["whole"] == pytest.approx(n_sat * 0.01, rel=1e-9)
    assert r["flexible"]["eta1"]["whole"] == pytest.approx(max(abs(s[3]) for s in states.values()))


def test_bounded_verdict(tmp_path):
    path = tmp_path / "diverged"
    with bag_io.BagWriter(path, {}) as writer:
        for k in range(100):
            v = 7846.0 if k < 60 else (9600.0 if k < 80 else math.nan)
            fields = {"step": k, "velocity": v, "altitude": 85000.0}
            writer.write("/hfv/state", k * 10_000_000, fields)
            writer.write("/hfv/reference", k * 10_000_000, {"step": k, "velocity": 7846.0, "altitude": 85000.0})
    r = score.score_bag(path)
    assert not r["bounded"]["ok"]
    assert r["bounded"]["reason"].startswith("velocity = 9600 outside") and "t = 0.600 s" in r["bounded"]["reason"]
    assert math.isnan(r["velocity"]["max_abs_error"]["whole"])


def test_multi_bag_table_and_wins(run100, tmp_path, capsys):
    worse = tmp_path / "tbc"
    synthetic.write_run(worse, 100.0, laws={"velocity": "tbc", "altitude": "tbc"},
                        error_nominal=(2.0, 20.0), error_uncertain=(6.0, 60.0))
    results = [score.score_bag(run100), score.score_bag(worse)]
    lines = {(name, phase): best for name, _, phase, _, best in score.wins(results)}
    assert lines[("velocity rms error", "uncertain")] == 0
    assert lines[("altitude max |error|", "nominal")] == 0
    assert lines[("throttle mean", "whole")] is None          # not a better-or-worse line
    assert lines[("throttle total variation", "whole")] is None  # a tie
    assert score.main([str(run100), str(worse)]) == 0
    out = capsys.readouterr().out
    row = next(line for line in out.splitlines() if line.startswith("velocity rms error") and "uncertain" in line)
    assert row.split()[-1] == "hb" and "tbc" in out and "lines won" in out


def test_json_keys(run100, tmp_path, capsys):
    assert score.main([str(run100), "--json"]) == 0
    obj = json.loads(capsys.readouterr().out)
    for key in ("velocity.rms_error.nominal", "velocity.rms_error.uncertain", "velocity.max_abs_error.uncertain",
                "altitude.rms_error.nominal", "altitude.rms_error.uncertain", "altitude.max_abs_error.uncertain",
                "throttle.total_variation", "elevator.total_variation"):
        value = obj
        for part in key.split("."):
            value = value[part]
        assert isinstance(value, float), key
    assert obj["bag"] == str(run100)
    assert score.main([str(run100), str(run100), "--json"]) == 0
    many = json.loads(capsys.readouterr().out)
    assert [o["bag"] for o in many] == [str(run100)] * 2


def test_bad_bags_exit_2(tmp_path, capsys):
    (tmp_path / "empty").mkdir()
    for bad in (tmp_path / "absent", tmp_path / "empty"):
        assert score.main([str(bad)]) == 2
        err = capsys.readouterr().err
        assert err.startswith("error: ") and err.count("\n") == 1 and str(bad) in err


def test_flat_memory(tmp_path, monkeypatch):
    """Peak memory barely grows with the bag's length: a few bytes of chunk index per extra
    message, not the messages (small blocks and chunks, as the recorder writes them, keep
    the test quick). A first, untraced run pays the one-time costs (type store, caches), so
    both traced runs measure the same thing whatever ran before in this process."""
    monkeypatch.setattr(score, "BLOCK", 256)
    paths = {}
    for seconds in (20.0, 60.0):
        paths[seconds] = tmp_path / f"run{seconds:g}"
        synthetic.write_run(paths[seconds], seconds, flush_every=100)
    score.score_bag(paths[20.0])
    peaks, counts = [], []
    for seconds, path in paths.items():
        tracemalloc.start()
        score.score_bag(path)
        peaks.append(tracemalloc.get_traced_memory()[1])
        tracemalloc.stop()
        with bag_io.open_bag(path) as bag:
            counts.append(bag.message_count)
    per_message = (peaks[1] - peaks[0]) / (counts[1] - counts[0])
    assert per_message < 16, f"peak memory grows with the bag: {peaks} for {counts} messages"


def _assert_same_score(a, b, path="score"):
    """Equal dicts: strings, ints and bools exactly, floats to 1e-12 relative (the two
    accumulate the same samples in different blocks, so sums may differ in the last bits)."""
    if isinstance(a, dict):
        assert set(a) == set(b), f"{path}: keys {sorted(set(a) ^ set(b))}"
        for k in a:
            _assert_same_score(a[k], b[k], f"{path}.{k}")
    elif isinstance(a, float) and isinstance(b, float):
        assert (a != a and b != b) or a == pytest.approx(b, rel=1e-12, abs=1e-300), f"{path}: {a} != {b}"
    else:
        assert a == b and type(a) is type(b), f"{path}: {a!r} != {b!r}"


@pytest.mark.parametrize("case", ["swap", "diverges"])
def test_score_result_equals_score_of_its_bag(case, tmp_path):
    """score_result(SimResult) gives the dict score_bag gives for the bag of the same run
    (but bag and metadata): a 60 s run across the uncertainty onset with a swap, and a run
    of the paper's printed altitude gains, which diverges (its bounded verdict and partial
    phases included)."""
    from hfv_control.scenario import load_scenario
    from hfv_sim.simulator import simulate
    from hfv_tools.sim_bag import write_bag

    sc = load_scenario()
    if case == "swap":
        res = simulate(sc, duration=60.0, swaps=[(30.0, "altitude", "tbc")])
        write_bag(res, str(tmp_path / "bag"))
    else:
        res = simulate(sc, duration=20.0, gains={"altitude": {"hb": {"gain_set": "paper"}}})
        write_bag(res, str(tmp_path / "bag"))
        assert res.diverged
    from_bag = score.score_bag(tmp_path / "bag")
    mine = scoring.score_result(res)
    for r in (from_bag, mine):
        r.pop("bag"), r.pop("metadata")
    _assert_same_score(mine, from_bag)
    assert mine["bounded"]["ok"] is (case == "swap")
