"""The altitude laws' two readings of their rates (gain ``derivatives``: measured, model):
the measured xi1 against finite differences of the true motion, both readings flown, the
estimator's states in the linearisation, bumpless switches, sensor noise from the scenario."""
import dataclasses
import math

import numpy as np
import pytest

from hfv_control.laws import PlantState, ReferenceSample, make_law
from hfv_control.reference import ReferenceGenerator
from hfv_control.scenario import ScenarioError, load_scenario, parse_scenario
from hfv_sim.simulator import default_params, initial_inputs, initial_state, law_factory, simulate
from hfv_sim.stability import closed_loop_modes, max_real
from hfv_plant.plant import Plant
from hfv_plant.sensors import TYPICAL_ERRORS, SensorConfig, measurement
from hfv_plant.uncertainty import Uncertainty

SC = load_scenario()


@pytest.fixture(scope="module")
def flights():
    """The paper scenario with eq. 60, both laws under both readings (about 8 s), at the hand-set
    gains (gain set untuned: the numbers below were measured with them, before the tuning)."""
    return {(law, reading): simulate(SC, law, law, gains=_untuned(law, derivatives=reading))
            for law in ("hb", "tbc") for reading in ("measured", "model")}


def _untuned(law, **altitude):
    return {"velocity": {law: {"gain_set": "untuned"}}, "altitude": {law: {"gain_set": "untuned", **altitude}}}


def test_the_measured_reading_is_the_default_and_both_fly(flights):
    """Uncertain phase (50-100 s) altitude RMS: the model's rates under eq. 60 cost HB 19.9 ft
    and TBC 6.1 ft; measured, 1.48 ft and 0.75 ft (measured on this tree). Nominal phase:
    both readings under 0.4 ft (the observer's lag costs HB 0.37 against 0.23 ft)."""
    for law in ("hb", "tbc"):
        assert make_law("altitude", law, 0.01).gains["derivatives"] == "measured"
        meas, model = (flights[law, r].summary() for r in ("measured", "model"))
        assert not flights[law, "measured"].diverged and not flights[law, "model"].diverged
        assert meas["nominal"]["h"][0] < 0.4 and model["nominal"]["h"][0] < 0.4
        assert meas["uncertain"]["h"][0] < 2.0 and model["uncertain"]["h"][0] > 5.0, law
        assert meas["uncertain"]["h"][0] < model["uncertain"]["h"][0] / 4.0
    # the default scenario flies the measured reading: the same run as pinning it
    default = simulate(SC, "hb", "hb", duration=5.0, gains=_untuned("hb"))
    np.testing.assert_array_equal(default.command["altitude"], flights["hb", "measured"].command["altitude"][:500])


def _true_rate(res, k, factor_unc, kappa, ref):
    """The true e_dot = d/dt (gamma - k(V) Q - gamma_d) at t_k (the left limit: the inputs of
    step k-1 held), by 4th-order central differences of the plant integrated at 4 kHz from
    x_{k-1} (not the sensors' equations), gamma_d written out by hand."""
    p = default_params()
    rate = 4000.0
    h = 1.0 / rate
    n = int(round(rate * res.dt))
    plant = Plant(p, uncertainty=factor_unc, rate=rate, substeps=1)
    plant.reset(res.x[k - 1], step=(k - 1) * n)
    u = (res.Phi_applied[k], res.de_applied[k])
    xs = [plant.step(*u).x for _ in range(n + 2)][n - 3:]      # t_k - 2h ... t_k + 2h, all under u
    c = p.coefficients
    e = []
    for i, x in enumerate(xs):
        t = res.t[k] + (i - 2) * h
        r = ref.sample(0, t)
        kV = c["CL_delta_e"] * p.Iyy / (p.m * x[0] * p.cbar * c["c_e"])
        gd = math.asin((r.h_dot - (x[1] - r.h) / kappa) / x[0])
        e.append(x[2] - kV * x[4] - gd)
    return (e[0] - 8 * e[1] + 8 * e[3] - e[4]) / (12 * h)


