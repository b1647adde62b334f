<library path="lib/librugbot_perception_nodelets">
  <class name="rugbot_perception/situation" type="rugbot_perception::SituationNodelet"
         base_class_type="nodelet::Nodelet">
    <description>Front-laser severities (Algorithms III.1, III.2) into the Situation.</description>
  </class>
</library>
