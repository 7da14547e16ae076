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


@pytest.mark.parametrize("law, unstable, stable", [("hb", "CL_delta_e x1.4", "CL_delta_e x0.6"),
                                                     ("tbc", "c_e x0.6", "c_e x1.4")])
def test_the_screens_ratio_directions_agree_with_flights_of_the_frozen_plant(law, unstable, stable):
    """Independent of the linearisation: the closed loop flown (simulate, 4.5 s at the trim of
    the frozen plant, no command yet) at the 2026-12-16 winners. Where the screen finds a mode
    growing faster than 2 1/s the flight leaves the envelope or swings the elevator across its
    whole range; where it finds every mode decaying, alpha stays within a degree."""
    from hfv_campaign.tune import PREVIOUS
    from hfv_control.laws.tuned import read_gain_sets
    from hfv_control.scenario import load_scenario
    from hfv_sim.simulator import simulate
    from hfv_sim.tuning import frozen_margins
    g = {ch: read_gain_sets()[PREVIOUS][(ch, law)] for ch in ("velocity", "altitude")}
    modes = frozen_margins(law, law, g["velocity"], g["altitude"], points=(unstable, stable))
    assert modes[unstable] > 2.0 and modes[stable] < 0.0
    flights = {p: simulate(load_scenario(), law, law, uncertainty=False, duration=4.5,
                           gains={ch: {law: v} for ch, v in g.items()}, plant_params=point_params(p))
               for p in (unstable, stable)}
    bad, good = flights[unstable], flights[stable]
    assert bad.diverged or np.degrees(np.ptp(bad.de_applied)) >= 39.9
    assert not good.diverged and np.degrees(np.ptp(good.alpha)) < 1.0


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


def test_the_protocol_reproduces_from_its_seeds(tmp_path):
    """Two runs of the whole protocol (two search seeds, both channels) on a tiny budget, one
    search after the other and as Dask tasks on two local workers, give the same winners,
    objectives and histories; the seeds search differently on the same training draws; the
    file written makes the chosen pair the law's default and keeps the replaced pair."""
    import yaml

    from hfv_campaign.tune import PREVIOUS, previous_pair, tune_all, write_tuned
    from hfv_control.laws import law_class
    from hfv_control.laws.tuned import apply_tuned, read_gain_sets, read_tuned
    proto = Protocol(budget=3, n_initial=3, growth=dict.fromkeys(DIRECTIONS, 50.0))
    a, b = (tune_all(("tbc",), proto, n_training=1, duration=6.0, jobs=jobs, seeds=(2, 3)) for jobs in (1, 2))
    strip = lambda d: {s: {ch: {k: v for k, v in e.items() if k != "wall_s"} if ch in ("altitude", "velocity") else e  # noqa: E731
                           for ch, e in c.items()} for s, c in d["history"]["tbc"].items()}
    assert strip(a) == strip(b) and a["laws"] == b["laws"]
    seeds = a["history"]["tbc"]
    assert seeds[2]["altitude"]["history"][0]["gains"] != seeds[3]["altitude"]["history"][0]["gains"]
    assert all(e["flown"] <= 3 for c in seeds.values() for ch, e in c.items() if ch != "pair")
    assert seeds[2]["velocity"]["partner"] == seeds[2]["altitude"]["gains"]          # altitude first
    sel = a["selection"]["tbc"]
    assert sel["best_seed"] == min(seeds, key=lambda s: seeds[s]["pair"]["objective"])
    winner = {ch: seeds[sel["best_seed"]][ch]["gains"] for ch in ("altitude", "velocity")}
    kept = a["gain_sets"][PREVIOUS]["tbc"]
    assert kept == {ch: pytest.approx(g) for ch, g in previous_pair("tbc").items()}
    assert {ch: e["gains"] for ch, e in a["laws"]["tbc"].items()} == (winner if sel["adopted"] else kept)
    path = tmp_path / "tuned.yaml"
    write_tuned(a, path)
    assert read_tuned(path)[("altitude", "tbc")] == a["laws"]["tbc"]["altitude"]["gains"]
    assert read_gain_sets(path)[PREVIOUS][("velocity", "tbc")] == kept["velocity"]
    assert "history" not in yaml.safe_load(path.read_text())
    bad = tmp_path / "bad.yaml"
    bad.write_text("laws: {tbc: {velocity: {gains: {nope: 1.0}}}}")
    with pytest.raises(ValueError, match="no gain 'nope'"):
        apply_tuned(bad)
    assert "nope" not in law_class("velocity", "tbc").GAINS


