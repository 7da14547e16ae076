<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>hfv_sim</name>
  <version>0.1.0</version>
  <description>The offline engines, the closed loop without ROS: the scalar simulator, the batched engine and its compiled kernels, the equality rule between engines, scoring, closed-loop stability analysis, the tuning protocol, the authority screen and the derivative study.</description>
  <maintainer email="maintainers@hfv-ros.org">hfv-ros maintainers</maintainer>
  <license>Apache-2.0</license>

  <!-- Not the node side: no node runs from it (tests/test_packages.py). It flies hfv_control's
       laws on hfv_plant's vehicle; hfv_tools and hfv_campaign build on it. No bag or plotting
       library here (the bags of simulated runs are hfv_tools'). -->
  <exec_depend>hfv_plant</exec_depend>
  <exec_depend>hfv_control</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-numba</exec_depend>

  <test_depend>python3-pytest</test_depend>

  <export>
    <build_type>ament_python</build_type>
  </export>
</package>
