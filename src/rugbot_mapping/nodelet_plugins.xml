<library path="lib/librugbot_mapping_nodelets">
  <class name="rugbot_mapping/slam" type="rugbot_mapping::SlamNodelet" base_class_type="nodelet::Nodelet">
    <description>Scan-matching SLAM with loop closure on scan_front: map, tf map->odom, slam/pose,
      srv slam/save (PGM + YAML map, TUM trajectory), optionally at shutdown.</description>
  </class>
</library>
