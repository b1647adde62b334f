<launch>
  <!-- The processing nodelets, loaded into an existing manager (image_proc.launch style). -->
  <arg name="manager" doc="the nodelet manager to load the processing nodelets into"/>
  <arg name="bond" default="--no-bond" doc="nodelet bond option (--no-bond: the nodelets outlive a restarted manager client)"/>
  <!-- autonomy:=false leaves the behaviours out (replay: nothing to drive). -->
  <arg name="autonomy" default="true" doc="load the behaviours (false for replay: nothing to drive)"/>
  <!-- frame_prefix:=robot2/ : one of several robots, whose tf frames all carry its prefix
       (robot2/base_link, robot2/odom, robot2/map ...). The nodelets' frames below are those of
       config/rugbot.yaml, prefixed. -->
  <arg name="frame_prefix" default="" doc="one of several robots: its tf frames carry this prefix, e.g. robot2/"/>
  <group if="$(eval frame_prefix != '')">
    <param name="situation/base_frame" value="$(arg frame_prefix)base_link"/>
    <param name="ground_filter/base_frame" value="$(arg frame_prefix)base_link"/>
    <param name="swissranger_filter/target_frame" value="$(arg frame_prefix)odom"/>
    <param name="swissranger_filter/base_frame" value="$(arg frame_prefix)base_link"/>
    <param name="stereo_filter/target_frame" value="$(arg frame_prefix)odom"/>
    <param name="stereo_filter/base_frame" value="$(arg frame_prefix)base_link"/>
    <param name="octomap/frame" value="$(arg frame_prefix)odom"/>
    <rosparam param="octomap/sensor_frames" subst_value="true">[$(arg frame_prefix)swissranger_link, $(arg frame_prefix)stereo_link]</rosparam>
    <param name="slam/map_frame" value="$(arg frame_prefix)map"/>
    <param name="slam/odom_frame" value="$(arg frame_prefix)odom"/>
    <param name="slam/base_frame" value="$(arg frame_prefix)base_link"/>
    <param name="autonomy/odom_frame" value="$(arg frame_prefix)odom"/>
    <param name="autonomy/base_frame" value="$(arg frame_prefix)base_link"/>
    <param name="co2_monitor/base_frame" value="$(arg frame_prefix)base_link"/>
    <param name="victim_tracker/map_frame" value="$(arg frame_prefix)map"/>
  </group>
  <!-- The front laser's returns that are the ground below the robot (the floor at a ramp's foot
       seen from the ramp) cleared by the IMU's attitude: the Situation and the autonomy read
       scan_front_level; the SLAM keeps scan_front (it skips tilted scans itself). -->
  <node pkg="nodelet" type="nodelet" name="ground_filter"
        args="load rugbot_perception/ground_filter $(arg manager) $(arg bond)">
    <remap from="scan" to="scan_front"/>
    <remap from="scan_level" to="scan_front_level"/>
  </node>
  <node pkg="nodelet" type="nodelet" name="situation"
        args="load rugbot_perception/situation $(arg manager) $(arg bond)">
    <remap from="scan_front" to="scan_front_level"/>
  </node>
  <!-- 3D: each depth sensor's filter chain, then the OctoMap of both. -->
  <node pkg="nodelet" type="nodelet" name="swissranger_filter"
        args="load rugbot_perception/cloud_filter $(arg manager) $(arg bond)">
    <remap from="points" to="swissranger/points"/>
    <remap from="points_filtered" to="swissranger/points_filtered"/>
  </node>
  <node pkg="nodelet" type="nodelet" name="stereo_filter"
        args="load rugbot_perception/cloud_filter $(arg manager) $(arg bond)">
    <remap from="points" to="stereo/points"/>
    <remap from="points_filtered" to="stereo/points_filtered"/>
  </node>
  <node pkg="nodelet" type="nodelet" name="octomap"
        args="load rugbot_perception/octomap $(arg manager) $(arg bond)"/>
  <!-- 2D: the occupancy grid `map` and tf map -> odom from the front laser. -->
  <node pkg="nodelet" type="nodelet" name="slam"
        args="load rugbot_mapping/slam $(arg manager) $(arg bond)"/>
  <node if="$(arg autonomy)" pkg="nodelet" type="nodelet" name="autonomy"
        args="load rugbot_autonomy/autonomy $(arg manager) $(arg bond)">
    <remap from="scan_front" to="scan_front_level"/>
  </node>
  <node pkg="nodelet" type="nodelet" name="motion_detector"
        args="load rugbot_victims/motion_detector $(arg manager) $(arg bond)"/>
  <node pkg="nodelet" type="nodelet" name="thermal_detector"
        args="load rugbot_victims/thermal_detector $(arg manager) $(arg bond)"/>
  <node pkg="nodelet" type="nodelet" name="co2_monitor"
        args="load rugbot_victims/co2_monitor $(arg manager) $(arg bond)"/>
  <node pkg="nodelet" type="nodelet" name="victim_tracker"
        args="load rugbot_victims/victim_tracker $(arg manager) $(arg bond)"/>
</launch>
