"""The set-up stages: stamps decide what is redone, and a half-finished stage is never trusted."""
import importlib.util
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]


@pytest.fixture()
def boot(tmp_path, monkeypatch):
    """A private copy of scripts/_bootstrap.py pointed at a scratch repository."""
    spec = importlib.util.spec_from_file_location("_bootstrap_under_test", ROOT / "scripts" / "_bootstrap.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    repo = tmp_path / "repo"
    (repo / "requirements").mkdir(parents=True)
    (repo / "requirements" / "jazzy-venv.lock").write_text("ros-rclpy[fastrtps]==7.1.6\n")
    (repo / "requirements" / "common.txt").write_text("scipy==1.17.1\n")
    for pkg in mod.PACKAGES:
        (repo / "src" / pkg).mkdir(parents=True)
        (repo / "src" / pkg / "package.xml").write_text(f"<package><name>{pkg}</name></package>")
    monkeypatch.setattr(mod, "REPO", repo)
    monkeypatch.setattr(mod, "WS", repo / "ros2_ws")
    monkeypatch.setattr(mod, "SRC", repo / "src")
    monkeypatch.setattr(mod, "LOCK_FILE", repo / "requirements" / "jazzy-venv.lock")
    monkeypatch.setattr(mod, "COMMON_FILE", repo / "requirements" / "common.txt")
    calls = []

    def fake_run(cmd, log, env=None, cwd=None):
        calls.append([str(c) for c in cmd])
        if "venv" in calls[-1][:3]:
            Path(calls[-1][-1], "bin").mkdir(parents=True, exist_ok=True)

    monkeypatch.setattr(mod, "_run", fake_run)
    monkeypatch.setattr(mod, "_fix_cmake_exports", lambda venv: calls.append(["fix-cmake", str(venv)]))
    monkeypatch.setattr(mod, "_workspace_env", lambda venv, system, env: {"AMENT_PREFIX_PATH": "x"})
    (repo / "ros2_ws").mkdir()
    mod.calls = calls
    return mod


def test_complete_venv_is_reused_and_a_changed_lock_rebuilds_it(boot):
    venv = boot._ensure_venv(system=False)
    assert (venv / ".hfv-complete").is_file()
    assert any("venv" in c for c in boot.calls[0])
    assert ["fix-cmake", str(venv)] in boot.calls
    boot.calls.clear()
    assert boot._ensure_venv(system=False) == venv
    assert boot.calls == []
    boot.LOCK_FILE.write_text("ros-rclpy[fastrtps]==7.1.6\nnumpy==2.4.6\n")
    boot._ensure_venv(system=False)
    assert any("venv" in c for c in boot.calls[0])


def test_venv_killed_mid_install_is_recreated_not_trusted(boot):
    venv = boot.WS / "venv"
    (venv / "lib" / "half-installed").mkdir(parents=True)
    boot._ensure_venv(system=False)
    assert not (venv / "lib" / "half-installed").exists()
    assert (venv / ".hfv-complete").is_file()


def test_only_changed_packages_are_rebuilt(boot):
    venv = boot._ensure_venv(system=False)
    boot.calls.clear()
    boot._ensure_build(venv, system=False)
    selected = boot.calls[0][boot.calls[0].index("--packages-select") + 1:boot.calls[0].index("--event-handlers")]
    assert selected == list(boot.PACKAGES)
    boot.calls.clear()
    boot._ensure_build(venv, system=False)
    assert boot.calls == []
    (boot.SRC / "hfv_plant" / "new_module.py").write_text("x = 1\n")
    boot._ensure_build(venv, system=False)
    selected = boot.calls[0][boot.calls[0].index("--packages-select") + 1:boot.calls[0].index("--event-handlers")]
    assert selected == ["hfv_plant"]


def test_interrupted_build_leaves_no_stamp_and_is_redone(boot):
    venv = boot._ensure_venv(system=False)

    def dies(*args, **kwargs):
        raise KeyboardInterrupt

    boot._run, real = dies, boot._run
    with pytest.raises(KeyboardInterrupt):
        boot._ensure_build(venv, system=False)
    assert not (boot.WS / ".hfv-build.json").exists()
    boot._run = real
    boot.calls.clear()
    boot._ensure_build(venv, system=False)
    assert "--packages-select" in boot.calls[0]


def test_cmake_export_paths_of_the_build_machine_are_rewritten():
    venv = Path(sys.prefix)
    if not (venv / "share").is_dir() or not list(venv.glob("share/std_msgs/cmake/*.cmake")):
        pytest.skip("not running inside the wheel venv")
    text = "\n".join(p.read_text(errors="replace") for p in venv.glob("share/**/*.cmake"))
    assert "/opt/python/" not in text


def test_the_workspace_paths_come_first_and_the_users_stay(boot):
    assert boot.prepend_paths("/ws/a:/ws/b", "/mine:/ws/a") == "/ws/a:/ws/b:/mine"
    assert boot.prepend_paths("/ws/a", "") == "/ws/a"


MYLAWS = '''
from hfv_control.laws import register_law
from hfv_control.laws.tbc import TBCVelocity


@register_law
class MyPI(TBCVelocity):
    name = "mypi"
'''


def test_a_users_pythonpath_survives_the_re_execution(tmp_path):
    """The issue's report, as a user types it: the set-up re-executes the script and must keep PYTHONPATH."""
    import os
    import subprocess

    (tmp_path / "mylaws.py").write_text(MYLAWS)
    env = {k: v for k, v in os.environ.items() if k != "HFV_ENV_READY"}   # so ensure() re-executes
    env.update(PYTHONPATH=str(tmp_path), HFV_LAW_MODULES="mylaws")
    run = subprocess.run([sys.executable, str(ROOT / "scripts" / "simulate.py"), "--velocity-law", "mypi",
                          "--duration", "0.2", "--no-bag"], env=env, capture_output=True, text=True, timeout=120)
    assert run.returncode == 0, run.stderr
    assert "velocity=mypi" in run.stdout


def test_a_user_installed_plugin_survives_the_set_ups_next_runs(boot):
    """What python scripts/pip.py installs into the venv stays through later starts, rebuilds included."""
    venv = boot._ensure_venv(system=False)
    boot._ensure_build(venv, system=False)
    plugin = venv / "lib" / "python3" / "site-packages" / "hfv_example_laws-0.1.0.dist-info" / "entry_points.txt"
    plugin.parent.mkdir(parents=True)
    plugin.write_text("[hfv.laws]\npid = hfv_example_laws.pid\n")
    (boot.SRC / "hfv_control" / "edited.py").write_text("x = 1\n")
    assert boot._ensure_venv(system=False) == venv
    boot._ensure_build(venv, system=False)
    assert plugin.is_file()
