"""The tuning protocol: reproducible from its seed, within its budget, never flying a set
outside the stability margin, and improving on its initial sample."""
import math

import numpy as np
import pytest

from hfv_sim.tuning import (DIRECTIONS, GROWTH, NOMINAL, POINTS, Bound, Protocol, frozen_params, latin_hypercube,
                            point_params, tune)

BOUNDS = {"k1": Bound(0.1, 10.0, log=True), "k2": Bound(-1.0, 1.0)}


def make_callbacks():
    flown = []

    def evaluate(channel, law, gains_list):
        flown.extend(gains_list)
        # known minimum at k1 = 2, k2 = 0.3
        return [(math.log(g["k1"] / 2.0)) ** 2 + (g["k2"] - 0.3) ** 2 for g in gains_list]

    def stability(channel, law, gains):
        # sets with k1 >= 6 "destabilise the modes" at factor 1, sets with k2 > 0.8 at a frozen extreme
        return {NOMINAL: -1.0 if gains["k1"] < 6.0 else +0.5, "common x1.4": 1.0 if gains["k2"] > 0.8 else 0.0}

    return evaluate, stability, flown


def test_latin_hypercube_fills_every_slice_once():
    u = latin_hypercube(10, 3, np.random.default_rng(1))
    assert u.shape == (10, 3)
    for j in range(3):
        assert sorted(np.floor(u[:, j] * 10).astype(int)) == list(range(10))


def test_reproducible_from_its_seed_within_budget_and_margin():
    proto = Protocol(budget=12, n_initial=6, seed=4)
    ev, st, flown = make_callbacks()
    a = tune("altitude", "x", BOUNDS, ev, st, proto)
    ev2, st2, flown2 = make_callbacks()
    b = tune("altitude", "x", BOUNDS, ev2, st2, proto)
    assert a.best == b.best and a.best_objective == b.best_objective
    assert [(h.gains, h.objective) for h in a.history] == [(h.gains, h.objective) for h in b.history]
    c = tune("altitude", "x", BOUNDS, *make_callbacks()[:2], Protocol(budget=12, n_initial=6, seed=5))
    assert c.history[0].gains != a.history[0].gains
    assert len(flown) == a.evaluated <= proto.budget
    assert all(g["k1"] < 6.0 and g["k2"] <= 0.8 for g in flown)  # never flew a set outside the margin
    assert any(not h.admitted for h in a.history)                 # ... and did meet some
    initial_best = min(h.objective for h in a.history if h.stage == "initial")
    assert a.best_objective < initial_best                        # the refinement improved on it
    assert a.best_objective == min(h.objective for h in a.history)


def test_refinement_converges_on_a_known_minimum_with_enough_budget():
    ev, st, _ = make_callbacks()
    r = tune("altitude", "x", BOUNDS, ev, st, Protocol(budget=120, n_initial=10, seed=0))
    assert r.best["k1"] == pytest.approx(2.0, rel=0.03) and r.best["k2"] == pytest.approx(0.3, abs=0.02)


def test_bad_protocol_and_bounds():
    with pytest.raises(ValueError, match="n_initial"):
        Protocol(budget=3, n_initial=5)
    with pytest.raises(ValueError, match="low < high"):
        Bound(2.0, 1.0)
    with pytest.raises(ValueError, match="log bound"):
        Bound(0.0, 1.0, log=True)


def test_the_margin_rule_at_the_nominal_plant_and_each_directions_extremes():
    proto = Protocol(margin=0.05, growth=dict(GROWTH, CL_delta_e=2.0))
    assert proto.admits({"common x0.6": GROWTH["common"], NOMINAL: -0.05, "CL_delta_e x1.4": 2.0})
    assert not proto.admits({NOMINAL: -0.049})                          # the nominal plant must decay by the margin
    assert not proto.admits({NOMINAL: -1.0, "common x1.4": GROWTH["common"] + 1e-3})   # each extreme its own limit
    assert not proto.admits({NOMINAL: -1.0, "CL_delta_e x1.4": 2.001})
    assert not proto.admits({"c_e x0.6": math.nan})                     # a NaN admits nothing
    with pytest.raises(ValueError, match="margin"):
        Protocol(margin=-0.1)
    with pytest.raises(ValueError, match="growth"):
        Protocol(growth={"common": 0.5})


