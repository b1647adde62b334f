<?xml version="1.0"?>
<package format="3">
  <name>rugbot_autonomy</name>
  <version>0.1.0</version>
  <description>Behaviour-based autonomy of the Rugbot (paper Sec. III-C, III-E): the Behaviour base
    class, pluginlib behaviours, the Algorithm III.3 selector and the autonomy nodelet.</description>
  <maintainer email="maintainers@rugbot.example.org">Rugbot maintainers</maintainer>
  <license>BSD-3-Clause</license>
  <url type="repository">https://example.org/rugbot</url>

  <buildtool_depend>catkin</buildtool_depend>
  <depend>roscpp</depend>
  <depend>nodelet</depend>
  <depend>rugbot_common</depend>
  <depend>rugbot_msgs</depend>
  <depend>rugbot_perception</depend>
  <depend>sensor_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>std_srvs</depend>
  <depend>nav_msgs</depend>
  <depend>tf2</depend>
  <depend>tf2_ros</depend>
  <depend>tf2_eigen</depend>
  <depend>pcl_conversions</depend>
  <build_depend>pluginlib</build_depend>
  <exec_depend>pluginlib</exec_depend>
  <test_depend>rostest</test_depend>
  <test_depend>rospy</test_depend>
  <test_depend>rugbot_driver</test_depend>
  <test_depend>rugbot_mapping</test_depend>
  <test_depend>rugbot_victims</test_depend>
  <test_depend>rugbot_mission</test_depend>  <!-- rugbot_mission.waiting, world_geometry -->

  <export>
    <nodelet plugin="${prefix}/nodelet_plugins.xml"/>
    <rugbot_autonomy plugin="${prefix}/behaviour_plugins.xml"/>
  </export>
</package>
