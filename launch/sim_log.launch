<launch>
  <!-- A SLAM log recorded in the simulator (scripts/sim-logs runs it): the Bullet simulator on a
       world of worlds/slam/, the robot driven along its route of worlds/slam/routes.yaml on ground
       truth, the front laser, odometry and the laser's mount written to a bag with the ground
       truth as the benchmark's relations. No autonomy and no SLAM run. -->
  <arg name="world" doc="the world's name in worlds/slam/ (corridor_loop, big_hall, symmetric_building)"/>
  <arg name="bag" doc="the bag to write"/>
  <arg name="relations" doc="the relation file to write"/>
  <arg name="real_time_factor" default="4.0" doc="sim speed"/>
  <arg name="seed" default="1" doc="the simulator's noise seed"/>
  <arg name="speed" default="0.4" doc="driving speed on the straights [m/s]"/>
  <arg name="routes" default="$(dirname)/../worlds/slam/routes.yaml" doc="the routes file (one route per world's name)"/>
  <arg name="required" default="true" doc="the launch ends when the recording does (false: a test's checker ends it)"/>
  <param name="/use_sim_time" value="true"/>
  <rosparam command="load" file="$(dirname)/../config/rugbot.yaml"/>
  <include file="$(dirname)/robot_model.launch"/>
  <node pkg="nodelet" type="nodelet" name="base_manager" args="manager" output="screen"/>
  <node pkg="nodelet" type="nodelet" name="sim" args="load rugbot_driver/simulator base_manager" output="screen">
    <rosparam command="load" file="$(dirname)/../config/simulator.yaml"/>
    <param name="world" value="$(dirname)/../worlds/slam/$(arg world).world"/>
    <param name="real_time_factor" value="$(arg real_time_factor)"/>
    <param name="cameras" value="false"/>
    <param name="seed" value="$(arg seed)"/>
  </node>
  <node pkg="rugbot_mission" type="sim_log_recorder" name="sim_log_recorder" output="screen" required="$(arg required)">
    <param name="routes" value="$(arg routes)"/>
    <param name="route" value="$(arg world)"/>
    <param name="bag" value="$(arg bag)"/>
    <param name="relations" value="$(arg relations)"/>
    <param name="speed" value="$(arg speed)"/>
  </node>
</launch>