def test_a_law_adopts_its_best_seed_only_if_it_beats_the_previous_pair():
    from hfv_campaign.tune import select
    seeds = {s: {"altitude": {"gains": {}}, "velocity": {"gains": {}}, "pair": {"objective": v}}
             for s, v in ((13, 3e6 + 2.0), (14, 2e6 + 9.0), (15, 2e6 + 1.0))}
    assert select(seeds, {"objective": 2e6 + 1.5}) | {"seeds": None} == \
        {"best_seed": 15, "adopted": True, "previous": {"objective": 2e6 + 1.5}, "seeds": None}
    assert not select(seeds, {"objective": 2e6 + 1.0})["adopted"]        # a tie keeps the previous pair


def test_the_laws_defaults_are_the_tuned_file_and_the_other_gain_sets_are_kept():
    from hfv_campaign.tune import PREVIOUS
    from hfv_control.laws import law_class, make_law
    from hfv_control.laws.tuned import UNTUNED, read_gain_sets, read_tuned
    tuned = read_tuned()
    assert tuned, "laws/tuned_gains.yaml is missing"
    for (ch, law), gains in tuned.items():
        cls = law_class(ch, law)
        assert {k: cls.GAINS[k].default for k in gains} == gains
        assert set(cls.GAIN_SETS[UNTUNED]) == set(gains)
    previous = read_gain_sets()[PREVIOUS]
    assert set(previous) == set(tuned)
    for (ch, law), gains in previous.items():                  # selectable like untuned and paper
        assert make_law(ch, law, 0.01, gain_set=PREVIOUS).gains | gains == make_law(ch, law, 0.01, gain_set=PREVIOUS).gains
    assert previous[("altitude", "hb")]["K_h"] == 2.66657 and previous[("altitude", "hb")]["omega_d"] == 10.0
    assert law_class("altitude", "hb").GAIN_SETS["paper"]["K_h"] == 50.0   # the paper's set stays


def test_the_training_draws_are_flyable_and_disjoint_from_every_studys_draws():
    """The committed run's training draws: >= 32, the per-coefficient +-40 % family kept
    flyable, and no sample seed any study may fly (every candidate of a rejection sampling)."""
    import yaml

    from hfv_campaign import families
    from hfv_campaign.spec import load_spec, sample_seed, studies
    from hfv_campaign.tune import training_seeds
    from hfv_control.laws.tuned import TUNED_FILE
    train = yaml.safe_load(TUNED_FILE.read_text())["training"]
    assert train["samples"] >= 32 and train["flyable"] and len(set(train["sample_seeds"])) == train["samples"]
    assert load_spec(train["distribution"]).raw["vary"] == load_spec("heldout").raw["vary"]
    assert train["sample_seeds"] == training_seeds(train["samples"], train["seed"], train["sample_ids"])
    for name in studies():
        spec = load_spec(name)
        limit = families.MAX_TRIES * spec.samples if spec.keep == "flyable" else spec.samples
        assert not {sample_seed(spec.seed, i) for i in range(limit)} & set(train["sample_seeds"]), name


def test_cli_refuses_bad_input_with_one_line_and_exit_2(capsys, tmp_path):
    from hfv_campaign.tune_cli import main
    assert main(["--laws", "nope", "--out", str(tmp_path / "t.yaml")]) == 2
    assert main(["--budget", "2", "--initial", "5", "--out", str(tmp_path / "t.yaml")]) == 2
    assert main(["--out", str(tmp_path / "no" / "t.yaml")]) == 2
    assert main(["--search-seeds", "1,x", "--out", str(tmp_path / "t.yaml")]) == 2
    assert main(["--growth", "CM_q=1", "--out", str(tmp_path / "t.yaml")]) == 2
    assert main(["--search-seeds", "1,1", "--budget", "1", "--initial", "1", "--out", str(tmp_path / "t.yaml")]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 6 and all(line.startswith("tune.py: ") for line in err)
    assert not list(tmp_path.iterdir())