def test_measured_xi1_is_the_true_error_rate_along_a_trajectory(flights):
    """HB, paper scenario, eq. 60 on, t = 52, 54, ..., 98 s: replayed through a fresh law from
    the recorded states and sensor readings (its commands equal the flight's), the measured
    xi1 is the true e_h' within 1e-3 rad/s, RMS 3e-4 (measured: max 6.0e-4 at t = 88 s, RMS
    1.95e-4; at t = 52-60 s under 1.6e-5: the observer's lag and the notches; the worst where
    the factor nears 1.4 and the loop oscillates at 7.5 rad/s, close to the observer's 10 rad/s),
    while the model's xi1 at the same states is off by RMS 1.5e-3 (max 2.6e-3)."""
    res = flights["hb", "measured"]
    law = law_factory(SC, "altitude", res.dt, _untuned("hb")["altitude"])("hb")   # the flight's gains
    model = law_factory(SC, "altitude", res.dt)("hb")   # only its geometry is used
    g = default_params().g
    ref = ReferenceGenerator(SC)
    checks = set(range(5200, 10000, 200))
    errs, model_errs = [], []
    for k in range(len(res.t) - 1):
        s = PlantState(k, res.t[k], *res.x[k], res.alpha[k], res.qbar[k], res.factor[k], res.Phi_applied[k],
                       res.de_applied[k], measurement(res.sensed[k], g))
        r = ReferenceSample(k, res.t[k], *res.ref[k])
        if k in checks:
            xi1 = law._terms(s, r)[1]
            true = _true_rate(res, k, Uncertainty(), law.gains["kappa_h"], ref)
            _, _, y, y1, _, _, _, gd = model.geo.evaluate(s, r, law.cross)
            errs.append(xi1 - true)
            model_errs.append(y1 - gd.d1 - true)
        assert law.step(s, r).value == res.command["altitude"][k]
    errs, model_errs = np.abs(errs), np.abs(model_errs)
    rms, model_rms = np.sqrt(np.mean(errs ** 2)), np.sqrt(np.mean(model_errs ** 2))
    assert errs.max() < 1e-3 and rms < 3e-4 and rms < model_rms / 5.0
    assert errs[:5].max() < 3e-5          # factor near 1 (t = 52-60 s): the observer's lag only


def test_tbc_uses_the_same_measured_rate(flights):
    """TBC's stage 1 y_dot is the same observer's: under eq. 60 (t = 56, 60, ..., 96 s) its
    estimate minus gamma_d' is the true e_dot within 1e-4 rad/s."""
    res = flights["tbc", "measured"]
    law = law_factory(SC, "altitude", res.dt, _untuned("tbc")["altitude"])("tbc")   # the flight's gains
    g = default_params().g
    ref = ReferenceGenerator(SC)
    errs = []
    for k in range(len(res.t) - 1):
        s = PlantState(k, res.t[k], *res.x[k], res.alpha[k], res.qbar[k], res.factor[k], res.Phi_applied[k],
                       res.de_applied[k], measurement(res.sensed[k], g))
        r = ReferenceSample(k, res.t[k], *res.ref[k])
        if k % 400 == 0 and k > 5200:
            x, gd = law._front(s, r)[:2]
            errs.append(law._posts["y"][0] - gd.d1 - _true_rate(res, k, Uncertainty(), 12.0, ref))
        assert law.step(s, r).value == res.command["altitude"][k]
    assert np.abs(errs).max() < 1e-4


def test_a_state_without_readings_is_refused_by_the_measured_reading_only():
    x0, (Phi, de) = initial_state(SC), initial_inputs(SC)
    s = PlantState(0, 0.0, *x0, x0[3] - x0[2], 0.0, 1.0, Phi, de)
    r = ReferenceSample(0, 0.0, x0[0], 0, 0, x0[1], 0, 0, 0, 0)
    for law in ("hb", "tbc"):
        with pytest.raises(ValueError, match="needs the sensors' readings"):
            make_law("altitude", law, 0.01).step(s, r)
        assert make_law("altitude", law, 0.01, derivatives="model").step(s, r).value == pytest.approx(de, rel=1e-9)
    with pytest.raises(ValueError, match="derivatives' must be one of measured, model"):
        make_law("altitude", "hb", 0.01, derivatives="true")
    with pytest.raises(ValueError, match="order_d must be an integer in 2..5"):
        make_law("altitude", "tbc", 0.01, order_d=6)


