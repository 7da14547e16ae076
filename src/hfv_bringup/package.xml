<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>hfv_bringup</name>
  <version>0.1.0</version>
  <description>Runs the hfv graph (five processes or composed), swaps a running controller's law, replays bags.</description>
  <maintainer email="maintainers@hfv-ros.org">hfv-ros maintainers</maintainer>
  <license>Apache-2.0</license>

  <!-- What its modules import or start: graph.py starts the nodes of hfv_plant,
       hfv_control and hfv_tools; composed.py builds them in one process; swap.py calls the
       parameter services; replay.py publishes bags and reruns hfv_control's laws. -->
  <exec_depend>rclpy</exec_depend>
  <exec_depend>rcl_interfaces</exec_depend>
  <exec_depend>rosgraph_msgs</exec_depend>
  <exec_depend>hfv_msgs</exec_depend>
  <exec_depend>hfv_runtime</exec_depend>
  <exec_depend>hfv_tools</exec_depend>
  <exec_depend>hfv_plant</exec_depend>
  <exec_depend>hfv_control</exec_depend>
  <exec_depend>hfv_sim</exec_depend>
  <exec_depend>python3-yaml</exec_depend>

  <test_depend>python3-pytest</test_depend>

  <export>
    <build_type>ament_python</build_type>
  </export>
</package>
