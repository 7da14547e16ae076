from setuptools import find_packages, setup

package_name = "hfv_control"

setup(
    name=package_name,
    version="0.1.0",
    packages=find_packages(exclude=["test"]),
    package_data={package_name: ["laws/tuned_gains.yaml"]},
    data_files=[
        ("share/ament_index/resource_index/packages", ["resource/" + package_name]),
        ("share/" + package_name, ["package.xml"]),
    ],
    install_requires=["setuptools"],
    zip_safe=False,
    maintainer="hfv-ros maintainers",
    maintainer_email="maintainers@hfv-ros.org",
    description="Control laws (HB, TBC, plug-ins), reference generator, the controller and reference nodes.",
    license="Apache-2.0",
    entry_points={
        "console_scripts": [
            "velocity_controller = hfv_control.velocity_controller_node:main",
            "altitude_controller = hfv_control.altitude_controller_node:main",
            "reference = hfv_control.reference_node:main",
            "laws = hfv_control.laws.catalog:main",
        ],
    },
)