@pytest.mark.parametrize("law", ["hb", "tbc"])
def test_the_linearisation_holds_the_estimator_states(law):
    """Flexible plant at the initial trim, the 2026-12-16 winners (HB's 2026-12-22 gains,
    tuned on measured rates, are unstable on the model's: +0.44 1/s): both readings stable; measured, the observer's and notches' states are in the
    loop (HB: 3 observers x 3 + 2 notches x 2, TBC: 3 + 4)."""
    from hfv_control.laws.tuned import read_gain_sets
    g = {ch: read_gain_sets()["tuned_2026_12_16"][(ch, law)] for ch in ("velocity", "altitude")}
    meas = closed_loop_modes(law, law, g["velocity"], g["altitude"])
    model = closed_loop_modes(law, law, g["velocity"], {**g["altitude"], "derivatives": "model"})
    assert max_real(meas) < -0.04 and max_real(model) < -0.08
    assert len(meas) - len(model) == {"hb": 13, "tbc": 7}[law]


@pytest.mark.parametrize("src,dst", [("hb", "tbc"), ("tbc", "hb")])
def test_bumpless_switch_between_readings_and_laws(src, dst):
    sc = dataclasses.replace(SC, gains={"altitude": {src: {"derivatives": "model"}}})
    res = simulate(sc, "hb", src, duration=12.0, swaps=[(8.0, "altitude", dst)])
    e = res.events[0]
    assert e["to_law"] == dst and not res.diverged
    assert abs(e["command_after"] - e["command_before"]) <= 1e-12 * max(1.0, abs(e["command_before"]))


def test_sensor_noise_comes_from_the_scenario_and_reproduces_from_its_seed():
    base = {"name": "noisy", "initial": {"velocity": 7846.4, "altitude": 85000.0}, "duration": 2.0,
            "reference": {"velocity": {}, "altitude": {}}, "laws": {"velocity": "hb", "altitude": "hb"}}
    sc = parse_scenario(dict(base, sensors={"seed": 3, "typical": 0.1, "errors": {"h": {"noise": 2.0}}}))
    assert sc.sensors.seed == 3 and sc.sensors.errors["h"].noise == 2.0
    assert sc.sensors.errors["a_n"].noise == pytest.approx(0.1 * TYPICAL_ERRORS["a_n"].noise)
    a, b = simulate(sc), simulate(sc)
    clean = simulate(parse_scenario(base))
    np.testing.assert_array_equal(a.command["altitude"], b.command["altitude"])
    np.testing.assert_array_equal(a.x, b.x)
    assert np.abs(a.command["altitude"] - clean.command["altitude"]).max() > 0
    assert (a.sensed[:, 6] - a.x[:, 1]).std() == pytest.approx(2.0, rel=0.1)   # h's noise
    assert np.array_equal(clean.sensed[:, 6], clean.x[:, 1])                        # noise-free: the state
    with pytest.raises(ScenarioError, match="sensors: .*unknown sensor"):
        parse_scenario(dict(base, sensors={"errors": {"pitot": {"noise": 1.0}}}))
    with pytest.raises(ScenarioError, match="sensors.errors.h: unknown key"):
        parse_scenario(dict(base, sensors={"errors": {"h": {"sigma": 1.0}}}))
    with pytest.raises(ScenarioError, match="seed"):
        parse_scenario(dict(base, sensors={"seed": -1}))
    assert SensorConfig(TYPICAL_ERRORS).scaled(0.0).exact


