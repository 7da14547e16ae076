from setuptools import find_packages, setup

package_name = "hfv_plant"

setup(
    name=package_name,
    version="0.1.0",
    packages=find_packages(exclude=["test"]),
    package_data={package_name: ["model_data.json", "scenarios/*.yaml"]},
    data_files=[
        ("share/ament_index/resource_index/packages", ["resource/" + package_name]),
        ("share/" + package_name, ["package.xml"]),
    ],
    install_requires=["setuptools"],
    zip_safe=False,
    maintainer="hfv-ros maintainers",
    maintainer_email="maintainers@hfv-ros.org",
    description="Parker et al. (2007) flexible hypersonic vehicle model: equations of motion, uncertainty, trim, linearization, the plant part of a scenario, the plant node.",
    license="Apache-2.0",
    entry_points={
        "console_scripts": [
            "plant = hfv_plant.plant_node:main",
        ],
    },
)
