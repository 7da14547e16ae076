"""`ros2 run hfv_plant plant` in the wheel environment, which has no ros2 CLI: the executable
that `ros2 run` would start, found as ros2run finds it (the package's prefix in the ament
index, then lib/<package>/<executable>), starts in the colcon workspace and stops on a bad
parameter with one clear line (a node started, no peers needed)."""
import os
import subprocess

from ros.support import require_ros


def ros2_run_path(package: str, executable: str) -> str:
    from ament_index_python.packages import get_package_prefix

    return os.path.join(get_package_prefix(package), "lib", package, executable)


def test_ros2_run_hfv_plant_plant_starts_the_plant_node():
    require_ros()
    path = ros2_run_path("hfv_plant", "plant")
    run = subprocess.run([path, "--ros-args", "-p", "duration:=-1.0"], capture_output=True, text=True, timeout=60)
    assert run.returncode == 2, run.stderr
    assert run.stderr.strip().splitlines()[-1] == \
        "cannot start: plant: rate and duration must be positive, got 100.0 Hz, -1.0 s"
