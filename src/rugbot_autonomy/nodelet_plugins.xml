<library path="lib/librugbot_autonomy_nodelets">
  <class name="rugbot_autonomy/autonomy" type="rugbot_autonomy::AutonomyNodelet"
         base_class_type="nodelet::Nodelet">
    <description>Selects and runs a behaviour every cycle; start/stop services, teleop override.</description>
  </class>
</library>
