from setuptools import find_packages, setup

package_name = "hfv_runtime"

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
    description="The graph's contract (topics, fields, QoS, supervisor lines; pure) and the runtime every hfv node shares (rclpy).",
    license="Apache-2.0",
)
