<?xml version="1.0"?>
<package format="3">
  <name>rugbot_driver</name>
  <version>0.1.0</version>
  <description>Drivers of the Rugbot base: track kinematics and limits, a kinematic stand-in base, and
    the Bullet simulator of the robot in SDF worlds (and, in later work, the CubeSystem serial driver).</description>
  <maintainer email="maintainers@rugbot.example.org">Rugbot maintainers</maintainer>
  <license>BSD-3-Clause</license>
  <url type="repository">https://example.org/rugbot</url>

  <buildtool_depend>catkin</buildtool_depend>
  <depend>roscpp</depend>
  <depend>nodelet</depend>
  <depend>rugbot_common</depend>
  <depend>rugbot_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>sensor_msgs</depend>
  <depend>rosgraph_msgs</depend>
  <depend>tf2</depend>
  <depend>tf2_ros</depend>
  <depend>visualization_msgs</depend>
  <depend>diagnostic_msgs</depend>
  <build_depend>pluginlib</build_depend>
  <exec_depend>pluginlib</exec_depend>
  <test_depend>rostest</test_depend>
  <test_depend>rosunit</test_depend>

  <export>
    <nodelet plugin="${prefix}/nodelet_plugins.xml"/>
  </export>
</package>
