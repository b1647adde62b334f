<launch>
  <!-- Writes test/data/replay.bag (test/data/make_replay_bag): the simulated Rugbot standing at
       the opening of the yellow arena's victim 1 void, looking in; 6 sim seconds of what
       replay.launch needs for perception, mapping and victims. The SwissRanger at a quarter of its
       pixels and no webcam or stereo, so the committed bag stays small. -->
  <arg name="bag" doc="the bag to write (required)"/>
  <param name="/use_sim_time" value="true"/>
  <include file="$(dirname)/../../launch/robot_model.launch"/>
  <node pkg="nodelet" type="nodelet" name="base_manager" args="manager" output="screen"/>
  <node pkg="nodelet" type="nodelet" name="sim" args="load rugbot_driver/simulator base_manager" output="screen">
    <rosparam command="load" file="$(dirname)/../../config/simulator.yaml"/>
    <rosparam param="swissranger">{width: 88, height: 72, horizontal_fov: 0.829, vertical_fov: 0.691, range_max: 7.5, rate: 5.0}</rosparam>
    <param name="world" value="$(dirname)/../../worlds/yellow_arena.world"/>
    <param name="real_time_factor" value="1.0"/>
    <param name="seed" value="7"/>
    <param name="start_x" value="-2.4"/>
    <param name="start_y" value="2.6"/>
    <param name="start_yaw" value="3.14159"/>
  </node>
  <node pkg="rosbag" type="record" name="record" required="true" output="screen"
        args="--bz2 --duration=6 -O $(arg bag) scan_front scan_down imu/data odom joint_states motor_status thermal/image_raw swissranger/points co2 tf /tf_static"/>
</launch>
