<library path="lib/librugbot_driver_nodelets">
  <class name="rugbot_driver/kinematic_base" type="rugbot_driver::KinematicBaseNodelet"
         base_class_type="nodelet::Nodelet">
    <description>Tracked base without physics: track_cmd/cmd_vel in, odom, tf and flipper joint
      states out; optionally owns /clock as a deterministic stand-in robot.</description>
  </class>
</library>
