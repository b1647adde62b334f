<launch>
  <!-- The robot's description and its fixed and flipper transforms (from joint_states). -->
  <arg name="urdf" default="$(dirname)/../urdf/rugbot.urdf"/>
  <param name="robot_description" textfile="$(arg urdf)"/>
  <node pkg="robot_state_publisher" type="robot_state_publisher" name="robot_state_publisher">
    <param name="publish_frequency" value="20.0"/>
  </node>
</launch>
