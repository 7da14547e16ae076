"""The package dependency DAG:
hfv_msgs <- hfv_runtime <- hfv_plant <- hfv_control <- hfv_sim <- hfv_tools <- hfv_campaign <- hfv_bringup.

Every module's imports (also those inside functions) are read with ast: a package imports
only packages below it, and its package.xml lists every ROS package and Python library it
imports (libraries without a rosdep key, installed by pip, are named in a comment there).
The node side (the contract and node runtime, the pure cores, the nodes) neither imports nor
depends on, directly or through another hfv package, a bag, plotting or analysis library.
"""
import ast
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest

SRC = Path(__file__).resolve().parents[1] / "src"
ORDER = ("hfv_msgs", "hfv_runtime", "hfv_plant", "hfv_control", "hfv_sim", "hfv_tools", "hfv_campaign", "hfv_bringup")
#: What the plant and controller nodes run from (the plant node is hfv_plant's, the controller
#: and reference nodes hfv_control's)
NODE_SIDE = ("hfv_runtime", "hfv_plant", "hfv_control")

#: Libraries of the bag/analysis side that the node side must not pull in
ANALYSIS_ONLY = {"matplotlib", "rosbags", "mcap", "foxglove", "dask", "distributed", "pyarrow", "tqdm"}
#: import name -> package.xml key (ROS packages are keyed by their own name)
ROSDEP = {"numpy": "python3-numpy", "scipy": "python3-scipy", "yaml": "python3-yaml", "numba": "python3-numba",
          "matplotlib": "python3-matplotlib"}
ROS = {"rclpy", "rcl_interfaces", "rosgraph_msgs", "ament_index_python", "builtin_interfaces", "std_msgs"}
PIP_ONLY = {"rosbags", "mcap", "dask", "distributed", "pyarrow", "tqdm", "foxglove"}
#: ROS imports: only in a package's nodes (``*_node.py``)
ROS_MODULES = ROS | {"hfv_msgs"}


def imports_in(path: Path) -> set:
    """Top-level names one module imports (also inside functions)."""
    names = set()
    for node in ast.walk(ast.parse(path.read_text(), str(path))):
        if isinstance(node, ast.Import):
            names |= {a.name.split(".")[0] for a in node.names}
        elif isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
            names.add(node.module.split(".")[0])
    return names


def sources(pkg: str) -> list:
    """The modules of src/<pkg>/<pkg>, without what runs write under __pycache__ (the batched
    engine's generated kernels: kernel.py, which writes them, is checked itself)."""
    return [p for p in (SRC / pkg / pkg).rglob("*.py") if "__pycache__" not in p.parts]


def imports_of(pkg: str) -> set:
    """Top-level names imported by the modules of src/<pkg>/<pkg>."""
    names = set().union(*(imports_in(path) for path in sources(pkg)))
    return names - set(sys.stdlib_module_names) - {"__future__"}


def exec_depends(pkg: str) -> set:
    return {e.text for e in ET.parse(SRC / pkg / "package.xml").getroot().iter("exec_depend")}


def hfv_closure(pkg: str) -> set:
    """pkg and every hfv package it depends on (package.xml), transitively."""
    seen, todo = set(), [pkg]
    while todo:
        p = todo.pop()
        if p not in seen:
            seen.add(p)
            todo += [d for d in exec_depends(p) if d in ORDER]
    return seen


@pytest.mark.parametrize("pkg", ORDER[1:])
def test_imports_follow_the_dag(pkg):
    below = set(ORDER[:ORDER.index(pkg)])
    hfv = {n for n in imports_of(pkg) if n.startswith("hfv_")} - {pkg}
    assert hfv <= below, f"{pkg} imports {sorted(hfv - below)}, which depend on it"


@pytest.mark.parametrize("pkg", ORDER[1:])
def test_package_xml_lists_every_import(pkg):
    names = imports_of(pkg) - {pkg}
    deps = exec_depends(pkg)
    unknown = names - ROS - PIP_ONLY - set(ROSDEP) - set(ORDER)
    assert not unknown, f"{pkg}: classify these imports in this test: {sorted(unknown)}"
    wanted = {ROSDEP.get(n, n) for n in names - PIP_ONLY}
    assert wanted <= deps, f"{pkg}/package.xml lacks {sorted(wanted - deps)}"
    text = (SRC / pkg / "package.xml").read_text()
    for lib in names & PIP_ONLY:
        assert lib in text and "pip" in text, f"{pkg}/package.xml: say that {lib} comes from pip"


@pytest.mark.parametrize("pkg", NODE_SIDE)
def test_the_node_side_pulls_in_no_bag_or_plotting_library(pkg):
    closure = hfv_closure(pkg) - {"hfv_msgs"}
    assert closure <= set(NODE_SIDE), f"{pkg} depends on {sorted(closure - set(NODE_SIDE))}"
    for p in closure:
        assert not imports_of(p) & ANALYSIS_ONLY, f"{p} imports {sorted(imports_of(p) & ANALYSIS_ONLY)}"
        listed = exec_depends(p) & {ROSDEP.get(n, n) for n in ANALYSIS_ONLY}
        text = (SRC / p / "package.xml").read_text()
        assert not listed and not any(lib in text for lib in ANALYSIS_ONLY), f"{p}/package.xml names an analysis library"


def test_the_offline_engines_pull_in_no_bag_plotting_or_distribution_library():
    """hfv_sim may compute (numpy, numba, scipy) but writes no bag and draws nothing: those
    are hfv_tools', the distribution is hfv_campaign's."""
    for p in hfv_closure("hfv_sim"):
        assert not imports_of(p) & ANALYSIS_ONLY, f"{p} imports {sorted(imports_of(p) & ANALYSIS_ONLY)}"


@pytest.mark.parametrize("pkg", ("hfv_plant", "hfv_control", "hfv_sim"))
def test_the_pure_cores_import_no_ros(pkg):
    """Packages by role: each holds its nodes, thin shells over cores that import no ROS."""
    for path in sources(pkg):
        if not path.name.endswith("_node.py"):
            ros = imports_in(path) & ROS_MODULES
            assert not ros, f"{path.relative_to(SRC)} imports {sorted(ros)}"


def test_every_package_is_built_by_the_bootstrap():
    sys.path.insert(0, str(SRC.parent / "scripts"))
    try:
        import _bootstrap
    finally:
        sys.path.pop(0)
    assert set(_bootstrap.PACKAGES) == set(ORDER) == {p.parent.name for p in SRC.glob("*/package.xml")}
