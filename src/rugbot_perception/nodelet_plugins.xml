<library path="lib/librugbot_perception_nodelets">
  <class name="rugbot_perception/situation" type="rugbot_perception::SituationNodelet"
         base_class_type="nodelet::Nodelet">
    <description>Front-laser severities (Algorithms III.1, III.2) into the Situation.</description>
  </class>
  <class name="rugbot_perception/cloud_filter" type="rugbot_perception::CloudFilterNodelet"
         base_class_type="nodelet::Nodelet">
    <description>One depth sensor's filter chain (range, flying pixels and speckle, the robot's body,
      voxel grid), moved into the map's frame with tf at the cloud's stamp.</description>
  </class>
  <class name="rugbot_perception/ground_filter" type="rugbot_perception::GroundFilterNodelet"
         base_class_type="nodelet::Nodelet">
    <description>The front laser's returns that are the ground below the robot (a ramp's foot seen
      from the ramp) replaced by +Inf, by the IMU's attitude: scan -> scan_level.</description>
  </class>
  <class name="rugbot_perception/octomap" type="rugbot_perception::OctomapNodelet"
         base_class_type="nodelet::Nodelet">
    <description>3D occupancy map: filtered clouds into an OcTree (fast inserter), incremental
      voxel markers, octomap_points, the 2D projection, OctomapBinary, ~save (.bt) and ~reset.</description>
  </class>
</library>
