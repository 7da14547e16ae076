"""The prototype HB altitude law on measured signals (hfv_control.measured_hb)."""
import math

import numpy as np
import pytest

import hfv_control.measured_hb  # noqa: F401  (registers 'hb_measured')
from hfv_control.laws import PlantState, ReferenceSample, make_law
from hfv_control.scenario import load_scenario
from hfv_control.simulator import default_params, initial_inputs, initial_state, simulate
from hfv_control.stability import closed_loop_modes, max_real


def test_registered_beside_hb_with_its_gains():
    law = make_law("altitude", "hb_measured", 0.01)
    ref = make_law("altitude", "hb", 0.01)
    assert law.gains["K_h"] == ref.gains["K_h"] and law.gains["mu_h"] == ref.gains["mu_h"]
    with pytest.raises(ValueError, match="order_d"):
        make_law("altitude", "hb_measured", 0.01, order_d=2.5)


def test_sampled_loop_on_the_flexible_plant_is_stable_with_the_estimator_states():
    """The linearisation includes the observers' and notches' states (STATE attributes)."""
    modes = closed_loop_modes("hb", "hb_measured")
    assert max_real(modes) < -0.05
    law = make_law("altitude", "hb_measured", 0.01)
    x0, (Phi, de) = initial_state(load_scenario()), initial_inputs(load_scenario())
    s = PlantState(0, 0.0, *x0, x0[3] - x0[2], 0.0, 1.0, Phi, de)
    law.initialize(s, ReferenceSample(0, 0.0, x0[0], 0, 0, x0[1], 0, 0, 0, 0), de)
    n_states = sum(math.isfinite(getattr(law, a)) for a in law.STATE)
    assert n_states == 3 + 9 + 4           # integral, phi_hat, cross; 3 observers x 3; 2 notches x 2
    assert len(modes) == 9 + 2 + 3 + 16    # plant, held inputs, HB velocity, HB altitude measured


def test_measured_reading_tracks_where_the_model_reading_does_not():
    """Paper scenario with eq. 60: the model-predicted reading's uncertain-phase altitude RMS
    is 19.9 ft (README); the measured one at K_h = 2 stays under 1 ft (measured 0.59 ft)."""
    sc = load_scenario()
    res = simulate(sc, "hb", "hb_measured", gains={"altitude": {"hb_measured": {"K_h": 2.0}}})
    assert not res.diverged
    s = res.summary()
    assert s["uncertain"]["h"][0] < 1.0 and s["nominal"]["h"][0] < 0.5


def test_bumpless_switch_from_the_model_reading():
    sc = load_scenario()
    res = simulate(sc, "hb", "hb", duration=12.0, swaps=[(8.0, "altitude", "hb_measured")])
    e = res.events[0]
    assert e["to_law"] == "hb_measured"
    assert abs(e["command_after"] - e["command_before"]) <= 1e-12 * max(1.0, abs(e["command_before"]))
    assert not res.diverged


def test_sensor_noise_is_reproducible_from_its_seed():
    sc = load_scenario()
    g = {"altitude": {"hb_measured": {"sensor_noise": 0.1, "sensor_seed": 3.0}}}
    a = simulate(sc, "hb", "hb_measured", duration=2.0, gains=g)
    b = simulate(sc, "hb", "hb_measured", duration=2.0, gains=g)
    c = simulate(sc, "hb", "hb_measured", duration=2.0)
    np.testing.assert_array_equal(a.command["altitude"], b.command["altitude"])
    assert np.abs(a.command["altitude"] - c.command["altitude"]).max() > 0
