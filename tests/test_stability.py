"""The linearised sampled closed loop that backs the HB altitude investigation."""
import math

import numpy as np

from hfv_sim.stability import READINGS, closed_loop_modes, max_real


def test_paper_literal_readings_are_unstable_and_ours_fly_where_documented():
    paper = dict(K_h=50.0, mu_h=7.0)
    for label in ("gamma, C_L^de in model, held inputs", "gamma, C_L^de neglected, held inputs",
                  "synthetic y, held inputs"):
        opts = READINGS[label]
        assert max_real(closed_loop_modes("hb", "hb", {"tau_cross": 0.0}, dict(opts, **paper))) > 10.0, label
    ours = READINGS["synthetic y, cross inputs low-passed"]
    assert max_real(closed_loop_modes("hb", "hb", {}, dict(ours, **paper), rigid=True)) < 0.0
    flex = closed_loop_modes("hb", "hb", {}, dict(ours, **paper))
    worst = flex[np.argmax(flex.real)]
    assert worst.real > 0 and 40 < abs(worst.imag) < 60          # the second flexible mode, 54 rad/s
    assert max_real(closed_loop_modes("hb", "hb")) < 0.0          # the defaults
    assert max_real(closed_loop_modes("tbc", "tbc")) < 0.0


def test_uncoupled_modes_come_out_at_their_closed_form():
    """On the rigid plant (psi = 0, N = 0) the modes are free oscillators that no law can
    move, lambda = -zeta w +- j w sqrt(1 - zeta^2). Two RK4 sub-steps of h = dt/2 map them by
    R(lambda h)^2, R(x) = 1 + x + x^2/2 + x^3/6 + x^4/24, so the sampled loop's linearisation
    must return s = ln(R(lambda h)) / h (measured: to 1e-15; and s = lambda to RK4's 4e-5 for mode 2)."""
    from hfv_plant.params import load_params
    p = load_params()
    h = 0.01 / 2
    for laws in (("tbc", "tbc"), ("hb", "hb")):
        m = closed_loop_modes(*laws, rigid=True)
        for w, z in ((p.omega1, p.zeta1), (p.omega2, p.zeta2)):
            lam = complex(-z * w, w * math.sqrt(1 - z * z))
            x = lam * h
            s_rk4 = np.log(1 + x + x ** 2 / 2 + x ** 3 / 6 + x ** 4 / 24) / h
            near = m[np.abs(m - lam) < 0.05 * w]
            assert len(near) == 1 and abs(near[0] - s_rk4) < 1e-10 * w, (laws, s_rk4, near)
            assert abs(near[0] - lam) < 5e-5 * w
