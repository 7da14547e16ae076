"""Law plug-ins: the entry points of group hfv.laws and HFV_LAW_MODULES reach every lookup,
a plug-in that fails names its entry point and distribution, scripts/laws.py lists them all.

A plug-in distribution is made the way an installer leaves one on sys.path (tests/plugin_dist.py),
so the real importlib.metadata machinery finds it; each case runs in its own process (the
registry loads plug-ins once per process)."""
import json
import os
import subprocess
import sys
from pathlib import Path

from hfv_control.laws import Gain, available_laws, law_origin
from hfv_control.laws.catalog import catalog, format_catalog
from plugin_dist import make_distribution

ROOT = Path(__file__).resolve().parents[1]
PLUGIN = '''
from hfv_control.laws import register_law
from hfv_control.laws.tbc import TBCVelocity


@register_law
class Demo(TBCVelocity):
    """A TBC velocity law under another name."""
    name = "demo"
'''


def run_py(code: str, pythonpath: Path, **env) -> subprocess.CompletedProcess:
    e = dict(os.environ, PYTHONPATH=os.pathsep.join([str(pythonpath), os.environ.get("PYTHONPATH", "")]), **env)
    return subprocess.run([sys.executable, "-c", code], env=e, capture_output=True, text=True, timeout=120)


def laws_script(pythonpath: Path, *args: str, **env) -> subprocess.CompletedProcess:
    e = dict(os.environ, PYTHONPATH=os.pathsep.join([str(pythonpath), os.environ.get("PYTHONPATH", "")]), **env)
    return subprocess.run([sys.executable, str(ROOT / "scripts" / "laws.py"), *args], env=e, capture_output=True,
                          text=True, timeout=120)


def test_an_entry_point_plugin_is_listed_with_its_origin_and_flies_offline_and_batched(tmp_path):
    path = make_distribution(tmp_path / "site", "demo_plugin", PLUGIN, "demo_plugin")
    run = laws_script(path, "--json")
    assert run.returncode == 0, run.stderr
    entry = {(e["channel"], e["name"]): e for e in json.loads(run.stdout)}[("velocity", "demo")]
    assert entry["origin"] == "entry point entry = demo_plugin (demo-laws 0.3)"
    assert entry["gains"]["k_P"]["allowed"] == "> 0"
    fly = run_py("from hfv_control.scenario import load_scenario; from hfv_sim.simulator import simulate\n"
                 "from hfv_sim.batch import RunSpec, run_batch\n"
                 "sc = load_scenario()\n"
                 "res = simulate(sc, 'demo', 'hb', duration=0.2)\n"
                 "row, = run_batch([RunSpec(sc, velocity_law='demo', duration=0.2)])\n"
                 "print(res.law_name['velocity'][0], row['laws']['velocity'])", path)
    assert fly.returncode == 0, fly.stderr
    assert fly.stdout.split() == ["demo", "demo"]


def test_an_entry_point_may_name_the_class_itself(tmp_path):
    source = PLUGIN.replace("@register_law\n", "")
    path = make_distribution(tmp_path / "site", "demo_class", source, "demo_class:Demo")
    run = run_py("from hfv_control.laws import available_laws, law_origin\n"
                 "print('demo' in available_laws('velocity'), law_origin('velocity', 'demo'))", path)
    assert run.returncode == 0, run.stderr
    assert run.stdout.strip() == "True entry point entry = demo_class:Demo (demo-laws 0.3)"


def test_a_plugin_that_fails_to_import_is_named_with_its_distribution(tmp_path):
    path = make_distribution(tmp_path / "site", "broken_plugin", "import no_such_module_here\n", "broken_plugin",
                             dist="broken-laws")
    run = laws_script(path)
    assert run.returncode == 2
    assert ("law plug-in 'entry = broken_plugin' (entry point group hfv.laws, distribution broken-laws 0.3) failed "
            "to load: ModuleNotFoundError: No module named 'no_such_module_here'") in run.stderr
    assert "python scripts/pip.py uninstall broken-laws" in run.stderr
    sim = subprocess.run([sys.executable, str(ROOT / "scripts" / "simulate.py"), "--duration", "0.1", "--no-bag"],
                         env=dict(os.environ, PYTHONPATH=str(path)), capture_output=True, text=True, timeout=120)
    assert sim.returncode != 0 and "distribution broken-laws 0.3" in sim.stderr and "Traceback" not in sim.stderr


def test_a_module_of_hfv_law_modules_is_listed_as_such(tmp_path):
    (tmp_path / "quick_laws.py").write_text(PLUGIN)
    run = laws_script(tmp_path, HFV_LAW_MODULES="quick_laws")
    assert run.returncode == 0, run.stderr
    assert "velocity law 'demo'  [HFV_LAW_MODULES module quick_laws]  quick_laws.Demo" in run.stdout
    bad = laws_script(tmp_path, HFV_LAW_MODULES="not_there")
    assert bad.returncode == 2
    assert "HFV_LAW_MODULES: module 'not_there' failed to import: ModuleNotFoundError" in bad.stderr


def test_the_catalogue_of_the_built_in_laws():
    entries = {(e["channel"], e["name"]): e for e in catalog()}
    assert {("velocity", "hb"), ("velocity", "tbc"), ("altitude", "hb"), ("altitude", "tbc")} <= set(entries)
    hb = entries[("altitude", "hb")]
    assert hb["origin"] == law_origin("altitude", "hb") == "built-in"
    assert hb["gains"]["N"]["allowed"] == "integer >= 2" and hb["gains"]["derivatives"]["allowed"] == "measured | model"
    assert hb["gain_sets"]["paper"]["K_h"] == 50.0
    text = format_catalog(catalog())
    assert "altitude law 'tbc'  [built-in]  hfv_control.laws.tbc.TBCAltitude" in text
    assert "gain set 'textbook': elevator_lift = False, synthetic_output = False" in text
    assert available_laws("velocity") == tuple(sorted(available_laws("velocity")))


def test_every_check_of_a_gain_is_described():
    assert [Gain(1.0, c, choices=("a", "b"), low=3).describe()
            for c in ("positive", "nonnegative", "bool", "probability", "integer", "choice")] == [
        "> 0", ">= 0", "true | false", "in (0, 1)", "integer >= 3", "a | b"]


def test_run_graph_stops_before_any_node_on_a_broken_plugin(tmp_path):
    path = make_distribution(tmp_path / "site", "broken_plugin", "raise RuntimeError('boom')\n", "broken_plugin",
                             dist="broken-laws")
    run = subprocess.run([sys.executable, str(ROOT / "scripts" / "run_graph.py"), "--duration", "0.1", "--no-record"],
                         env=dict(os.environ, PYTHONPATH=str(path)), capture_output=True, text=True, timeout=120)
    assert run.returncode == 2
    assert run.stderr.startswith("run_graph: law plug-in 'entry = broken_plugin' (entry point group hfv.laws, "
                                 "distribution broken-laws 0.3) failed to load: RuntimeError: boom"), run.stderr


def test_a_distribution_shadowed_further_down_the_path_is_not_loaded(tmp_path):
    first = make_distribution(tmp_path / "first", "demo_plugin", PLUGIN, "demo_plugin")
    later = make_distribution(tmp_path / "later", "broken_plugin", "raise RuntimeError('shadowed')\n", "broken_plugin")
    run = run_py("from hfv_control.laws import available_laws; print(available_laws('velocity'))",
                 Path(os.pathsep.join([str(first), str(later)])))
    assert run.returncode == 0, run.stderr
    assert "'demo'" in run.stdout
