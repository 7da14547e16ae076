"""Trim: every derivative but h_dot vanishes; physical balances hold; clear errors otherwise."""
import math
from dataclasses import replace

import numpy as np
import pytest

from hfv_plant.actuators import ActuatorLimits
from hfv_plant.model import derivatives
from hfv_plant.params import load_params
from hfv_plant.trim import TrimError, trim


def balances(tp):
    """Force and moment balance written out here from the printed fits (independent of trim)."""
    p, C = tp.params, tp.params.coefficients
    a, de, Phi = tp.alpha, tp.delta_e, tp.Phi
    qS = 0.5 * p.rho0 * math.exp(-(tp.h - p.h0) / p.hs) * tp.V ** 2 * p.S
    T = sum(C[f"beta{2 * k + 1}"] * Phi * a ** (3 - k) + C[f"beta{2 * k + 2}"] * a ** (3 - k) for k in range(4))
    D = qS * (C["CD_alpha2"] * a ** 2 + C["CD_alpha"] * a + C["CD_delta_e2"] * de ** 2 + C["CD_delta_e"] * de + C["CD_0"])
    L = qS * (C["CL_alpha"] * a + C["CL_delta_e"] * de + C["CL_0"])
    Maero = qS * p.cbar * (C["CM_alpha2"] * a ** 2 + C["CM_alpha"] * a + C["CM_0"] + C["c_e"] * de)
    N1 = C["N1_alpha2"] * a ** 2 + C["N1_alpha"] * a + C["N1_0"]
    N2 = C["N2_alpha2"] * a ** 2 + C["N2_alpha"] * a + C["N2_delta_e"] * de + C["N2_0"]
    w = p.m * p.g
    return dict(
        along=(T * math.cos(a) - D - w * math.sin(tp.gamma)) / (abs(T) + abs(D) + abs(w * math.sin(tp.gamma))),
        normal=(L + T * math.sin(a) - w * math.cos(tp.gamma)) / w,
        moment=(p.z_T * T + Maero) / (abs(p.z_T * T) + abs(Maero)),
        eta1=tp.eta1 - N1 / p.omega1 ** 2 if p.omega1 else 0.0,
        eta2=tp.eta2 - N2 / p.omega2 ** 2 if p.omega2 else 0.0,
    )


@pytest.mark.parametrize("rigid", [False, True])
def test_nominal_trim(rigid):
    tp = trim(7846.4, 85000.0, rigid=rigid)
    # values found independently by the project lead with the same data (see the brief of issue 3)
    assert tp.alpha_deg == pytest.approx(1.554, abs=1e-3)
    assert tp.delta_e_deg == pytest.approx(12.33, abs=5e-3)
    assert tp.Phi == pytest.approx(0.2702, abs=1e-4)
    if rigid:
        assert tp.eta1 == tp.eta2 == 0.0
    else:
        assert tp.eta1 == pytest.approx(1.453, abs=1e-3)
        assert tp.eta2 == pytest.approx(0.9436, abs=1e-4)
    assert tp.theta == tp.alpha and tp.x[4] == tp.x[6] == tp.x[8] == 0.0
    for name, value in balances(tp).items():
        assert abs(value) < 1e-9, name
    assert tp.residual < 1e-9


@pytest.mark.parametrize("V, h, gamma_deg", [
    (7846.4, 85000.0, 0.0), (7700.0, 80000.0, 0.0), (8700.0, 90000.0, 0.0), (7846.4, 85000.0, 1.5),
    (8200.0, 86000.0, -2.0)])
@pytest.mark.parametrize("rigid", [False, True])
def test_every_derivative_but_hdot_vanishes(V, h, gamma_deg, rigid):
    p = load_params()
    tp = trim(V, h, p, gamma=math.radians(gamma_deg), rigid=rigid)
    q = p.rigid() if rigid else p
    d = derivatives(tp.x, tp.u, q.coefficient_vector(), q)
    qS = 0.5 * q.rho0 * math.exp(-(h - q.h0) / q.hs) * V * V * q.S
    # scales: gravity; g/V; the moment of the CM_0 term over Iyy; the modal stiffness terms
    assert abs(d[0]) < 1e-9 * q.g
    assert d[1] == pytest.approx(V * math.sin(tp.gamma), rel=1e-12, abs=1e-12)
    assert abs(d[2]) < 1e-9 * q.g / V
    assert d[3] == 0.0 and d[5] == 0.0 and d[7] == 0.0
    assert abs(d[4]) < 1e-9 * qS * q.cbar * abs(q.coefficients["CM_0"]) / q.Iyy
    if not rigid:
        assert abs(d[6]) < 1e-9 * q.omega1 ** 2 * abs(tp.eta1)
        assert abs(d[8]) < 1e-9 * q.omega2 ** 2 * abs(tp.eta2)
    for name, value in balances(tp).items():
        assert abs(value) < 1e-9, name
    # the physical root, not the spurious one (alpha ~ -2.6 deg, delta_e ~ 39 deg, Phi ~ 3)
    assert 0.0 < tp.alpha_deg < 5.0 and 5.0 < tp.delta_e_deg < 20.0 and 0.1 < tp.Phi < 1.0


def test_rigid_and_flexible_share_the_rigid_unknowns():
    # with Q = eta_dot = 0 the modes only add eta = N / omega^2: forces do not depend on eta
    f, r = trim(7846.4, 85000.0), trim(7846.4, 85000.0, rigid=True)
    assert (f.alpha, f.delta_e, f.Phi) == pytest.approx((r.alpha, r.delta_e, r.Phi), rel=1e-12)