def test_the_screens_points_scale_exactly_their_coefficients():
    from hfv_sim.simulator import default_params
    from hfv_plant.params import UNCERTAIN_COEFFICIENTS
    p = default_params()
    assert POINTS[0] == NOMINAL and len(POINTS) == 1 + 2 * len(DIRECTIONS)
    assert {"CL_delta_e", "CM_alpha", "c_e"} <= {c for d in DIRECTIONS.values() if d for c in d}
    for point in POINTS:
        q = point_params(point)
        factor = 1.0 if point == NOMINAL else float(point.split(" x")[1])
        scaled = DIRECTIONS.get(point.split(" x")[0]) or UNCERTAIN_COEFFICIENTS
        for name, v in p.coefficients.items():
            assert q.coefficients[name] == (v * factor if name in scaled else v), (point, name)
    assert frozen_params(1.0).coefficients == p.coefficients
    with pytest.raises(ValueError, match="no coefficient 'nope'"):
        frozen_params(1.4, ("nope",))


def test_a_bound_with_levels_takes_only_its_levels_and_flies_each_set_once():
    b = Bound(2.5, 20.0, log=True, levels=4)
    assert [b.value(u) for u in (0.0, 0.2, 0.5, 1.0)] == pytest.approx([2.5, 5.0, 10.0, 20.0])
    with pytest.raises(ValueError, match="levels"):
        Bound(1.0, 2.0, levels=1)
    ev, st, flown = make_callbacks()
    r = tune("altitude", "x", {"k1": Bound(0.1, 10.0, log=True, levels=5), "k2": Bound(-1.0, 1.0, levels=3)},
             ev, st, Protocol(budget=40, n_initial=6, seed=1))
    keys = [(g["k1"], g["k2"]) for g in flown]
    assert len(keys) == len(set(keys)) <= 15 and r.best["k2"] in (-1.0, 0.0, 1.0)


# ------------------------------------------------------------------ the protocol on the campaign engine
def test_objective_ranks_departures_first():
    from hfv_campaign.tune import DEPARTURE, objective
    assert objective([1.0, 3.0]) == 2.0
    assert objective([1.0, math.inf, 5.0]) == DEPARTURE + 3.0
    assert objective([0.1, math.inf]) > objective([9.0, 9.0])      # one departure outweighs any error
    assert objective([math.inf, math.inf]) == math.inf


def test_campaign_objective_equals_the_scalar_simulator_by_hand():
    """The batched objective of two gain sets on two training realisations (51 s flights: both
    phases) against simulate() of the same scenarios, RMS errors per phase summed and averaged by hand."""
    from hfv_campaign.engine import fly
    from hfv_campaign.spec import expand, parse_spec
    from hfv_campaign.tune import campaign_objective, training_spec
    base = training_spec(2, seed=5, duration=51.0)
    sets = [{"k_P": 1.0, "k_I": 0.5}, {"k_P": 2.0, "k_I": 1.0}]
    partner = {"altitude": {"k1": 1.0, "k2": 1.0, "k3": 2.0, "k_i": 2.0}}
    got = campaign_objective(base, "tbc", partner)("velocity", "tbc", sets)
    for gains, value in zip(sets, got):
        vary = {**{f"gains.velocity.tbc.{k}": v for k, v in gains.items()},
                **{f"gains.altitude.tbc.{k}": v for k, v in partner["altitude"].items()}}
        spec = parse_spec(dict(base, laws=[{"velocity": "tbc", "altitude": "tbc", "vary": vary}]))
        costs = []
        for run in expand(spec):
            res = fly(spec, run)
            assert res.scenario.gains["velocity"]["tbc"]["k_P"] == gains["k_P"]
            assert not res.diverged
            e, nominal = res.V_error, res.t <= 50.0     # the simulator's errors, phased by hand
            costs.append(float(np.sqrt(np.mean(e[nominal] ** 2)) + np.sqrt(np.mean(e[~nominal] ** 2))))
        assert value == pytest.approx(np.mean(costs), rel=1e-9)


