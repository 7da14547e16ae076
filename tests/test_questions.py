"""Issue 13's open questions (studies sampling, flex_sweep, noise, readings): their spec keys
refused in one line, the flexible-data scales against the linearised plant's modes (closed
forms), the chattering metric against closed forms, the measured y_dot's elevator feedthrough
against its closed form, and each study's spec loaded and a slice flown."""
import dataclasses
import math

import numpy as np
import pytest
import yaml

from hfv_campaign import cli
from hfv_campaign.engine import TRACE_COLUMNS, run_rows
from hfv_campaign.figures import draw, elevator_ratio_excess
from hfv_campaign.spec import SpecError, expand, load_spec, parse_spec, plant_of, scenario_of
from hfv_control.laws.tuned import read_gain_sets
from hfv_control.nominal import NominalModel
from hfv_sim.scoring import chattering, score_result
from hfv_sim.simulator import simulate
from hfv_sim.stability import closed_loop_modes, largest_stable_gain, max_real
from hfv_plant.linearize import linearize
from hfv_plant.params import UNCERTAIN_COEFFICIENTS, ModelDataError, load_params
from hfv_plant.plant import Plant
from hfv_plant.sensors import TYPICAL_ERRORS
from hfv_plant.trim import trim
from hfv_plant.uncertainty import Uncertainty

BASE = {"name": "q", "scenario": "paper", "duration": 1.0, "laws": [{"velocity": "hb", "altitude": "hb"}]}


def _cli_error(tmp_path, capsys, vary) -> str:
    path = tmp_path / "spec.yaml"
    path.write_text(yaml.safe_dump({**BASE, "vary": vary}))
    out = tmp_path / "out"
    assert cli.main([str(path), "--out", str(out)]) == 2
    assert not out.exists()
    err = capsys.readouterr().err
    assert err.count("\n") == 1, err
    return err


@pytest.mark.parametrize("vary, message", [
    ({"rate": -5}, "vary.rate: must be > 0 Hz, got -5"),
    ({"rate": {"uniform": [0.0, 200.0]}}, "vary.rate: must be > 0 Hz, got 0"),
    ({"substeps": 2.5}, "vary.substeps: must be an integer >= 1, got 2.5"),
    ({"substeps": {"grid": [2, 0]}}, "vary.substeps: must be an integer >= 1, got 0"),
    ({"plant.psi_scale": -0.5}, "psi_scale (scales psi1_tilde and psi2_tilde (inertial coupling)) must be a finite "
                                "number >= 0, got -0.5"),
    ({"plant.omega2_scale": {"grid": [1.0, 0.0]}}, "omega2_scale (scales omega2 (second mode's frequency)) must be "
                                                    "a finite number > 0, got 0.0"),
    ({"plant.omega2_scale": {"uniform": [-1.0, 2.0]}}, "must be a finite number > 0, got -1.0"),
    ({"plant.zeta_scale": 2.0}, "unknown plant-data key 'plant.zeta_scale'; allowed: plant.psi_scale, "
                                "plant.omega2_scale"),
    ({"gains.altitude.hb.gain_set": "papr"}, "'papr' unknown; allowed: paper, paper_synthetic"),
    ({"plant.psi_scale": "big"}, "vary.plant.psi_scale: must be a finite number, got 'big'"),
    ({"sensors.typical": {"grid": [0.0, -0.1]}}, "vary.sensors.typical: must be >= 0, got -0.1"),
    ({"sensors.seed": 1.5}, "vary.sensors.seed: must be an integer >= 0, got 1.5"),
    ({"sensors.noise": 1.0}, "unknown parameter 'sensors.noise'"),
])
def test_a_bad_question_key_is_one_line_and_exit_2(tmp_path, capsys, vary, message):
    assert message in _cli_error(tmp_path, capsys, vary)


