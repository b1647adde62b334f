<?xml version="1.0"?>
<package format="3">
  <name>rugbot_msgs</name>
  <version>0.1.0</version>
  <description>Messages and services shared by the Rugbot autonomy stack (SI units, REP 103).</description>
  <maintainer email="maintainers@rugbot.example.org">Rugbot maintainers</maintainer>
  <license>BSD-3-Clause</license>
  <url type="repository">https://example.org/rugbot</url>

  <buildtool_depend>catkin</buildtool_depend>
  <build_depend>message_generation</build_depend>
  <exec_depend>message_runtime</exec_depend>
  <depend>std_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>sensor_msgs</depend>
</package>
