<launch>
  <!-- Records what the robot senses, as replay.launch plays it back: both lasers, the gyro, odometry
       and its tf, the joints, the motors, the cameras (the 3D clouds, webcam and thermal images)
       and CO2; plus the simulator's ground truth and victims when they exist, for scoring.
       lz4-compressed, about 60 MB a sim minute; clouds:=true adds the 3D clouds (about 250 MB more).
       bag:=FILE.bag -->
  <arg name="bag"/>
  <arg name="clouds" default="false"/>
  <arg name="sensors" value="scan_front scan_down imu/data odom joint_states motor_status camera/image_raw thermal/image_raw co2 /tf_static"/>
  <arg if="$(arg clouds)" name="clouds_topics" value="swissranger/points stereo/points"/>
  <arg unless="$(arg clouds)" name="clouds_topics" value=""/>
  <node pkg="rosbag" type="record" name="record" output="log"
        args="--lz4 -O $(arg bag) $(arg sensors) $(arg clouds_topics) tf sim/ground_truth sim/victims sim/world_markers"/>
</launch>
