<library path="lib/librugbot_autonomy_nodelets">
  <class name="rugbot_autonomy/autonomy" type="rugbot_autonomy::AutonomyNodelet"
         base_class_type="nodelet::Nodelet">
    <description>Selects and runs a behaviour every cycle; start/stop services, teleop override.</description>
  </class>
  <class name="rugbot_autonomy/team_map" type="rugbot_autonomy::TeamMapNodelet"
         base_class_type="nodelet::Nodelet">
    <description>The robots' maps joined through tf into one map of the team for the operator (team/map).</description>
  </class>
</library>
