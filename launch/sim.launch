<launch>
  <!-- The simulated Rugbot and its processing nodelets in one manager.
       driver:=kinematic  a physics-free stand-in base that owns /clock (the Bullet simulator
                          and the CubeSystem driver come in with their issues).
       rviz:=true         an rviz window (needs a display; use the screenshot tool off-screen). -->
  <arg name="driver" default="kinematic"/>
  <arg name="real_time_factor" default="1.0"/>
  <arg name="rviz" default="false"/>
  <arg name="manager" default="rugbot_manager"/>

  <param name="/use_sim_time" value="true"/>
  <rosparam command="load" file="$(dirname)/../config/rugbot.yaml"/>
  <include file="$(dirname)/robot_model.launch"/>

  <!-- The base driver runs in a process of its own, so a failing processing nodelet cannot
       leave the base driving. -->
  <node pkg="nodelet" type="nodelet" name="base_manager" args="manager" output="screen" required="true"/>
  <node if="$(eval driver == 'kinematic')" pkg="nodelet" type="nodelet" name="base"
        args="load rugbot_driver/kinematic_base base_manager" output="screen">
    <param name="publish_clock" value="true"/>
    <param name="real_time_factor" value="$(arg real_time_factor)"/>
  </node>

  <node pkg="nodelet" type="nodelet" name="$(arg manager)" args="manager" output="screen"/>
  <include file="$(dirname)/processing.launch">
    <arg name="manager" value="$(arg manager)"/>
  </include>

  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz"
        args="-d $(dirname)/../rviz/rugbot.rviz --disable-anti-aliasing --no-stereo"/>
</launch>