def test_the_flexible_scales_and_their_errors():
    p = load_params()
    q = p.scaled_flexible(psi_scale=1.5, omega2_scale=0.7)
    assert (q.psi1_tilde, q.psi2_tilde, q.omega2) == (1.5 * p.psi1_tilde, 1.5 * p.psi2_tilde, 0.7 * p.omega2)
    assert (q.omega1, q.zeta1, q.zeta2, q.coefficients) == (p.omega1, p.zeta1, p.zeta2, p.coefficients)
    assert q.k1 == pytest.approx(1 + (1.5 * 150.0) ** 2 / p.Iyy, rel=1e-15)
    assert p.scaled_flexible() == p and p.scaled_flexible(0.0).psi1_tilde == 0.0
    for kwargs, text in (({"psi_scale": -1.0}, ">= 0, got -1.0"), ({"omega2_scale": 0.0}, "> 0, got 0.0"),
                         ({"omega2_scale": math.nan}, "got nan"), ({"psi_scale": True}, "got True")):
        with pytest.raises(ModelDataError, match=text.replace("(", r"\(")):
            p.scaled_flexible(**kwargs)


def test_omega2_scale_moves_the_linearised_mode_to_omega2_times_the_scale():
    """psi = 0 decouples the modes from the rigid body (the forces have no eta terms), so mode 2
    of the linearised plant is exactly -zeta w +- i w sqrt(1 - zeta^2), w = 53.92 x 1.3."""
    p = load_params()
    q = p.scaled_flexible(psi_scale=0.0, omega2_scale=1.3)
    w, z = 53.92 * 1.3, p.zeta2
    poles = linearize(trim(7846.4, 85000.0, q)).poles()
    expected = complex(-z * w, w * math.sqrt(1 - z * z))
    assert np.min(np.abs(poles - expected)) < 1e-6 * w
    # stability.py's sampled closed loop (HB defaults): the decoupled mode is not fed back, so it
    # is there too, up to the RK4 step's error (w h = 0.35 for h = 5 ms: ~1e-5)
    assert np.min(np.abs(closed_loop_modes(plant_params=q) - expected)) < 1e-3 * w


@pytest.mark.parametrize("psi, om", [(1.41, 0.7), (2.0, 1.5)])
def test_coupled_modes_follow_the_inertia_matrix(psi, om):
    """With the couplings, the structural frequencies are the generalized eigenvalues of
    (diag(w1^2, w2^2), [[k1, c12], [c12, k2]]) of eqs. 6-7 by hand; the aerodynamic moment
    shifts them by < 1 % in the linearised plant."""
    q = load_params().scaled_flexible(psi, om)
    I = q.Iyy
    ps1, ps2 = q.psi1_tilde, q.psi2_tilde
    mass = np.array([[1 + ps1 ** 2 / I, ps1 * ps2 / I], [ps1 * ps2 / I, 1 + ps2 ** 2 / I]])
    w = np.sqrt(np.sort(np.linalg.eigvals(np.linalg.solve(mass, np.diag([q.omega1 ** 2, q.omega2 ** 2]))).real))
    poles = linearize(trim(7846.4, 85000.0, q)).poles()
    for wi in w:
        assert np.min(np.abs(np.abs(poles) / wi - 1)) < 0.01
    assert np.max(np.abs(w / [q.omega1, q.omega2] - 1)) > 0.03   # the coupling moves them more than the tolerance


def test_largest_stable_gain_brackets_the_crossing():
    """The returned K_h is stable and 1 % more is not (max Re s of the sampled loop, computed
    again here); a loop stable over the whole range (rigid plant, model rates) gives inf, one
    unstable at its lowest value gives 0."""
    p = load_params()
    g = read_gain_sets()["tuned_2026_12_16"][("altitude", "hb")]   # a crossing within 0.5-50 (today's: none)
    K = largest_stable_gain("K_h", low=0.5, high=50.0, plant_params=p, altitude_gains=g)
    assert 0.5 < K < 50.0
    assert max_real(closed_loop_modes(altitude_gains={**g, "K_h": K}, plant_params=p)) < 0
    assert max_real(closed_loop_modes(altitude_gains={**g, "K_h": K * 1.0101}, plant_params=p)) >= 0
    assert largest_stable_gain("K_h", low=1.0, high=5.0, plant_params=p.rigid(),
                               altitude_gains={"derivatives": "model"}) == math.inf
    assert largest_stable_gain("K_h", low=1.0, high=5.0, plant_params=p.scaled_flexible(2.0), altitude_gains=g) == 0.0


