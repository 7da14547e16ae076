"""The offline closed loop: boundedness of both laws over the paper's scenario with and
without eq. 60, determinism, the timing convention, divergence reporting, bags, the CLI."""
import math
import re

import numpy as np
import pytest

from hfv_control.laws import PlantState, ReferenceSample
from hfv_control.scenario import DEFAULT_SCENARIO, Swap, load_scenario
from hfv_tools.simulate_cli import main
from hfv_sim.simulator import initial_inputs, law_factory, simulate
from hfv_tools.sim_bag import write_bag
from hfv_plant.plant import Plant
from hfv_plant.sensors import measurement
from hfv_plant.uncertainty import Uncertainty

SC = load_scenario()
DEG = math.pi / 180


@pytest.mark.parametrize("law", ["hb", "tbc"])
@pytest.mark.parametrize("uncertainty", [False, True])
def test_closed_loop_stays_bounded_over_the_scenario(law, uncertainty):
    res = simulate(SC, law, law, uncertainty=uncertainty)
    assert not res.diverged and res.t[-1] == pytest.approx(SC.duration)
    # the FWNN input ranges of section 4 bound the flight
    assert 7700 <= res.V.min() and res.V.max() <= 8700
    assert np.max(np.abs(res.x[:, 2])) < 5 * DEG and np.max(np.abs(res.x[:, 3])) < 10 * DEG
    assert np.max(np.abs(res.x[:, 4])) < 10 * DEG
    # tracking within 5 % of the commanded changes (300 ft/s, 2000 ft)
    assert np.max(np.abs(res.V_error)) < 0.05 * 300 and np.max(np.abs(res.h_error)) < 0.05 * 2000
    assert np.all(np.isfinite(res.command["velocity"])) and np.all(np.isfinite(res.command["altitude"]))
    assert (res.factor != 1.0).any() == uncertainty


def test_runs_are_deterministic():
    a = simulate(SC, "hb", "tbc", duration=10.0, swaps=[Swap(5.0, "altitude", "hb")])
    b = simulate(SC, "hb", "tbc", duration=10.0, swaps=[Swap(5.0, "altitude", "hb")])
    assert np.array_equal(a.x, b.x) and np.array_equal(a.ref, b.ref)
    for ch in ("velocity", "altitude"):
        assert np.array_equal(a.command[ch], b.command[ch])
        for key in a.diagnostics[ch]:
            assert np.array_equal(a.diagnostics[ch][key], b.diagnostics[ch][key])
    assert a.events == b.events


def test_timing_convention_x_k_to_u_k_to_x_k1():
    """Replaying the recorded (x_k, r_k) through fresh laws gives the recorded u_k, and one
    plant step from x_k under u_k gives the recorded x_{k+1}."""
    res = simulate(SC, "hb", "hb", duration=3.0)
    laws = {ch: law_factory(SC, ch, res.dt)("hb") for ch in ("velocity", "altitude")}
    before = initial_inputs(SC)
    plant = Plant(uncertainty=Uncertainty.off(), limits=SC.limits, rate=SC.rate, substeps=SC.substeps)
    assert (res.Phi_applied[0], res.de_applied[0]) == before  # x_0 carries the trim inputs that held it
    for k in range(len(res.t) - 1):
        Pa, da = res.Phi_applied[k], res.de_applied[k]
        s = PlantState(k, res.t[k], *res.x[k], res.alpha[k], res.qbar[k], res.factor[k], Pa, da,
                       measurement(res.sensed[k], plant.params.g))
        r = ReferenceSample(k, res.t[k], *res.ref[k])
        u = (laws["velocity"].step(s, r).value, laws["altitude"].step(s, r).value)
        assert u == (res.command["velocity"][k], res.command["altitude"][k])
        plant.reset(res.x[k], step=k)
        assert plant.step(*u).x == tuple(res.x[k + 1])


def test_paper_gains_with_the_textbook_reading_diverge_and_are_reported():
    res = simulate(SC, "hb", "hb", duration=10.0, uncertainty=False,
                   gains={"altitude": {"hb": {"gain_set": "paper"}}})
    assert res.diverged and res.t[-1] < 10.0
    assert len(res.command["altitude"]) == len(res.t) - 1


def test_bag_holds_every_topic(tmp_path):
    from hfv_tools.bag_io import BagReader

    path = tmp_path / "run"
    res = simulate(SC, "hb", "hb", duration=0.5, swaps=[Swap(0.2, "altitude", "tbc")])
    write_bag(res, str(path))
    counts, states, alt = {}, [], []
    with BagReader(path).open() as bag:
        for topic, t_ns, msg in bag.messages():
            counts[topic] = counts.get(topic, 0) + 1
            if topic == "/hfv/state":
                states.append((t_ns, msg.step, msg.altitude))
            elif topic == "/hfv/altitude/command":
                alt.append((msg.step, msg.elevator, msg.law, msg.flight_path_command_clipped))
            elif topic == "/hfv/events":
                event = msg
    n = len(res.t)
    assert counts == {"/clock": n, "/hfv/state": n, "/hfv/reference": n, "/hfv/velocity/command": n - 1,
                      "/hfv/altitude/command": n - 1, "/hfv/events": 1}
    assert [s[1] for s in states] == list(range(n)) and states[-1][0] == round(0.5e9)
    assert states[7][2] == res.x[7, 1]
    assert alt[30][1] == res.command["altitude"][30] and alt[30][2] == "tbc" and alt[10][2] == "hb"
    assert event.kind == "switch" and event.to_law == "tbc" and event.step == 20
    assert event.command_after == res.command["altitude"][20]


