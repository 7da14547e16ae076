"""Scenario files: the shipped one, and clear errors for bad ones."""
import math

import pytest
import yaml

from hfv_control.scenario import DEFAULT_SCENARIO, ScenarioError, load_scenario, parse_scenario
from hfv_plant.uncertainty import Uncertainty


def base():
    return yaml.safe_load(DEFAULT_SCENARIO.read_text())


def test_paper_scenario():
    sc = load_scenario()
    assert sc.initial.V == 7846.4 and sc.initial.h == 85000.0 and sc.duration == 100.0 and sc.rate == 100.0
    assert sc.uncertainty.enabled and sc.uncertainty.start == 50.0 and sc.uncertainty.amplitude == 0.4
    assert sc.uncertainty.frequency == pytest.approx(0.1 * math.pi)
    assert sc.laws == {"velocity": "hb", "altitude": "hb"}
    assert sc.limits.delta_e_max == pytest.approx(math.radians(20.0))
    # a step in the nominal phase and one in the uncertain phase, for each channel
    for prof in (sc.reference.velocity, sc.reference.altitude):
        assert any(s.start < 50 for s in prof.steps) and any(s.start + s.duration > 50 for s in prof.steps)


@pytest.mark.parametrize("edit,match", [
    (lambda d: d.pop("duration"), "missing 'duration'"),
    (lambda d: d.update(duration="long"), "'duration' must be a finite number"),
    (lambda d: d.update(rate=-1), "'rate' must be > 0"),
    (lambda d: d.update(colour="red"), "unknown key"),
    (lambda d: d["laws"].update(altitude="nosuch"), "unknown altitude law 'nosuch'"),
    (lambda d: d["reference"]["altitude"].update(order=2), "order.*>= 4"),
    (lambda d: d["reference"]["velocity"]["steps"].append({"start": 1.0, "change": 1.0}), "missing 'duration'"),
    (lambda d: d["uncertainty"].update(amplitude=1.5), "amplitude"),
    (lambda d: d["limits"].update(Phi_min=2.0), "Phi_min"),
    (lambda d: d.update(swaps=[{"t": 3.0, "channel": "roll", "law": "hb"}]), "channel must be"),
    (lambda d: d.update(gains={"altitude": {"hb": {"K_x": 1.0}}}), "unknown gain"),
    (lambda d: d.update(substeps=0), "substeps"),
    (lambda d: d.update(gains={"altitude": {"hb": {"K_h": -3.0}}}), r"gains.altitude.hb: .*'K_h' must be > 0"),
    (lambda d: d.update(gains={"velocity": {"tbc": {"k_P": "fast"}}}), r"gains.velocity.tbc: .*must be a number"),
    (lambda d: d.update(gains={"altitude": {"hb": {"gain_set": "nope"}}}), "unknown gain set 'nope'"),
    (lambda d: d.update(swaps={"t": 3.0}), "'swaps' must be a list"),
    (lambda d: d.update(swaps=[{"t": 3.0, "channel": "altitude", "law": ["tbc"]}]), "law must name a law"),
    (lambda d: d.update(rate=1.0, duration=0.4), "shorter than one period"),
    (lambda d: d["initial"].update(mach=6.0), r"initial: unknown key.s. mach; known: velocity, altitude"),
    (lambda d: d.update(limits={"Phi_maxx": 1.0}), r"limits: unknown key.s. Phi_maxx; known: Phi_min"),
    (lambda d: d["reference"].update(pitch={}), r"reference: unknown key.s. pitch; known: velocity, altitude"),
    (lambda d: d["reference"]["velocity"].update(shape="ramp"), r"reference.velocity: unknown key.s. shape"),
    (lambda d: d["laws"].update(roll="hb"), r"laws: unknown key.s. roll"),
    (lambda d: d["reference"]["altitude"]["steps"].append({"start": 1.0, "change": 1.0, "duration": 1.0, "ease": 1}),
     r"reference.altitude.steps\[\d+\]: unknown key.s. ease; known: start, change, duration"),
    (lambda d: d["uncertainty"].update(per_coefficient={"CD_0": {"amp": 0.1}}),
     r"uncertainty.per_coefficient.CD_0: unknown key.s. amp; known: amplitude"),
    (lambda d: d.update(sensors={"seeds": 1}), r"sensors: unknown key.s. seeds; known: seed, typical, errors"),
    (lambda d: d.update(sensors={"errors": {"V": {"nois": 1.0}}}), r"sensors.errors.V: unknown key.s. nois"),
])
def test_bad_scenarios(edit, match):
    d = base()
    edit(d)
    with pytest.raises(ScenarioError, match=match):
        parse_scenario(d, "bad.yaml")


def test_bad_files(tmp_path):
    with pytest.raises(ScenarioError, match="cannot read"):
        load_scenario(tmp_path / "missing.yaml")
    p = tmp_path / "broken.yaml"
    p.write_text("a: [1, 2\n")
    with pytest.raises(ScenarioError, match="not valid YAML"):
        load_scenario(p)
    p.write_text("- 1\n- 2\n")
    with pytest.raises(ScenarioError, match="mapping"):
        load_scenario(p)