def test_plant_of_applies_the_scales_and_the_batch_flies_them():
    spec = parse_spec({**BASE, "duration": 2.0, "plants": ["flexible", "rigid"],
                       "laws": [{"velocity": "hb", "altitude": "hb"}, {"velocity": "tbc", "altitude": "tbc"}],
                       "vary": {"plant.psi_scale": {"grid": [1.0, 2.0]}, "plant.omega2_scale": 0.7,
                                "uncertainty.start": 1.0}})
    runs = list(expand(spec))
    p = load_params()
    for run in runs:
        data = plant_of(run)
        base = p.rigid() if run["plant"] == "rigid" else p
        assert data.omega2 == pytest.approx(0.7 * p.omega2, rel=1e-15)
        assert data.psi1_tilde == base.psi1_tilde * run["params"]["plant.psi_scale"]
    batched, scalar = run_rows(spec, runs), run_rows(spec, runs, "scalar")
    for b, s in zip(batched, scalar):
        assert all(math.isnan(b[k]) for k in TRACE_COLUMNS) and all(math.isfinite(s[k]) for k in TRACE_COLUMNS)
        for k in ("altitude_rms_nominal", "elevator_tv", "elevator_tv_per_s_nominal", "elevator_tv_per_s_uncertain"):
            assert b[k] == pytest.approx(s[k], rel=1e-12), k
    flex = [r for r in scalar if r["plant"] == "flexible" and r["altitude_law"] == "hb"]
    assert flex[0]["elevator_tv"] != pytest.approx(flex[1]["elevator_tv"], rel=1e-6)   # psi 1 vs 2: another plant
    unscaled = simulate(scenario_of(spec, runs[0]), plant_params=None)   # omega2 unscaled
    assert score_result(unscaled)["elevator"]["total_variation"] != pytest.approx(flex[0]["elevator_tv"], rel=1e-6)


def test_rate_and_substeps_reach_the_scenario():
    spec = parse_spec({**BASE, "vary": {"rate": {"grid": [100, 1000]}, "substeps": 3,
                                        "gains.altitude.hb.gain_set": "paper_synthetic"}})
    scs = [scenario_of(spec, r) for r in expand(spec)]
    assert [(s.rate, s.substeps) for s in scs] == [(100.0, 3), (100.0 * 10, 3)]
    assert scs[0].gains["altitude"]["hb"] == {"gain_set": "paper_synthetic"}


def test_sensor_errors_reach_the_run():
    """sensors.typical scales every sensor's TYPICAL_ERRORS; the seed changes the noise only
    where there is noise; the same seed gives both laws the same run of noise."""
    spec = parse_spec({**BASE, "duration": 1.0, "engine": "scalar",
                       "vary": {"sensors.typical": {"grid": [0.0, 0.3]}, "sensors.seed": {"grid": [1, 2]}}})
    runs = list(expand(spec))
    sc = scenario_of(spec, runs[2])
    assert runs[2]["params"] == {"sensors.typical": 0.3, "sensors.seed": 1.0} and sc.sensors.seed == 1
    for name, e in TYPICAL_ERRORS.items():
        got = sc.sensors.errors[name]
        assert (got.noise, got.bias, got.bias_std) == pytest.approx((0.3 * e.noise, 0.3 * e.bias, 0.3 * e.bias_std))
    de = [simulate(scenario_of(spec, r)).command["altitude"] for r in runs]
    assert np.array_equal(de[0], de[1])                          # noise-free: the seed changes nothing
    assert not np.array_equal(de[2], de[3]) and not np.array_equal(de[0], de[2])
    rows = run_rows(spec, runs[2:3])                              # noisy runs fly (scalar engine)
    assert rows[0]["bounded"] and rows[0]["elevator_tv_per_s_nominal"] > 0


