<launch>
  <!-- The Bullet simulator in the orange arena with the depth filters and the OctoMap, sim time. -->
  <arg name="start_x" doc="the robot's start x [m] (required)"/>
  <arg name="start_y" doc="the robot's start y [m] (required)"/>
  <param name="/use_sim_time" value="true"/>
  <rosparam command="load" file="$(dirname)/../../../config/rugbot.yaml"/>
  <include file="$(dirname)/../../../launch/robot_model.launch"/>
  <node pkg="nodelet" type="nodelet" name="base_manager" args="manager" output="screen"/>
  <node pkg="nodelet" type="nodelet" name="sim" args="load rugbot_driver/simulator base_manager" output="screen">
    <rosparam command="load" file="$(dirname)/../../../config/simulator.yaml"/>
    <param name="world" value="$(dirname)/../../../worlds/orange_arena.world"/>
    <param name="real_time_factor" value="1.0"/>
    <param name="seed" value="5"/>
    <param name="start_x" value="$(arg start_x)"/>
    <param name="start_y" value="$(arg start_y)"/>
    <param name="start_yaw" value="0.0"/>
  </node>
  <node pkg="nodelet" type="nodelet" name="manager" args="manager" output="screen"/>
  <node pkg="nodelet" type="nodelet" name="swissranger_filter" args="load rugbot_perception/cloud_filter manager" output="screen">
    <remap from="points" to="swissranger/points"/>
    <remap from="points_filtered" to="swissranger/points_filtered"/>
  </node>
  <node pkg="nodelet" type="nodelet" name="stereo_filter" args="load rugbot_perception/cloud_filter manager" output="screen">
    <remap from="points" to="stereo/points"/>
    <remap from="points_filtered" to="stereo/points_filtered"/>
  </node>
  <node pkg="nodelet" type="nodelet" name="octomap" args="load rugbot_perception/octomap manager" output="screen"/>
</launch>
