<library path="lib/librugbot_victims_nodelets">
  <class name="rugbot_victims/victim_tracker" type="rugbot_victims::VictimTrackerNodelet"
         base_class_type="nodelet::Nodelet">
    <description>Fuses victim detections into numbered victims on the map; victims/confirm.</description>
  </class>
</library>
