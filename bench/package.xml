<?xml version="1.0"?>
<package format="3">
  <name>rugbot_bench</name>
  <version>0.1.0</version>
  <description>Benchmarks of the Rugbot stack: each runs a component and a baseline on the same input
    in one run and prints the ratio. Not tests: `make bench` runs them.</description>
  <maintainer email="maintainers@rugbot.example.org">Rugbot maintainers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>rugbot_driver</depend>
  <depend>rugbot_perception</depend>
  <depend>rugbot_victims</depend>
  <depend>rugbot_autonomy</depend>
  <depend>nav_msgs</depend>
  <depend>std_srvs</depend>
  <depend>roscpp</depend>
  <depend>nodelet</depend>
  <depend>sensor_msgs</depend>
  <depend>rugbot_msgs</depend>
  <depend>tf2_ros</depend>
  <depend>rugbot_mapping</depend>
  <depend>rosbag</depend>
</package>
