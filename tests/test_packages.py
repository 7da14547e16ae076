"""The package dependency DAG: hfv_msgs <- hfv_tools <- hfv_plant <- hfv_control <- hfv_campaign <- hfv_bringup.

Every module's imports (also those inside functions) are read with ast: a package imports
only packages below it, and its package.xml lists every ROS package and Python library it
imports (libraries without a rosdep key, installed by pip, are named in a comment there).
"""
import ast
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest

SRC = Path(__file__).resolve().parents[1] / "src"
ORDER = ("hfv_msgs", "hfv_tools", "hfv_plant", "hfv_control", "hfv_campaign", "hfv_bringup")
#: import name -> package.xml key (ROS packages are keyed by their own name)
ROSDEP = {"numpy": "python3-numpy", "scipy": "python3-scipy", "yaml": "python3-yaml",
          "matplotlib": "python3-matplotlib"}
ROS = {"rclpy", "rcl_interfaces", "rosgraph_msgs", "ament_index_python", "builtin_interfaces", "std_msgs"}
PIP_ONLY = {"rosbags", "mcap", "dask", "distributed", "pyarrow", "tqdm", "foxglove"}


def imports_of(pkg: str) -> set:
    """Top-level names imported by the modules of src/<pkg>/<pkg>."""
    names = set()
    for path in (SRC / pkg / pkg).rglob("*.py"):
        for node in ast.walk(ast.parse(path.read_text(), str(path))):
            if isinstance(node, ast.Import):
                names |= {a.name.split(".")[0] for a in node.names}
            elif isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
                names.add(node.module.split(".")[0])
    return names - set(sys.stdlib_module_names) - {"__future__"}


def exec_depends(pkg: str) -> set:
    return {e.text for e in ET.parse(SRC / pkg / "package.xml").getroot().iter("exec_depend")}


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


def test_every_package_is_built_by_the_bootstrap():
    sys.path.insert(0, str(SRC.parent / "scripts"))
    try:
        import _bootstrap
    finally:
        sys.path.pop(0)
    assert set(_bootstrap.PACKAGES) == set(ORDER) == {p.parent.name for p in SRC.glob("*/package.xml")}
