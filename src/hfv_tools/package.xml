<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>hfv_tools</name>
  <version>0.1.0</version>
  <description>Bags and analysis of hfv-ros runs: bag format, recorder node, recovery, the offline simulator's bags and command line, bag scoring, plots, the pole-zero figure, the Foxglove bridge.</description>
  <maintainer email="maintainers@hfv-ros.org">hfv-ros maintainers</maintainer>
  <license>Apache-2.0</license>

  <!-- Also imported, but with no rosdep key (installed by pip, pinned in requirements/):
       rosbags (bag_io: writing and reading bags), mcap (recover: reading cut MCAP files) and
       foxglove (the foxglove-sdk package: foxglove_bridge_node's WebSocket server).
       The analysis side: it imports hfv_plant, hfv_control (the pure cores) and hfv_sim (the
       simulator); the node side (hfv_runtime, hfv_plant, hfv_control) never imports it. -->
  <exec_depend>rclpy</exec_depend>
  <exec_depend>rcl_interfaces</exec_depend>
  <exec_depend>ament_index_python</exec_depend>
  <exec_depend>hfv_msgs</exec_depend>
  <exec_depend>hfv_runtime</exec_depend>
  <exec_depend>hfv_plant</exec_depend>
  <exec_depend>hfv_control</exec_depend>
  <exec_depend>hfv_sim</exec_depend>
  <exec_depend>rosgraph_msgs</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-matplotlib</exec_depend>
  <exec_depend>python3-yaml</exec_depend>

  <test_depend>python3-pytest</test_depend>

  <export>
    <build_type>ament_python</build_type>
  </export>
</package>
