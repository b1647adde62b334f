<launch>
  <!-- Records what the robot senses, as replay.launch plays it back: both lasers, the gyro, odometry
       and its tf, the joints, the motors, the cameras (the 3D clouds, webcam and thermal images)
       and CO2; plus the simulator's ground truth and victims when they exist, for scoring.
       lz4-compressed, about 60 MB a sim minute a robot; clouds:=true adds the 3D clouds (about
       250 MB more).
       bag:=FILE.bag
       namespaces:="robot1 robot2"  several robots in one bag: each one's topics under its
                     namespace (robot1/scan_front ...); replay.launch robot:=robot1 replays one -->
  <arg name="bag" doc="the bag file to write (required)"/>
  <arg name="clouds" default="false" doc="record the 3D clouds too (about 250 MB more a sim minute)"/>
  <arg name="namespaces" default="" doc="several robots in one bag, e.g. &quot;robot1 robot2&quot;: each one's topics under its namespace"/>
  <arg name="sensors" value="scan_front scan_down imu/data odom joint_states motor_status camera/image_raw thermal/image_raw co2"/>
  <arg if="$(arg clouds)" name="clouds_topics" value="swissranger/points stereo/points"/>
  <arg unless="$(arg clouds)" name="clouds_topics" value=""/>
  <!-- Each robot's own topics (its ground truth too), under its namespace. (roslaunch's eval sees
       the args in the expression but not inside a generator: the lambda's default carries them in.) -->
  <arg name="own" value="$(arg sensors) $(arg clouds_topics) sim/ground_truth"/>
  <arg name="robot_topics" value="$(eval ' '.join(map(lambda ns, s=own: ' '.join(ns + '/' + t for t in s.split()), namespaces.split())) if namespaces else own)"/>
  <node pkg="rosbag" type="record" name="record" output="log"
        args="--lz4 -O $(arg bag) $(arg robot_topics) /tf /tf_static /sim/victims /sim/world_markers"/>
</launch>
