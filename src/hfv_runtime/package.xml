<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>hfv_runtime</name>
  <version>0.1.0</version>
  <description>The graph's contract (hfv_runtime.contract: topics, message fields, QoS, the supervisor's lines, exit statuses; pure Python) and what every hfv node process shares (hfv_runtime.node_runtime: rclpy QoS profiles, readiness, the spin loop).</description>
  <maintainer email="maintainers@hfv-ros.org">hfv-ros maintainers</maintainer>
  <license>Apache-2.0</license>

  <!-- The bottom of the node side: no bag, plotting or analysis library. -->
  <exec_depend>rclpy</exec_depend>

  <test_depend>python3-pytest</test_depend>

  <export>
    <build_type>ament_python</build_type>
  </export>
</package>
