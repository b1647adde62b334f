<?xml version="1.0"?>
<package format="3">
  <name>rugbot_mapping</name>
  <version>0.1.0</version>
  <description>2D mapping of the Rugbot: a log-odds occupancy grid, a scan-matching SLAM on the front
    laser, map and trajectory files, the relation metric of Kuemmerle et al. 2009, and an offline
    runner for bags.</description>
  <maintainer email="maintainers@rugbot.example.org">Rugbot maintainers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>roscpp</depend>
  <depend>rosbag</depend>
  <depend>sensor_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>tf2_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>nodelet</depend>
  <depend>rugbot_common</depend>
  <depend>rugbot_msgs</depend>
  <depend>tf2</depend>
  <depend>tf2_ros</depend>
  <depend>yaml-cpp</depend>
  <build_depend>pluginlib</build_depend>
  <exec_depend>pluginlib</exec_depend>
  <test_depend>rostest</test_depend>
  <test_depend>rospy</test_depend>
  <test_depend>rugbot_driver</test_depend>
  <test_depend>rugbot_mission</test_depend>
  <export>
    <nodelet plugin="${prefix}/nodelet_plugins.xml"/>
  </export>
</package>
