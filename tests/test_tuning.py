"""The tuning protocol: reproducible from its seed, within its budget, never flying a set
outside the stability margin, and improving on its initial sample."""
import math

import numpy as np
import pytest

from hfv_control.tuning import (Bound, Protocol, latin_hypercube, sampled_loop_margin, simulate_objective,
                                tune)

BOUNDS = {"k1": Bound(0.1, 10.0, log=True), "k2": Bound(-1.0, 1.0)}


def make_callbacks():
    flown = []

    def evaluate(channel, law, gains_list, realisations):
        flown.extend(gains_list)
        # known minimum at k1 = 2, k2 = 0.3, scaled by the realisations' count
        return [(math.log(g["k1"] / 2.0)) ** 2 + (g["k2"] - 0.3) ** 2 + 0.0 * len(realisations) for g in gains_list]

    def stability(channel, law, gains):
        return -1.0 if gains["k1"] < 6.0 else +0.5     # sets with k1 >= 6 "destabilise the modes"

    return evaluate, stability, flown


def test_latin_hypercube_fills_every_slice_once():
    u = latin_hypercube(10, 3, np.random.default_rng(1))
    assert u.shape == (10, 3)
    for j in range(3):
        assert sorted(np.floor(u[:, j] * 10).astype(int)) == list(range(10))


def test_reproducible_from_its_seed_within_budget_and_margin():
    proto = Protocol(budget=12, n_initial=6, seed=4)
    ev, st, flown = make_callbacks()
    a = tune("altitude", "x", BOUNDS, ev, st, [None, None], proto)
    ev2, st2, flown2 = make_callbacks()
    b = tune("altitude", "x", BOUNDS, ev2, st2, [None, None], proto)
    assert a.best == b.best and a.best_objective == b.best_objective
    assert [(h.gains, h.objective) for h in a.history] == [(h.gains, h.objective) for h in b.history]
    c = tune("altitude", "x", BOUNDS, *make_callbacks()[:2], [None], Protocol(budget=12, n_initial=6, seed=5))
    assert c.history[0].gains != a.history[0].gains
    assert len(flown) == a.evaluated <= proto.budget
    assert all(g["k1"] < 6.0 for g in flown)                      # never flew an unstable set
    initial_best = min(h.objective for h in a.history if h.stage == "initial")
    assert a.best_objective < initial_best                        # the refinement improved on it
    assert a.best_objective == min(h.objective for h in a.history)


def test_refinement_converges_on_a_known_minimum_with_enough_budget():
    ev, st, _ = make_callbacks()
    r = tune("altitude", "x", BOUNDS, ev, st, [None], Protocol(budget=120, n_initial=10, seed=0))
    assert r.best["k1"] == pytest.approx(2.0, rel=0.03) and r.best["k2"] == pytest.approx(0.3, abs=0.02)


def test_bad_protocol_and_bounds():
    with pytest.raises(ValueError, match="n_initial"):
        Protocol(budget=3, n_initial=5)
    with pytest.raises(ValueError, match="low < high"):
        Bound(2.0, 1.0)
    with pytest.raises(ValueError, match="log bound"):
        Bound(0.0, 1.0, log=True)


def test_default_callbacks_on_a_tiny_budget():
    """The scalar simulator and the sampled-loop margin plugged in (6 s flights: the first step starts at 5 s; 2 sets)."""
    bounds = {"k_P": Bound(1.0, 2.0), "k_I": Bound(0.5, 1.0)}
    proto = Protocol(budget=2, n_initial=2, seed=1)
    runs = [tune("velocity", "tbc", bounds, simulate_objective(duration=6.0), sampled_loop_margin,
                 [None, {"enabled": False}], proto) for _ in range(2)]
    assert runs[0].best == runs[1].best and runs[0].evaluated == 2
    assert math.isfinite(runs[0].best_objective) and runs[0].best_objective > 0


def test_cli_refuses_bad_input_with_one_line_and_exit_2(capsys):
    from hfv_control.tune_cli import main
    assert main(["--channel", "altitude", "--law", "nope"]) == 2
    assert main(["--channel", "altitude", "--law", "hb", "--budget", "2", "--initial", "5"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 2 and all(line.startswith("tune.py: ") for line in err)


def test_cli_tiny_run_and_training_set_from_the_seed(capsys):
    import json

    from hfv_control.tune_cli import main
    from hfv_control.tuning import training_realisations
    assert training_realisations(3, 7) == training_realisations(3, 7) != training_realisations(3, 8)
    assert main(["--channel", "velocity", "--law", "tbc", "--budget", "2", "--initial", "2", "--training", "1",
                 "--duration", "6", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["flown"] == 2 and set(out["best"]) == {"k_P", "k_I"} and len(out["training"]) == 2
