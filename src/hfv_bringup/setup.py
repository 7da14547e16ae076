from setuptools import find_packages, setup

package_name = "hfv_bringup"

setup(
    name=package_name,
    version="0.1.0",
    packages=find_packages(exclude=["test"]),
    data_files=[
        ("share/ament_index/resource_index/packages", ["resource/" + package_name]),
        ("share/" + package_name, ["package.xml"]),
    ],
    install_requires=["setuptools"],
    zip_safe=False,
    maintainer="hfv-ros maintainers",
    maintainer_email="maintainers@hfv-ros.org",
    description="Runs the hfv graph (five processes or composed), swaps a running controller's law, replays bags.",
    license="Apache-2.0",
    entry_points={
        "console_scripts": [
            "run_graph = hfv_bringup.graph:main",
            "swap_controller = hfv_bringup.swap:main",
            "replay = hfv_bringup.replay:main",
            "echo = hfv_bringup.echo:main",
        ],
    },
)
