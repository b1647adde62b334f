<launch>
  <!-- A recorded bag (launch/record.launch, or sim.launch record:=FILE) in place of the robot:
       perception, mapping and victims on simulated time from the bag's clock. The autonomy is left
       out: nothing drives. The bag's own map -> odom (the recording SLAM's) is filtered out of tf.
       bag:=FILE.bag   rate:=1 (playback speed)   rviz:=true   victims_report:=DIR
       exit_at_end:=true  shut everything down when the bag ends
       save:=DIR       on shutdown the SLAM saves its map and trajectory there (default: none)
       robot:=robot2   one robot of a team's bag (sim.launch robots:=2 record:=): its topics and
                       frames carry that name; the processing runs in its namespace -->
  <arg name="bag" doc="the bag to replay (required; launch/record.launch or sim.launch record:=)"/>
  <arg name="rate" default="1.0" doc="playback speed"/>
  <arg name="exit_at_end" default="false" doc="shut everything down when the bag ends"/>
  <arg name="rviz" default="false" doc="an rviz window (needs a display)"/>
  <arg name="victims_report" default="" doc="the victims report's folder (default: $ROS_HOME/rugbot/victims/&lt;time&gt;)"/>
  <arg name="save" default="" doc="on shutdown the SLAM saves its map and trajectory in this folder (default: none)"/>
  <arg name="robot" default="" doc="one robot of a team's bag, e.g. robot2: its topics and frames carry that name"/>
  <arg name="manager" default="rugbot_manager" doc="the processing nodelet manager's name"/>
  <arg name="prefix" value="$(eval robot + '/' if robot else '')"/>

  <param name="/use_sim_time" value="true"/>
  <!-- The bag starts once the nodelets are up (-d), paced by its own clock. -->
  <node pkg="rosbag" type="play" name="play" required="$(arg exit_at_end)"
        args="--clock -d 3 -r $(arg rate) $(arg bag) /tf:=/bag/tf"/>
  <node pkg="rugbot_mission" type="bag_tf_filter" name="bag_tf_filter">
    <remap from="tf_in" to="/bag/tf"/>
    <rosparam param="drop_parents" subst_value="true">[$(arg prefix)map]</rosparam>
  </node>

  <group ns="$(eval robot or '/')">
    <rosparam command="load" file="$(dirname)/../config/rugbot.yaml"/>
    <!-- The recorded tf already holds the flippers' and the fixed joints' transforms. -->
    <param name="robot_description" textfile="$(dirname)/../urdf/rugbot.urdf"/>
    <param if="$(eval victims_report != '')" name="victim_tracker/report_directory" value="$(arg victims_report)"/>
    <param name="slam/save_on_shutdown" value="$(arg save)"/>

    <node pkg="nodelet" type="nodelet" name="$(arg manager)" args="manager" output="screen"/>
    <include file="$(dirname)/processing.launch">
      <arg name="manager" value="$(arg manager)"/>
      <arg name="autonomy" value="false"/>
      <arg name="frame_prefix" value="$(arg prefix)"/>
    </include>
  </group>

  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz"
        args="-d $(dirname)/../rviz/rugbot.rviz --disable-anti-aliasing --no-stereo"/>
</launch>