def test_chattering_of_signals_in_closed_form():
    dt, A = 1e-3, 0.1
    k = np.arange(100_001)
    alternating = A * (-1.0) ** k                    # +-A every step: TV 2A per step
    c = chattering(alternating, dt, 50.0, 100.0)
    assert c["tv_per_s"] == pytest.approx(2 * A / dt, rel=1e-12)
    assert c["hf_rms"] == pytest.approx(A, rel=1e-3)
    f0 = 25.0                                        # square wave +-A: 2 jumps of 2A per period
    square = A * np.where((k * dt * f0) % 1.0 < 0.5, 1.0, -1.0)
    c = chattering(square, dt, 50.0, 100.0)
    assert c["tv_per_s"] == pytest.approx(4 * A * f0, rel=1e-9)
    assert c["hf_rms"] == pytest.approx(A, rel=1e-3)   # a zero-mean square wave at 25 Hz: all above 10 Hz
    slow = 0.1 * np.sin(2 * np.pi * 0.1 * k * dt)
    tone = 1e-3 * np.sin(2 * np.pi * 20.0 * k * dt)
    assert chattering(slow, dt, 50.0, 100.0)["hf_rms"] < 1e-6
    assert chattering(slow + tone, dt, 50.0, 100.0)["hf_rms"] == pytest.approx(1e-3 / math.sqrt(2), rel=1e-3)
    # TV of a sine: 4 x amplitude per period
    assert chattering(slow, dt, 50.0, 100.0)["tv_per_s"] == pytest.approx(4 * 0.1 * 0.1, rel=1e-3)
    assert math.isnan(chattering(slow, dt, 200.0, 300.0)["tv_per_s"])


def test_chattering_counts_a_phase_as_the_score_does():
    """Its total variation of each phase, times the phase's increments and dt, is the score's."""
    spec = parse_spec({**BASE, "duration": 2.0, "vary": {"uncertainty.start": 1.0}})
    res = simulate(scenario_of(spec, next(expand(spec))))
    tv = score_result(res)["elevator"]["total_variation_by_phase"]
    u, n = res.command["altitude"], len(res.command["altitude"])
    assert n == 200
    assert chattering(u, res.dt, -math.inf, 1.0)["tv_per_s"] * 100 * res.dt == pytest.approx(tv["nominal"], rel=1e-12)
    assert chattering(u, res.dt, 1.0, math.inf)["tv_per_s"] * 99 * res.dt == pytest.approx(tv["uncertain"], rel=1e-12)


def _lift_scaled(f: float):
    p = load_params()
    return dataclasses.replace(p, coefficients=dict(p.coefficients, CL_delta_e=p.coefficients["CL_delta_e"] * f))


@pytest.mark.parametrize("f_lift", [0.7, 1.3])
def test_the_measured_y_dot_keeps_the_elevator_lift_the_nominal_synthetic_gain_does_not_cancel(f_lift):
    """y_dot = gamma_dot - k Q_dot from the sensors (k: the nominal C_L^de I_yy / (m V c_bar c_e))
    at the trim: scaling the true C_L^de by f changes d y_dot / d delta_e by exactly
    (f - 1) qbar S C_L^de / (m V), the lift's share of gamma_dot (the accelerometers' combination
    a_x sin(alpha) + a_n cos(alpha) = (T sin(alpha) + L) / m; Q_dot does not see C_L^de)."""
    p0 = load_params()
    tr = trim(7846.4, 85000.0, p0)
    V, h = tr.x[0], tr.x[1]
    nominal = NominalModel(p0)
    k = nominal.synthetic_gain(V)

    def slope(params) -> float:
        def y_dot(de):
            m = Plant(params, uncertainty=Uncertainty.off()).reset(tr.x, held=(tr.Phi, de)).measurement
            return m.gamma_dot - k * m.Q_dot
        d = 1e-4
        return (y_dot(tr.delta_e + d) - y_dot(tr.delta_e - d)) / (2 * d)

    qbar = 0.5 * nominal.rho(h) * V * V
    want = (f_lift - 1.0) * qbar * p0.S * p0.coefficients["CL_delta_e"] / (p0.m * V)
    assert slope(_lift_scaled(f_lift)) - slope(p0) == pytest.approx(want, rel=1e-6)


