<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>hfv_control</name>
  <version>0.1.0</version>
  <description>The control laws (FWNN direct nonaffine hybrid HB, back-stepping TBC, the oracle bound, plug-ins), the reference generator, the channel side of the closed loop (hfv_control.channel), and the controller and reference nodes of the graph (the plant node is hfv_plant's; the offline engines are hfv_sim's).</description>
  <maintainer email="maintainers@hfv-ros.org">hfv-ros maintainers</maintainer>
  <license>Apache-2.0</license>

  <!-- The node side: no bag, plotting or analysis library, here or in what it depends on
       (tests/test_packages.py); its bags are written by hfv_tools (sim_bag, recorder). -->
  <exec_depend>rclpy</exec_depend>
  <exec_depend>rcl_interfaces</exec_depend>
  <exec_depend>hfv_msgs</exec_depend>
  <exec_depend>hfv_runtime</exec_depend>
  <exec_depend>hfv_plant</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-yaml</exec_depend>

  <test_depend>python3-pytest</test_depend>

  <export>
    <build_type>ament_python</build_type>
  </export>
</package>