def test_gains_and_swaps_are_read(tmp_path):
    d = base()
    d["gains"] = {"altitude": {"tbc": {"k1": 0.8}}}
    d["swaps"] = [{"t": 40.0, "channel": "altitude", "law": "tbc"}, {"t": 10.0, "channel": "velocity", "law": "tbc"}]
    p = tmp_path / "s.yaml"
    p.write_text(yaml.safe_dump(d))
    sc = load_scenario(p)
    assert sc.gains == {"altitude": {"tbc": {"k1": 0.8}}}
    assert [s.t for s in sc.swaps] == [10.0, 40.0]
    from hfv_control.laws import law_class
    from hfv_sim.simulator import law_factory     # the gains reach the law; others keep defaults
    law = law_factory(sc, "altitude", 0.01)("tbc")
    assert law.gains["k1"] == 0.8 and law.gains["k2"] == law.GAINS["k2"].default
    assert law_factory(sc, "altitude", 0.01)("hb").gains["K_h"] == law_class("altitude", "hb").GAINS["K_h"].default


def test_uncertainty_keys_of_the_generalisation():
    data = yaml.safe_load(DEFAULT_SCENARIO.read_text())
    data["uncertainty"].update(phase=1.0, ramp=2.0, coefficients=["CL_0", "CD_0"],
                               per_coefficient={"CD_0": {"amplitude": 0.2, "phase": 0.5}})
    unc = parse_scenario(data).uncertainty.make()
    assert unc.coefficients == {"CL_0", "CD_0"}
    assert unc.sines() == (("CL_0", 0.4, 0.1 * math.pi, 1.0), ("CD_0", 0.2, 0.1 * math.pi, 0.5))
    assert unc.ramp == 2.0
    data["uncertainty"]["wobble"] = 1
    with pytest.raises(ScenarioError, match="uncertainty: unknown key.s. wobble; known: enabled, start"):
        parse_scenario(data)
    assert parse_scenario(yaml.safe_load(DEFAULT_SCENARIO.read_text())).uncertainty.make() == Uncertainty()


def test_the_key_table_gives_the_loaders_defaults():
    """Each part's key table (the generated reference's source) holds the defaults its loader
    applies, the plant's part's alone too."""
    from hfv_plant.scenario import PLANT_KEYS as KEYS
    from hfv_plant.scenario import parse_plant_part
    d = base()
    for section in ("uncertainty", "limits", "sensors"):
        d.pop(section, None)
    d.pop("rate", None)
    d.pop("substeps", None)
    d["initial"].pop("flight_path_deg", None)
    sc = parse_scenario(d, "defaults.yaml")
    plant = parse_plant_part(d, "defaults.yaml")
    assert all(getattr(plant, f) == getattr(sc, f) for f in ("rate", "substeps", "initial", "limits", "uncertainty",
                                                              "sensors"))
    assert sc.rate == KEYS[""]["rate"].default and sc.substeps == KEYS[""]["substeps"].default
    assert sc.initial.gamma == KEYS["initial"]["flight_path_deg"].default
    assert sc.limits.Phi_min == KEYS["limits"]["Phi_min"].default
    assert sc.limits.delta_e_max == pytest.approx(math.radians(KEYS["limits"]["delta_e_max_deg"].default), rel=1e-15)
    assert sc.uncertainty.start == KEYS["uncertainty"]["start"].default
    assert sc.uncertainty.amplitude == KEYS["uncertainty"]["amplitude"].default


def test_the_plant_part_is_read_by_hfv_plant_and_is_the_scenarios():
    """Packages by role: the plant node reads the plant's part alone (hfv_plant.scenario), the
    laws' part is hfv_control's; the whole file joins them, field for field."""
    from hfv_plant.scenario import PLANT_KEYS, load_plant_part, parse_plant_part

    whole, plant = load_scenario(), load_plant_part()
    for key in ("name", "description", "initial", "rate", "duration", "substeps", "uncertainty", "limits", "sensors",
                "source"):
        assert getattr(plant, key) == getattr(whole, key), key
    data = base()
    data["laws"] = {"velocity": "nosuch", "altitude": "hb"}       # the laws' part: not the plant's business
    assert parse_plant_part(data, "x.yaml").initial == whole.initial
    with pytest.raises(ScenarioError, match="x.yaml: laws.velocity: unknown velocity law 'nosuch'"):
        parse_scenario(data, "x.yaml")
    data = base()
    data["limits"]["Phi_max"] = "lots"
    with pytest.raises(ScenarioError, match="x.yaml: limits: 'Phi_max' must be a finite number"):
        parse_plant_part(data, "x.yaml")
    with pytest.raises(ScenarioError, match=r"x.yaml: initial: unknown key.s. mach"):   # its own table, alone too
        parse_plant_part({**base(), "initial": {"velocity": 7846.4, "altitude": 85000.0, "mach": 6}}, "x.yaml")
    from hfv_control.scenario import CONTROL_KEYS
    with pytest.raises(ScenarioError, match=r"x.yaml: unknown key.s. colour; known: name, .*sensors, reference, laws"):
        parse_scenario({**base(), "colour": "red"}, "x.yaml")      # the joined loader: keys of neither part
    top = PLANT_KEYS[""], CONTROL_KEYS[""]
    assert not set(top[0]) & set(top[1]) and set(base()) <= set(top[0]) | set(top[1])
