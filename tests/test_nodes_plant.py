"""The plant node alone, against stand-in controllers: a NaN command is reported and held;
which steps carry a /clock tick at a given clock rate."""
import json
import os
import subprocess
import sys
from pathlib import Path

from ros.support import require_ros, ros_env, start, stop

SRC = Path(__file__).resolve().parents[1] / "src"


def test_nan_command_is_a_fault_event_and_is_not_integrated():
    require_ros()
    from hfv_plant.trim import trim

    tr = trim(7846.4, 85000.0)
    env = ros_env()
    env["PYTHONPATH"] = os.pathsep.join([str(SRC / p) for p in ("hfv_control", "hfv_sim", "hfv_plant", "hfv_tools")] + [env.get("PYTHONPATH", "")])
    fake = start("fake_controllers.py", repr(tr.Phi), repr(tr.delta_e), "30", env=env)
    plant = subprocess.Popen([sys.executable, "-m", "hfv_plant.plant_node", "--ros-args", "-p", "duration:=1.0",
                              "-p", "expect_recorder:=false", "-p", "state_subscribers:=1"],
                             env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                             start_new_session=True)
    try:
        out, err = plant.communicate(timeout=60)
    finally:
        stop(plant)
        events_out, _ = stop(fake)
    assert plant.returncode == 0, err
    done = [json.loads(line.split(" ", 2)[2]) for line in out.splitlines() if line.startswith("HFV_DONE plant")]
    assert done and done[0]["faults"] == 1 and done[0]["steps"] == 100
    assert "fault at step 30: non-finite velocity command nan" in err
    events = [json.loads(line) for line in events_out.splitlines() if line.startswith("{")]
    faults = [e for e in events if e["kind"] == "fault"]
    assert len(faults) == 1 and faults[0]["step"] == 30 and faults[0]["channel"] == "velocity"
    assert f"holding the last good command {tr.Phi!r}" in faults[0]["detail"]


def test_clock_ticks_at_the_clock_rate():
    require_ros()
    from hfv_plant.plant_node import clock_due

    def due(per_step, n=100):
        return [k for k in range(n + 1) if clock_due(k, per_step)]

    assert due(1.0) == list(range(101))                 # clock_rate 0 or = rate: every step
    assert due(20 / 100) == list(range(0, 101, 5))      # 20 Hz at 100 Hz: every 50 ms
    ticks = due(30 / 100)                               # 30 Hz: not a divisor of the rate
    assert len(ticks) == 31 and ticks[:5] == [0, 4, 7, 10, 14]
    assert all(k / 100 >= i / 30 - 1e-12 and (k - 1) / 100 < i / 30 for i, k in enumerate(ticks) if i)


def _plant_node(*params: str, timeout: float = 60) -> subprocess.CompletedProcess:
    env = ros_env()
    env["PYTHONPATH"] = os.pathsep.join([str(SRC / p) for p in ("hfv_control", "hfv_sim", "hfv_plant", "hfv_tools")] + [env.get("PYTHONPATH", "")])
    args = [sys.executable, "-m", "hfv_plant.plant_node", "--ros-args"]
    for p in params:
        args += ["-p", p]
    return subprocess.run(args, env=env, capture_output=True, text=True, timeout=timeout)


def test_bad_model_data_file_or_coefficient_name_stops_the_node_with_one_line(tmp_path):
    require_ros()
    bad = tmp_path / "model.json"
    bad.write_text('{"rigid": {}}')
    for param, expected in ((f"model_data:={bad}", "missing or non-numeric value for 'm'"),
                            ("uncertainty_coefficients:=CL_alpha,C_bogus", "C_bogus")):
        res = _plant_node(param, "autostart:=false")
        assert res.returncode == 2, res.stderr
        lines = [line for line in res.stderr.splitlines() if line.strip()]
        assert len(lines) == 1 and expected in lines[0], res.stderr
