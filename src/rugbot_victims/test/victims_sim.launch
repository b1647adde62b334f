<launch>
  <!-- The detectors and the tracker on the Bullet simulator in the yellow arena, the robot standing
       at a start pose of the scenario's choosing, every camera on, sim time at real time (world:=, default the yellow arena). -->
  <arg name="start_x" doc="the robot's start x [m] (required)"/>
  <arg name="start_y" doc="the robot's start y [m] (required)"/>
  <arg name="start_yaw" doc="the robot's start heading [rad] (required)"/>
  <arg name="world" default="$(dirname)/../../../worlds/yellow_arena.world" doc="the arena"/>
  <param name="/use_sim_time" value="true"/>
  <rosparam command="load" file="$(dirname)/../../../config/rugbot.yaml"/>
  <!-- No SLAM here: the tracker keeps victims in odom. -->
  <param name="/victim_tracker/map_frame" value="odom"/>
  <include file="$(dirname)/../../../launch/robot_model.launch"/>
  <node pkg="nodelet" type="nodelet" name="base_manager" args="manager" output="screen"/>
  <node pkg="nodelet" type="nodelet" name="sim" args="load rugbot_driver/simulator base_manager" output="screen">
    <rosparam command="load" file="$(dirname)/../../../config/simulator.yaml"/>
    <param name="world" value="$(arg world)"/>
    <param name="real_time_factor" value="1.0"/>
    <param name="seed" value="3"/>
    <param name="start_x" value="$(arg start_x)"/>
    <param name="start_y" value="$(arg start_y)"/>
    <param name="start_yaw" value="$(arg start_yaw)"/>
  </node>
  <node pkg="nodelet" type="nodelet" name="manager" args="manager" output="screen"/>
  <node pkg="nodelet" type="nodelet" name="motion_detector" args="load rugbot_victims/motion_detector manager" output="screen"/>
  <node pkg="nodelet" type="nodelet" name="thermal_detector" args="load rugbot_victims/thermal_detector manager" output="screen"/>
  <node pkg="nodelet" type="nodelet" name="co2_monitor" args="load rugbot_victims/co2_monitor manager" output="screen"/>
  <node pkg="nodelet" type="nodelet" name="victim_tracker" args="load rugbot_victims/victim_tracker manager" output="screen">
    <param name="report_directory" value="$(optenv ROS_LOG_DIR /tmp)/victims_sim_test_$(arg start_x)_$(arg start_y)"/>
  </node>
</launch>
