"""Law plug-in distributions laid out as an installer leaves them on sys.path (a module and
its ``.dist-info`` with METADATA and entry_points.txt): the real importlib.metadata machinery
finds them, without a network or a venv of their own."""
from __future__ import annotations

import os
import tomllib
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
EXAMPLE = ROOT / "examples" / "hfv_example_laws"


def dist_info(folder: Path, dist: str, version: str, entry_points: dict) -> Path:
    """``folder``/<dist>-<version>.dist-info declaring ``entry_points`` (name -> value) of group hfv.laws."""
    info = folder / f"{dist.replace('-', '_')}-{version}.dist-info"
    info.mkdir(parents=True)
    (info / "METADATA").write_text(f"Metadata-Version: 2.1\nName: {dist}\nVersion: {version}\n")
    (info / "entry_points.txt").write_text("[hfv.laws]\n" + "".join(f"{k} = {v}\n" for k, v in entry_points.items()))
    return folder


def make_distribution(folder: Path, module: str, source: str, value: str, dist: str = "demo-laws") -> Path:
    """``module`` (its ``source``) and the dist-info of ``dist`` 0.3 with the entry point ``entry = value``."""
    folder.mkdir(parents=True, exist_ok=True)
    (folder / f"{module}.py").write_text(source)
    return dist_info(folder, dist, "0.3", {"entry": value})


def example_pythonpath(folder: Path) -> str:
    """PYTHONPATH under which examples/hfv_example_laws is installed as its pyproject.toml says
    (its entry points, name and version; the sources editable, in place)."""
    project = tomllib.loads((EXAMPLE / "pyproject.toml").read_text())["project"]
    dist_info(folder, project["name"], project["version"], project["entry-points"]["hfv.laws"])
    return os.pathsep.join([str(folder), str(EXAMPLE / "src")])
