#!/usr/bin/env python3
"""pip of the project's environment (ros2_ws/venv, or venv-system beside a sourced Jazzy).

    python scripts/pip.py install -e examples/hfv_example_laws    # a law plug-in, editable
    python scripts/pip.py uninstall hfv-example-laws

The set-up keeps what is installed here: it recreates the venv only when
requirements/jazzy-venv.lock (or requirements/common.txt) changes, or after rm -rf ros2_ws;
then install your plug-ins again.
"""
import os
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
import _bootstrap  # noqa: E402

_bootstrap.ensure()

if __name__ == "__main__":
    os.execv(sys.executable, [sys.executable, "-m", "pip", "--disable-pip-version-check", *sys.argv[1:]])
