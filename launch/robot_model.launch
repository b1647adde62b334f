<launch>
  <!-- The robot's description and its fixed and flipper transforms (from joint_states).
       tf_prefix:=robot2  one of several robots: its frames are prefixed "robot2/" -->
  <arg name="urdf" default="$(dirname)/../urdf/rugbot.urdf" doc="the robot description"/>
  <arg name="tf_prefix" default="" doc='one of several robots: its frames are prefixed "&lt;tf_prefix&gt;/"'/>
  <param name="robot_description" textfile="$(arg urdf)"/>
  <node pkg="robot_state_publisher" type="robot_state_publisher" name="robot_state_publisher">
    <param name="publish_frequency" value="20.0"/>
    <param if="$(eval tf_prefix != '')" name="tf_prefix" value="$(arg tf_prefix)"/>
  </node>
</launch>
