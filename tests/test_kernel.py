"""The compiled engine (hfv_sim.kernel): the recorded step is the scalar path's arithmetic,
and a law it cannot record still flies, on the numpy engine, with a note.

Every path of the batch against simulate() is tests/test_batch.py's (run_batch's default
engine is the compiled one); here: its states equal the scalar runs' bit for bit where the
coefficients are nominal (the same operations, libm's functions), and the fallback.
"""
import dataclasses
import math

import pytest

from hfv_sim.batch import RunSpec, run_batch
from hfv_sim.equality import differences, same
from hfv_control.laws import base
from hfv_control.laws.tbc import TBCVelocity
from hfv_control.scenario import UncertaintySettings, load_scenario
from hfv_sim.scoring import score_result
from hfv_sim.simulator import simulate
from hfv_plant.sensors import TYPICAL_ERRORS, SensorConfig
from hfv_plant.trace import TRACE, Tape, Untraceable

SC = load_scenario()


def test_compiled_runs_end_on_the_scalar_runs_states_bit_for_bit_and_under_uncertainty_by_the_rule():
    """HB and TBC in one batch, one with sensor noise: with the nominal coefficients every state
    of the run's end is the simulator's to the last bit; under eq. 60 from 1 s with a ramp (the
    kernel's sines by angle addition, hfv_sim.equality) equal under the rule."""
    T = 3.0
    eq60 = dataclasses.replace(SC, uncertainty=UncertaintySettings(True, 1.0, 0.1, 1.0, 0.3, 0.5))
    noisy = dataclasses.replace(SC, sensors=SensorConfig(TYPICAL_ERRORS, seed=3))
    rows = [RunSpec(SC, "tbc", "tbc", uncertainty=False, duration=T), RunSpec(noisy, "hb", "hb", uncertainty=False,
                                                                              duration=T),
            RunSpec(eq60, "hb", "hb", duration=T), RunSpec(eq60, "tbc", "tbc", duration=T)]
    for i, (spec, row) in enumerate(zip(rows, run_batch(rows))):
        res = simulate(spec.scenario, spec.velocity_law, spec.altitude_law, uncertainty=spec.uncertainty, duration=T)
        final = tuple(float(v) for v in res.x[-1])
        if i < 2:
            assert row["final_state"] == final
        else:
            assert same(row["final_state"], final, len(res.t)) and row["bounded"]["ok"]


class _Branchy(TBCVelocity):
    """TBC's velocity law with a Python branch on the state (scalar-only code)."""

    name = "branchy_tbc"

    def _step(self, s, r):
        value, diag = super()._step(s, r)
        if self.xp.name != "numpy" and s.V > 1e9:   # never true; a branch the trace cannot record
            value = 0.0
        return value, diag


@pytest.fixture
def branchy(monkeypatch):
    monkeypatch.setattr(base, "_REGISTRY", {ch: dict(laws) for ch, laws in base._REGISTRY.items()})
    base.register_law(_Branchy)


def test_a_law_the_kernel_cannot_record_flies_on_the_numpy_engine_and_says_so(branchy, capsys):
    T = 1.0
    rows = [RunSpec(SC, "branchy_tbc", "tbc", duration=T), RunSpec(SC, "tbc", "tbc", duration=T)]
    out = run_batch(rows)
    err = capsys.readouterr().err
    # one line: the branchy law's run on the numpy engine, the other compiled
    assert err.count("\n") == 1 and "1 of 2 runs fly on the numpy engine: velocity law 'branchy_tbc'" in err, err
    assert "branch" in err
    for spec, row in zip(rows, out):
        res = simulate(SC, spec.velocity_law, spec.altitude_law, duration=T)
        expected = score_result(res)
        for key in ("bag", "metadata", "label"):
            expected.pop(key)
        assert not differences({k: row[k] for k in expected}, expected, len(res.t))


def test_the_trace_records_the_scalar_rule_or_refuses():
    tape = Tape()
    x = tape.value("x")
    y = TRACE.clip(TRACE.exp(x) * 2.0 - 1.0, -1.0, 1.0)
    ns = {"math": math, "x": 0.3}
    exec("\n".join(tape.lines), ns)
    assert ns[y.name] == min(max(math.exp(0.3) * 2.0 - 1.0, -1.0), 1.0)
    with pytest.raises(Untraceable, match="branch"):
        bool(x > 0.0)
    with pytest.raises(Untraceable, match="converted to a float"):
        math.exp(x)