def test_uncertain_coefficients_move_the_trim():
    # all coefficients scaled by 0.6 (eq. 60 at t = 55 s): a weaker vehicle needs more alpha
    p = load_params()
    q = replace(p, coefficients={k: 0.6 * v for k, v in p.coefficients.items()})
    lo, nominal = trim(7846.4, 85000.0, q), trim(7846.4, 85000.0, p)
    assert lo.alpha > nominal.alpha and lo.delta_e > nominal.delta_e
    assert all(abs(v) < 1e-9 for v in balances(lo).values())


@pytest.mark.parametrize("kwargs, msg", [
    (dict(V=3000.0, h=85000.0), r"delta_e = 6\d\.\d+ deg, outside the actuator limits"),
    (dict(V=-10.0, h=85000.0), "V must be positive"),
    (dict(V=math.nan, h=85000.0), "V must be a finite number"),
    (dict(V=7846.4, h=math.inf), "h must be a finite number"),
    (dict(V=7846.4, h=85000.0, gamma=math.radians(95)), "below 90 deg"),
    (dict(V=7846.4, h=1e9), r"dynamic pressure 0 lbf/ft\^2 .* outside the model's exponential atmosphere"),
    (dict(V=7846.4, h=-1e8), r"dynamic pressure inf lbf/ft\^2"),
    (dict(V=1e200, h=85000.0), r"dynamic pressure inf lbf/ft\^2"),
])
def test_trim_errors(kwargs, msg):
    with pytest.raises(TrimError, match=msg):
        trim(**kwargs)


def test_trim_error_is_a_bad_input_error():
    assert issubclass(TrimError, ValueError) and issubclass(TrimError, RuntimeError)


def test_tight_limits_refuse_the_nominal_trim():
    with pytest.raises(TrimError, match="outside the actuator limits"):
        trim(7846.4, 85000.0, limits=ActuatorLimits(delta_e_max=math.radians(10.0)))


def test_no_trim_reports_non_convergence():
    # no thrust from fuel and a drag-only engine: level flight is impossible
    p = load_params()
    C = dict(p.coefficients, **{f"beta{j}": 0.0 for j in (1, 3, 5, 7)})
    with pytest.raises(TrimError, match="thrust does not depend on Phi"):
        trim(7846.4, 85000.0, replace(p, coefficients=C))
    # elevator without any moment or lift: the 2x2 guess system is singular
    C = dict(p.coefficients, c_e=0.0, CL_delta_e=0.0, CM_alpha=0.0)
    with pytest.raises(TrimError, match="singular"):
        trim(7846.4, 85000.0, replace(p, coefficients=C))
    # a speed too low for lift: alpha runs away; either no convergence or an implausible root
    with pytest.raises(TrimError):
        trim(1500.0, 85000.0, limits=ActuatorLimits.unlimited())


def test_result_helpers():
    tp = trim(7846.4, 85000.0)
    assert tp.u == (tp.Phi, tp.delta_e)
    assert tp.qbar == pytest.approx(0.5 * 6.7429e-5 * 7846.4 ** 2, rel=1e-12)
    assert len(tp.residuals) == 9 and tp.residuals[1] == 0.0
    assert np.max(np.abs(tp.residuals)) == tp.residual


def test_cli_json(capsys):
    import json
    from hfv_tools.trim_cli import main
    assert main(["--V", "7846.4", "--h", "85000", "--json"]) == 0
    r = json.loads(capsys.readouterr().out)
    for key in ("alpha_deg", "delta_e_deg", "Phi", "eta1", "eta2", "residual", "poles", "zeros_delta_e_to_gamma"):
        assert key in r
    tp = trim(7846.4, 85000.0)
    assert r["alpha_deg"] == tp.alpha_deg and r["Phi"] == tp.Phi and r["residual"] < 1e-9
    assert len(r["poles"]) == 9 and all(len(z) == 2 for z in r["poles"])
    assert sum(1 for re, im in r["zeros_delta_e_to_gamma"] if re > 1e-6) == 1
    assert "PLACEHOLDER" in r["note"]
    assert main(["--rigid", "--json"]) == 0
    r = json.loads(capsys.readouterr().out)
    assert len(r["poles"]) == 5 and r["eta1"] == 0.0


def test_cli_human_and_errors(capsys, tmp_path):
    import json
    import re

    from hfv_plant.params import DEFAULT_DATA_FILE
    from hfv_tools.trim_cli import main
    assert main(["--plot", str(tmp_path / "pz.png")]) == 0
    out = capsys.readouterr().out
    assert "delta_e" in out and "PLACEHOLDERS" in out and "right-half-plane" in out
    assert (tmp_path / "pz.png").stat().st_size > 0
    assert main(["--V", "3000"]) == 2
    assert "outside the actuator limits" in capsys.readouterr().err
    assert main(["--model-data", str(tmp_path / "nope.json")]) == 2
    assert "cannot read model data file" in capsys.readouterr().err
    # every bad input: exit code 2 and one line on stderr, no traceback
    data = json.loads(DEFAULT_DATA_FILE.read_text())
    del data["thrust"]["beta3"]
    (tmp_path / "nobeta.json").write_text(json.dumps(data))
    for argv, msg in ((["--model-data", str(tmp_path / "nobeta.json")], "missing or non-numeric value for 'beta3'"),
                      (["--h", "1e9"], "dynamic pressure 0"),
                      (["--V", "nan"], "V must be a finite number"),
                      (["--plot", str(tmp_path / "no" / "dir" / "pz.png")], "cannot write the plot"),
                      (["--plot", str(tmp_path / "pz.xyz")], "cannot write the plot .*not supported")):
        assert main(argv) == 2, argv
        err = capsys.readouterr().err
        assert err.count("\n") == 1 and err.startswith("trim.py: error: ") and re.search(msg, err), (argv, err)