def test_training_set_is_the_robustness_distribution_with_its_own_seed():
    from hfv_campaign.spec import load_spec
    from hfv_campaign.tune import TRAINING_SEED, training_seeds, training_spec
    raw = training_spec(8)
    assert raw["seed"] == TRAINING_SEED and raw["samples"] == 8
    assert raw["vary"] == load_spec("robustness").raw["vary"]
    assert training_seeds(3) == training_seeds(3) != training_seeds(3, seed=TRAINING_SEED + 1)


def test_the_protocol_reproduces_from_its_seed(tmp_path):
    """Two runs of the whole protocol (both laws, both channels) on a tiny budget, one law after
    the other and as two Dask tasks on two local workers, give the same winners, objectives and histories; the file
    written makes them the laws' defaults."""
    import yaml

    from hfv_campaign.tune import tune_all, write_tuned
    from hfv_control.laws import law_class
    from hfv_control.laws.tuned import apply_tuned, read_tuned
    proto = Protocol(budget=3, n_initial=3, seed=2)
    a, b = (tune_all(("hb", "tbc"), proto, n_training=1, duration=6.0, jobs=jobs) for jobs in (1, 2))
    strip = lambda d: {law: {ch: {k: v for k, v in e.items() if k != "wall_s"} for ch, e in c.items()}  # noqa: E731
                       for law, c in d["laws"].items()}
    assert strip(a) == strip(b)
    assert all(e["flown"] <= 3 for c in a["laws"].values() for e in c.values())
    assert a["laws"]["tbc"]["velocity"]["partner"] == a["laws"]["tbc"]["altitude"]["gains"]   # altitude first
    path = tmp_path / "tuned.yaml"
    write_tuned(a, path)
    tuned = read_tuned(path)
    assert tuned[("altitude", "hb")] == a["laws"]["hb"]["altitude"]["gains"]
    assert "history" not in yaml.safe_load(path.read_text())["laws"]["hb"]["altitude"]
    bad = tmp_path / "bad.yaml"
    bad.write_text("laws: {tbc: {velocity: {gains: {nope: 1.0}}}}")
    with pytest.raises(ValueError, match="no gain 'nope'"):
        apply_tuned(bad)
    assert "nope" not in law_class("velocity", "tbc").GAINS


def test_the_laws_defaults_are_the_tuned_file_and_untuned_is_kept():
    from hfv_control.laws import law_class
    from hfv_control.laws.tuned import UNTUNED, read_tuned
    tuned = read_tuned()
    assert tuned, "laws/tuned_gains.yaml is missing"
    for (ch, law), gains in tuned.items():
        cls = law_class(ch, law)
        assert {k: cls.GAINS[k].default for k in gains} == gains
        assert set(cls.GAIN_SETS[UNTUNED]) == set(gains)
    assert law_class("altitude", "hb").GAIN_SETS["paper"]["K_h"] == 50.0   # the paper's set stays


def test_cli_refuses_bad_input_with_one_line_and_exit_2(capsys, tmp_path):
    from hfv_campaign.tune_cli import main
    assert main(["--laws", "nope", "--out", str(tmp_path / "t.yaml")]) == 2
    assert main(["--budget", "2", "--initial", "5", "--out", str(tmp_path / "t.yaml")]) == 2
    assert main(["--out", str(tmp_path / "no" / "t.yaml")]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 3 and all(line.startswith("tune.py: ") for line in err)
    assert not list(tmp_path.iterdir())
