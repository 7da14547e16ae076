from setuptools import find_packages, setup

package_name = "hfv_sim"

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
    description="The offline engines, the closed loop without ROS: simulator, batched engine, scoring, stability, tuning.",
    license="Apache-2.0",
)