@pytest.mark.parametrize("law", ["hb", "tbc"])
def test_measured_rates_lose_the_loop_when_the_elevator_lift_outgrows_the_synthetic_gain(law):
    """The sampled closed loop at the trim (the 2026-12-16 winners, §4's gains; the re-tuning's
    screen of C_L^de alone refuses this): on measured rates stable at the nominal C_L^de and
    below it, unstable at 1.3x; on the model's rates stable at 1.3x."""
    g = {ch: read_gain_sets()["tuned_2026_12_16"][(ch, law)] for ch in ("velocity", "altitude")}

    def worst(f, reading):
        return max_real(closed_loop_modes(law, law, g["velocity"], {**g["altitude"], "derivatives": reading},
                                          plant_params=_lift_scaled(f)))

    assert worst(1.0, "measured") < 0 and worst(0.8, "measured") < 0
    assert worst(1.3, "measured") > 0.5
    assert worst(1.3, "model") < 0


def test_the_elevator_ratio_excess_of_a_draw_in_closed_form():
    """C_L^de and c_e on the same sine, amplitudes 0.3 and 0.2, peaking at t = 60 s (after the
    2 s onset ramp from 50 s): the largest f_L / f_e - 1 is 1.3 / 1.2 - 1, whether the run
    departed or not (a property of the draw); a window that ends at 55 s, before the peak,
    gives less; no perturbation gives 0."""
    n = len(UNCERTAIN_COEFFICIENTS)
    iL, ie = UNCERTAIN_COEFFICIENTS.index("CL_delta_e"), UNCERTAIN_COEFFICIENTS.index("c_e")
    amp = [0.0] * n
    amp[iL], amp[ie] = 0.3, 0.2
    w, phase = 0.5, math.pi / 2 - 0.5 * 60.0
    rows = [(amp, True, math.nan), (amp, False, 55.0), ([0.0] * n, True, math.nan)]
    c = {"run_id": np.arange(3), "bounded": np.array([r[1] for r in rows]),
         "departure_time": np.array([r[2] for r in rows]), "uncertainty.ramp": np.full(3, 2.0),
         "uncertainty.amplitude_i": [r[0] for r in rows], "uncertainty.frequency_i": [[w] * n] * 3,
         "uncertainty.phase_i": [[phase] * n] * 3}
    got = elevator_ratio_excess(c, 50.0, 100.0, samples=48001)
    assert got[0] == pytest.approx(1.3 / 1.2 - 1.0, rel=1e-7) and got[1] == got[0]
    assert got[2] == 0.0
    assert 0.0 < elevator_ratio_excess(c, 50.0, 55.0)[0] < got[0] - 0.02


@pytest.mark.parametrize("study", ["sampling", "flex_sweep", "noise", "readings"])
def test_each_question_study_loads_and_a_slice_flies(tmp_path, study):
    spec = load_spec(study)
    runs = list(expand(spec))
    assert len(runs) == {"sampling": 96, "flex_sweep": 210, "noise": 32, "readings": 1600}[study]
    short = parse_spec({**spec.raw, "duration": 1.5}, study)
    pick = [r for r in expand(short) if r["run_id"] in (0, len(runs) - 1)]
    rows = run_rows(short, pick, short.engine)
    assert [r["run_id"] for r in rows] == [0, len(runs) - 1]
    for row, run in zip(rows, pick):
        assert not row["reason"].startswith("error"), row["reason"]
        for path, value in run["params"].items():
            assert row[path] == value
    if study == "sampling":
        assert rows[0]["rate"] == 100.0 and rows[1]["rate"] == 300.0
        assert all(math.isfinite(r["elevator_hf_rms_nominal"]) for r in rows)   # the scalar engine keeps the trace
    import pyarrow as pa

    from hfv_campaign.runner import schema

    written = draw(pa.Table.from_pylist(rows, schema=schema(short)), short, tmp_path)
    assert written and all(p.stat().st_size > 0 for p in written)
