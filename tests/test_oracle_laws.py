"""The oracle versions of HB and TBC (hb_oracle, tbc_oracle: model: true): the plain laws
exactly when the uncertainty is off, the plant's coefficients in their model when it is on."""
import math

import numpy as np
import pytest

from hfv_sim.batch import RunSpec, run_batch
from hfv_control.laws import make_law
from hfv_control.laws.base import Truth
from hfv_control.scenario import load_scenario
from hfv_sim.simulator import simulate
from hfv_plant.params import UNCERTAIN_COEFFICIENTS, load_params
from hfv_plant.uncertainty import Uncertainty

SC = load_scenario()
P = load_params()


@pytest.mark.parametrize("law", ["hb", "tbc"])
def test_the_oracle_is_the_plain_law_without_uncertainty(law):
    plain = simulate(SC, law, law, uncertainty=False, duration=3.0)
    oracle = simulate(SC, f"{law}_oracle", f"{law}_oracle", uncertainty=False, duration=3.0)
    for ch in ("velocity", "altitude"):
        np.testing.assert_allclose(oracle.command[ch], plain.command[ch], rtol=1e-12, atol=0)
    np.testing.assert_allclose(oracle.x, plain.x, rtol=1e-12, atol=0)
    rows = run_batch([RunSpec(SC, law, law, uncertainty=False, duration=3.0),
                      RunSpec(SC, f"{law}_oracle", f"{law}_oracle", uncertainty=False, duration=3.0)])
    assert rows[0]["final_state"] == pytest.approx(rows[1]["final_state"], rel=1e-12, abs=0)
    assert rows[0]["altitude"] == rows[1]["altitude"]


@pytest.mark.parametrize("name", ["hb_oracle", "tbc_oracle"])
def test_the_oracle_inverts_the_plants_coefficients_at_t(name):
    unc = Uncertainty(start=1.0, amplitude=0.3, frequency=0.7, phase=0.4)
    law = make_law("altitude", name, 0.01, truth=Truth(P, unc))
    tr_x = (7846.4, 85000.0, 0.0, 0.0271, 0.0, 1.45, 0.0, 0.94, 0.0)
    from hfv_control.laws import PlantState, ReferenceSample
    from hfv_plant.sensors import exact_measurement
    t = 5.3
    s = PlantState(530, t, *tr_x, 0.0271, 0.0, unc.factor(t), 0.27, 0.215, None)
    s = s._replace(measurement=exact_measurement(tr_x, (0.27, 0.215), unc.coefficients_at(P, t), P))
    law.step(s, ReferenceSample(530, t, 7846.4, 0, 0, 85000.0, 0, 0, 0, 0))
    c = dict(zip(UNCERTAIN_COEFFICIENTS, unc.coefficients_at(P, t)))
    model = law.geo.model
    assert model.ce == pytest.approx(c["c_e"], rel=1e-14) and model.CMa == pytest.approx(c["CM_alpha"], rel=1e-14)
    assert model.beta[0] == pytest.approx(c["beta1"], rel=1e-14) and not math.isclose(model.ce, P.coefficients["c_e"])
    with pytest.raises(ValueError, match="true model"):
        make_law("altitude", name, 0.01)
