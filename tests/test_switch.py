"""Bumpless switching: the incoming law's first command equals the outgoing law's last one.

Bound achieved: |u_first - u_last| <= 1e-12 * max(1, |u_last|) (round-off of the linear solve
for the integrator or filter state), at every switch time, in both directions, for both
channels; the plant therefore sees no jump at the switch step."""
import math

import pytest

from hfv_control.laws import PlantState, ReferenceSample, make_law
from hfv_control.scenario import Swap, load_scenario
from hfv_sim.simulator import simulate
from hfv_plant.params import load_params
from hfv_plant.sensors import exact_measurement

BOUND = 1e-12
SC = load_scenario()


SWAPS = [Swap(3.0, "altitude", "tbc"), Swap(7.505, "altitude", "hb"), Swap(12.0, "altitude", "tbc"),
         Swap(4.0, "velocity", "tbc"), Swap(9.0, "velocity", "hb"), Swap(12.0, "velocity", "tbc"),
         Swap(15.5, "velocity", "hb")]   # both channels switch at 12 s


@pytest.fixture(scope="module")
def run():
    return simulate(SC, "hb", "hb", duration=20.0, swaps=SWAPS)


def test_every_switch_is_bumpless(run):
    assert not run.diverged
    assert len(run.events) == 7
    for e in run.events:
        k = e["step"]
        assert abs(e["command_after"] - e["command_before"]) <= BOUND * max(1.0, abs(e["command_before"]))
        assert run.command[e["channel"]][k] == e["command_after"]
        assert run.command[e["channel"]][k - 1] == e["command_before"]
        assert run.law_name[e["channel"]][k] == e["to_law"] and run.law_name[e["channel"]][k - 1] == e["from_law"]


def test_switch_takes_effect_at_first_step_boundary(run):
    for swap, e in zip(sorted(SWAPS, key=lambda s: (s.channel, s.t)),
                       sorted(run.events, key=lambda e: (e["channel"], e["t"]))):
        assert (e["channel"], e["to_law"]) == (swap.channel, swap.law)
        k = e["step"]
        assert k * 0.01 >= swap.t - 1e-12 > (k - 1) * 0.01     # first t_k >= T (7.505 s -> 7.51 s)


@pytest.mark.parametrize("channel", ["velocity", "altitude"])
@pytest.mark.parametrize("src,dst", [("hb", "tbc"), ("tbc", "hb"), ("hb", "hb"), ("tbc", "tbc")])
def test_initialize_matches_any_last_command(channel, src, dst):
    """Off-trim state, moving reference, arbitrary last command: the first command matches."""
    x = (7950.0, 85400.0, 0.004, 0.035, 0.003, 1.4, 0.0, 0.9, 0.0)
    p = load_params()
    s = PlantState(0, 0.0, *x, 0.031, 2000.0, 1.0, 0.4, 0.2, exact_measurement(x, (0.4, 0.2), p.coefficient_vector(), p))
    r = ReferenceSample(0, 0.0, 7960.0, 3.0, 0.1, 85420.0, 25.0, 0.5, 0.01, 0.0)
    for last in ((0.33, 0.9, 0.05) if channel == "velocity" else (0.15, 0.21, -0.1)):
        law = make_law(channel, dst, 0.01)
        law.initialize(s, r, last)
        assert abs(law.step(s, r).value - last) <= BOUND * max(1.0, abs(last))


def test_initialize_without_a_last_command_is_a_reset():
    law = make_law("velocity", "hb", 0.01)
    law.integral = 5.0
    law.initialize(None, None, None)
    assert law.integral == 0.0
    law.initialize(None, None, math.nan)
    assert law.integral == 0.0
