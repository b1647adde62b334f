<launch>
  <!-- The situation nodelet on the Bullet simulator (lasers, gyro, odometry; no cameras) in a test
       world, in simulated time at real time, for the scenarios of situation_sim_*.test. -->
  <arg name="world" doc="the test world (required)"/>
  <arg name="start_x" default="0.0" doc="the robot's start x [m]"/>
  <arg name="start_y" default="0.0" doc="the robot's start y [m]"/>
  <arg name="start_yaw" default="0.0" doc="the robot's start heading [rad]"/>
  <param name="/use_sim_time" value="true"/>
  <rosparam command="load" file="$(dirname)/../../../config/rugbot.yaml"/>
  <include file="$(dirname)/../../../launch/robot_model.launch"/>
  <node pkg="nodelet" type="nodelet" name="base_manager" args="manager" output="screen"/>
  <node pkg="nodelet" type="nodelet" name="sim" args="load rugbot_driver/simulator base_manager" output="screen">
    <rosparam command="load" file="$(dirname)/../../../config/simulator.yaml"/>
    <param name="world" value="$(dirname)/../../../worlds/test/$(arg world)"/>
    <param name="real_time_factor" value="1.0"/>
    <param name="cameras" value="false"/>
    <param name="seed" value="7"/>
    <param name="start_x" value="$(arg start_x)"/>
    <param name="start_y" value="$(arg start_y)"/>
    <param name="start_yaw" value="$(arg start_yaw)"/>
  </node>
  <node pkg="nodelet" type="nodelet" name="manager" args="manager" output="screen"/>
  <!-- As launch/processing.launch: the Situation reads the front scan without its ground returns. -->
  <node pkg="nodelet" type="nodelet" name="ground_filter" args="load rugbot_perception/ground_filter manager" output="screen">
    <remap from="scan" to="scan_front"/>
    <remap from="scan_level" to="scan_front_level"/>
  </node>
  <node pkg="nodelet" type="nodelet" name="situation" args="load rugbot_perception/situation manager" output="screen">
    <remap from="scan_front" to="scan_front_level"/>
    <!-- A file of the test's own, so the test neither reads nor overwrites a user's calibration. -->
    <param name="inclined_laser/calibration_file" value="$(optenv ROS_LOG_DIR /tmp)/situation_sim_test/calibration.txt"/>
  </node>
</launch>
