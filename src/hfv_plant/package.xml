<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>hfv_plant</name>
  <version>0.1.0</version>
  <description>Parker et al. (2007) flexible hypersonic vehicle model: equations of motion, uncertainty, trim, linearization, the plant side of the closed loop (hfv_plant.loop), the plant's part of a scenario file (hfv_plant.scenario) and the plant node (ros2 run hfv_plant plant). Its pure cores import no ROS; the pole-zero figure and trim.py are hfv_tools'.</description>
  <maintainer email="maintainers@hfv-ros.org">hfv-ros maintainers</maintainer>
  <license>Apache-2.0</license>

  <!-- The node side: no bag, plotting or analysis library (tests/test_packages.py). rclpy and
       the messages only for the plant node (plant_node.py). -->
  <exec_depend>rclpy</exec_depend>
  <exec_depend>rosgraph_msgs</exec_depend>
  <exec_depend>hfv_msgs</exec_depend>
  <exec_depend>hfv_runtime</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-scipy</exec_depend>
  <exec_depend>python3-yaml</exec_depend>

  <test_depend>python3-pytest</test_depend>

  <export>
    <build_type>ament_python</build_type>
  </export>
</package>
