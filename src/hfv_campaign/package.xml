<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>hfv_campaign</name>
  <version>0.1.0</version>
  <description>Campaigns: Monte Carlo robustness and stability-region studies of the offline closed loop, on local cores or a Dask cluster, results in Parquet.</description>
  <maintainer email="maintainers@hfv-ros.org">hfv-ros maintainers</maintainer>
  <license>Apache-2.0</license>

  <exec_depend>hfv_plant</exec_depend>
  <exec_depend>hfv_control</exec_depend>
  <exec_depend>hfv_sim</exec_depend>
  <exec_depend>hfv_tools</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-yaml</exec_depend>
  <exec_depend>python3-scipy</exec_depend>
  <exec_depend>python3-matplotlib</exec_depend>
  <!-- from pip (requirements/jazzy-venv.lock), no rosdep key used: dask, distributed, pyarrow, tqdm -->

  <test_depend>python3-pytest</test_depend>

  <export>
    <build_type>ament_python</build_type>
  </export>
</package>