def test_too_short_a_run_and_a_non_finite_command(monkeypatch):
    with pytest.raises(ValueError, match="shorter than one period"):
        simulate(SC, duration=0.004)
    with pytest.raises(ValueError, match="t must be a finite time"):
        simulate(SC, duration=1.0, swaps=[(math.nan, "altitude", "tbc")])
    from hfv_control.laws import DIAGNOSTICS
    from hfv_control.laws.tbc import TBCVelocity

    def nan_after_a_while(self, s, r):
        return (math.nan if s.t >= 0.05 else s.Phi_applied), dict.fromkeys(DIAGNOSTICS["velocity"], 0.0)

    monkeypatch.setattr(TBCVelocity, "_step", nan_after_a_while)
    res = simulate(SC, "tbc", "hb", duration=0.1)
    # refused, held, reported, and the run goes on (hfv_plant.loop): the trim input is the last good one
    assert not res.diverged and len(res.t) == 11 and np.all(np.isfinite(res.x))
    trim_Phi = float(res.Phi_applied[0])
    assert np.all(np.isnan(res.command["velocity"][5:])) and np.all(res.Phi_applied[6:] == trim_Phi)
    assert res.faults == 5 and [e.step for e in res.plant_events] == [5, 6, 7, 8, 9]
    assert res.plant_events[0].detail == (f"non-finite velocity command nan from law 'tbc' for step 5: "
                                          f"not integrated, holding the last good command {trim_Phi!r}")


def test_cli_bad_inputs_are_one_line_errors(tmp_path, capsys):
    import yaml

    def scenario(edit):
        d = yaml.safe_load(DEFAULT_SCENARIO.read_text())
        edit(d)
        f = tmp_path / f"s{len(list(tmp_path.iterdir()))}.yaml"
        f.write_text(yaml.safe_dump(d))
        return str(f)

    (tmp_path / "a_file").write_text("")
    cases = [
        (["--law", "pid"], "unknown velocity law 'pid'"),
        (["--swap", "3:altitude"], "expected T:CHANNEL=LAW"),
        (["--swap", "1.2.3:altitude=tbc"], "expected T:CHANNEL=LAW with T in seconds"),
        (["--swap", "3:altitude=pid"], "unknown altitude law 'pid'"),
        (["--swap=-1:altitude=tbc"], "T must be a time >= 0"),
        (["--duration", "-1"], "positive number of seconds"),
        (["--duration", "1e-9"], "shorter than one period"),
        (["--scenario", str(tmp_path / "none.yaml")], "cannot read scenario file"),
        (["--scenario", scenario(lambda d: d.update(gains={"altitude": {"hb": {"K_h": -1}}}))], "'K_h' must be > 0"),
        (["--scenario", scenario(lambda d: d.update(gains={"altitude": {"hb": {"elevator_lift": False}}}))],
         "synthetic_output needs elevator_lift"),
        (["--scenario", scenario(lambda d: d["initial"].update(velocity=3000.0))], "initial trim: .*actuator limits"),
        # the trim (delta_e = 12.3 deg) must lie within the scenario's own limits, not the defaults
        (["--scenario", scenario(lambda d: d["limits"].update(delta_e_max_deg=10.0))],
         r"initial trim: .*delta_e = 12.33 deg, outside the actuator limits .*\[-20, 10\] deg"),
    ]
    for argv, msg in cases:
        assert main(argv + ["--no-bag"]) == 2, argv
        err = capsys.readouterr().err
        assert err.startswith("simulate.py: error: ") and err.count("\n") == 1 and re.search(msg, err), (argv, err)
    assert main(["--duration", "0.1", "--bag", str(tmp_path / "a_file" / "bag")]) == 2
    assert "cannot create the bag's folder" in capsys.readouterr().err


def test_cli(tmp_path, capsys):
    assert main(["--law", "tbc", "--duration", "2", "--no-bag"]) == 0
    out = capsys.readouterr().out
    assert "velocity=tbc altitude=tbc" in out and "nominal 0-2 s" in out and "uncertain 50" not in out
    assert main(["--law", "pid", "--no-bag"]) == 2
    assert "unknown velocity law 'pid'" in capsys.readouterr().err
    assert main(["--swap", "3:roll=hb", "--no-bag"]) == 2
    bag = tmp_path / "b"
    assert main(["--duration", "0.2", "--bag", str(bag), "--altitude-law", "tbc", "--swap", "0.1:both=hb"]) == 0
    assert (bag / "metadata.yaml").exists()
    assert main(["--duration", "0.2", "--bag", str(bag)]) == 2      # exists already
