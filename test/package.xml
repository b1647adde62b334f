<?xml version="1.0"?>
<package format="3">
  <!-- The checkout's full-stack scenarios (rostest test/<name>.test). Not a catkin build package:
       rugbot_operator's environment hook puts this folder on ROS_PACKAGE_PATH. -->
  <name>rugbot_scenarios</name>
  <version>0.1.0</version>
  <description>Full-stack rostest scenarios of the Rugbot stack.</description>
  <maintainer email="maintainers@rugbot.example.org">Rugbot maintainers</maintainer>
  <license>BSD-3-Clause</license>
  <exec_depend>rugbot_operator</exec_depend>
  <exec_depend>rugbot_driver</exec_depend>
</package>