def test_state_message_carries_the_readings_in_sensor_order(tmp_path):
    """contract.SENSED_FIELDS names hfv_plant.sensors.SENSORS in order; a run's bag holds each
    state's readings, and the controller's conversion gives back the plant's Measurement."""
    from hfv_control.controller_node import plant_state
    from hfv_plant.sensors import SENSORS
    from hfv_runtime.contract import SENSED_FIELDS
    from hfv_tools.bag_io import open_bag
    from hfv_tools.sim_bag import write_bag

    assert len(SENSED_FIELDS) == len(SENSORS) and SENSED_FIELDS[3] == "sensed_pitch_acceleration"
    sc = dataclasses.replace(SC, sensors=SensorConfig(TYPICAL_ERRORS, seed=2))
    res = simulate(sc, duration=0.2)
    write_bag(res, tmp_path / "run")
    with open_bag(tmp_path / "run") as bag:
        read = bag.field_reader("/hfv/state", ("step",) + SENSED_FIELDS).read
        rows = [read(data) for _, _, data in bag.raw(["/hfv/state"])]
    assert np.array_equal(np.array([r[1:] for r in rows]), res.sensed) and not np.array_equal(res.sensed[:, 5], res.x[:, 0])

    from hfv_msgs.msg import State
    from rclpy.serialization import serialize_message
    from hfv_runtime.contract import STATE_X_FIELDS
    k, g = 3, default_params().g
    msg = State(step=k, **dict(zip(STATE_X_FIELDS, res.x[k].tolist())), angle_of_attack=float(res.alpha[k]),
                dynamic_pressure=float(res.qbar[k]), uncertainty_factor=float(res.factor[k]),
                throttle_applied=float(res.Phi_applied[k]), elevator_applied=float(res.de_applied[k]),
                **dict(zip(SENSED_FIELDS, res.sensed[k].tolist())))
    stamp, s = plant_state(serialize_message(msg), res.dt, g)   # the controller's raw path
    m = s.measurement
    assert stamp.step == s.step == k and tuple(s[2:11]) == tuple(res.x[k])
    assert tuple(m[:9]) == tuple(res.sensed[k]) and m == measurement(res.sensed[k], g)


def test_a_bad_reading_is_rejected_after_the_state_checks():
    """channel.check_input: the state's own fields first (a foreign State with V = -1 and no
    readings is out_of_range, as before State carried them), then the readings: a zero
    airspeed reading has no gamma_dot (NaN, not a ZeroDivisionError in the controller)."""
    from hfv_control.channel import check_input
    s = PlantState(3, 0.03, 7846.4, 85000.0, 0.0, 0.03, 0.0, 1.0, 0.0, 1.0, 0.0, 0.03, 2000.0, 1.0, 0.2, 0.1)
    zero = measurement((0.0,) * 9, default_params().g)
    assert math.isnan(zero.gamma_dot)
    assert check_input(s._replace(measurement=zero)) == ("non_finite", "measurement.gamma_dot = nan")
    assert check_input(s._replace(V=-1.0, measurement=zero)) == ("out_of_range", "V = -1.0 <= 0")
    assert check_input(s._replace(measurement=zero._replace(V=7846.4, gamma_dot=0.0))) == ("", "")


def test_every_law_reads_the_sensed_state():
    """With noise on the airspeed reading only, the velocity law's (and the model reading's)
    commands change; noise-free, the sensed state is the state itself (same commands)."""
    noisy = dataclasses.replace(SC, sensors=SensorConfig({"V": {"noise": 1.0}}, seed=4))
    g = {"altitude": {"hb": {"derivatives": "model"}}}
    a, clean = simulate(noisy, duration=1.0, gains=g), simulate(SC, duration=1.0, gains=g)
    assert np.abs(a.command["velocity"] - clean.command["velocity"]).max() > 1e-4
    assert np.abs(a.command["altitude"] - clean.command["altitude"]).max() > 0
    pinned = simulate(dataclasses.replace(SC, sensors=SensorConfig({"V": {"noise": 0.0}})), duration=1.0, gains=g)
    np.testing.assert_array_equal(pinned.command["velocity"], clean.command["velocity"])
