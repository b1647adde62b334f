<?xml version="1.0"?>
<package format="3">
  <name>rugbot_mission</name>
  <version>0.1.0</version>
  <description>Timed autonomous missions of the Rugbot: the headless operator that starts and
    supervises the autonomy, the mission folder (maps, victims, screenshots, bag) and the scorecard
    against the simulator's ground truth.</description>
  <maintainer email="maintainers@rugbot.example.org">Rugbot maintainers</maintainer>
  <license>BSD-3-Clause</license>
  <url type="repository">https://example.org/rugbot</url>

  <buildtool_depend>catkin</buildtool_depend>
  <exec_depend>rospy</exec_depend>
  <exec_depend>rosbag</exec_depend>
  <exec_depend>tf2_ros</exec_depend>
  <exec_depend>tf2_msgs</exec_depend>
  <exec_depend>nav_msgs</exec_depend>
  <exec_depend>std_srvs</exec_depend>
  <exec_depend>rugbot_msgs</exec_depend>
  <exec_depend>rugbot_operator</exec_depend>
  <test_depend>rostest</test_depend>
</package>
