<library path="lib/librugbot_victims_nodelets">
  <class name="rugbot_victims/victim_tracker" type="rugbot_victims::VictimTrackerNodelet"
         base_class_type="nodelet::Nodelet">
    <description>Fuses victim detections into numbered victims on the map; victims/confirm.</description>
  </class>
  <class name="rugbot_victims/motion_detector" type="rugbot_victims::MotionDetectorNodelet"
         base_class_type="nodelet::Nodelet">
    <description>Webcam motion while the robot stands still, located from the SwissRanger cloud.</description>
  </class>
  <class name="rugbot_victims/thermal_detector" type="rugbot_victims::ThermalDetectorNodelet"
         base_class_type="nodelet::Nodelet">
    <description>Warm blobs in the human band (hotter decoys rejected), located from the SwissRanger cloud.</description>
  </class>
  <class name="rugbot_victims/co2_monitor" type="rugbot_victims::Co2MonitorNodelet"
         base_class_type="nodelet::Nodelet">
    <description>CO2 above the background as supporting evidence at the robot.</description>
  </class>
  <class name="rugbot_victims/victim_merger" type="rugbot_victims::VictimMergerNodelet"
         base_class_type="nodelet::Nodelet">
    <description>Several robots' victim lists as one, in a shared frame: one victim seen by two robots is one victim.</description>
  </class>
</library>
