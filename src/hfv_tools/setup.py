from setuptools import find_packages, setup

package_name = "hfv_tools"

setup(
    name=package_name,
    version="0.1.0",
    packages=find_packages(exclude=["test"]),
    package_data={package_name: []},
    data_files=[
        ("share/ament_index/resource_index/packages", ["resource/" + package_name]),
        ("share/" + package_name, ["package.xml"]),
    ],
    install_requires=["setuptools"],
    zip_safe=False,
    maintainer="hfv-ros maintainers",
    maintainer_email="maintainers@hfv-ros.org",
    description="Bags and analysis of hfv-ros runs: recorder, recovery, simulator bags, scoring, plots, Foxglove bridge.",
    license="Apache-2.0",
    entry_points={
        "console_scripts": [
            "recorder = hfv_tools.recorder_node:main",
            "foxglove_bridge = hfv_tools.foxglove_bridge_node:main",
            "score_bag = hfv_tools.score:main",
            "plot_bag = hfv_tools.plot:main",
            "recover_bag = hfv_tools.recover:main",
        ],
    },
)
