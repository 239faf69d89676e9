<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>marine_bags</name>
  <version>0.1.0</version>
  <description>Crash-safe MCAP recorder, bag reader and recovery</description>
  <maintainer email="maintainers@example.org">marine-robust-control maintainers</maintainer>
  <license>Apache-2.0</license>
  <exec_depend>builtin_interfaces</exec_depend>
  <exec_depend>diagnostic_msgs</exec_depend>
  <exec_depend>marine_msgs_py</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-yaml</exec_depend>
  <exec_depend>rclpy</exec_depend>
  <exec_depend>std_msgs</exec_depend>
  <!-- from pip (pyproject.toml), no rosdep key verified: lz4, mcap, rosbags, zstandard -->
  <export>
    <build_type>ament_python</build_type>
  </export>
</package>
