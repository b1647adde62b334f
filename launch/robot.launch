<launch>
  <!-- The real Rugbot: the CubeSystem base driver on its serial line and the processing nodelets.
       port:=/dev/ttyUSB0  the Cube's serial adapter     baud:=115200
       The lasers', gyro's and cameras' own drivers (urg_node, an XSens driver, ...) publish
       scan_front, scan_down, imu/data and the clouds under the names of docs/architecture.md. -->
  <arg name="port" default="/dev/ttyUSB0" doc="the Cube's serial adapter"/>
  <arg name="baud" default="115200" doc="the Cube's serial line speed"/>
  <arg name="manager" default="rugbot_manager" doc="the processing nodelet manager's name"/>
  <rosparam command="load" file="$(dirname)/../config/rugbot.yaml"/>
  <include file="$(dirname)/robot_model.launch"/>

  <node pkg="nodelet" type="nodelet" name="base_manager" args="manager" output="screen" required="true"/>
  <node pkg="nodelet" type="nodelet" name="cube" args="load rugbot_driver/cube base_manager" output="screen">
    <!-- cmd_vel is the autonomy's (a stock teleop takes over as teleop); the base's own is base/cmd_vel. -->
    <remap from="cmd_vel" to="base/cmd_vel"/>
    <param name="port" value="$(arg port)"/>
    <param name="baud" value="$(arg baud)"/>
  </node>

  <node pkg="nodelet" type="nodelet" name="$(arg manager)" args="manager" output="screen"/>
  <include file="$(dirname)/processing.launch">
    <arg name="manager" value="$(arg manager)"/>
  </include>
</launch>
