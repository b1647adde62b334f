<?xml version="1.0"?>
<package format="3">
  <name>rugbot_victims</name>
  <version>0.1.0</version>
  <description>Victim finding of the Rugbot: the victim tracker, and in later work the motion,
    thermal and CO2 detectors (paper Sec. III-B, III-D.4).</description>
  <maintainer email="maintainers@rugbot.example.org">Rugbot maintainers</maintainer>
  <license>BSD-3-Clause</license>
  <url type="repository">https://example.org/rugbot</url>

  <buildtool_depend>catkin</buildtool_depend>
  <depend>roscpp</depend>
  <depend>nodelet</depend>
  <depend>rugbot_common</depend>
  <depend>rugbot_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>visualization_msgs</depend>
  <depend>tf2_ros</depend>
  <depend>tf2_geometry_msgs</depend>
  <depend>tf2_eigen</depend>
  <depend>sensor_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>std_msgs</depend>
  <depend>cv_bridge</depend>
  <build_depend>pluginlib</build_depend>
  <exec_depend>pluginlib</exec_depend>
  <test_depend>rostest</test_depend>
  <test_depend>rugbot_driver</test_depend>
  <test_depend>robot_state_publisher</test_depend>

  <export>
    <nodelet plugin="${prefix}/nodelet_plugins.xml"/>
  </export>
</package>
