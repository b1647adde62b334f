<?xml version="1.0"?>
<package format="3">
  <name>rugbot_perception</name>
  <version>0.1.0</version>
  <description>Sensor analysis of the Rugbot: laser severities and the Situation (paper Sec. III-D),
    and in later work point clouds, the OctoMap and 2D mapping.</description>
  <maintainer email="maintainers@rugbot.example.org">Rugbot maintainers</maintainer>
  <license>BSD-3-Clause</license>
  <url type="repository">https://example.org/rugbot</url>

  <buildtool_depend>catkin</buildtool_depend>
  <depend>roscpp</depend>
  <depend>nodelet</depend>
  <depend>rugbot_common</depend>
  <depend>rugbot_msgs</depend>
  <depend>sensor_msgs</depend>
  <depend>std_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>tf2</depend>
  <depend>tf2_ros</depend>
  <depend>std_srvs</depend>
  <depend>visualization_msgs</depend>
  <depend>tf2_eigen</depend>
  <depend>pcl_conversions</depend>
  <build_depend>pluginlib</build_depend>
  <exec_depend>pluginlib</exec_depend>
  <test_depend>rostest</test_depend>
  <test_depend>rugbot_driver</test_depend>
  <test_depend>robot_state_publisher</test_depend>

  <export>
    <nodelet plugin="${prefix}/nodelet_plugins.xml"/>
  </export>
</package>
