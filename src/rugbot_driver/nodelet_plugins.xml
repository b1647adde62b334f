<library path="lib/librugbot_driver_nodelets">
  <class name="rugbot_driver/kinematic_base" type="rugbot_driver::KinematicBaseNodelet"
         base_class_type="nodelet::Nodelet">
    <description>Tracked base without physics: track_cmd/cmd_vel in, odom, tf and flipper joint
      states out; optionally owns /clock as a deterministic stand-in robot.</description>
  </class>
  <class name="rugbot_driver/simulator" type="rugbot_driver::SimulatorNodelet"
         base_class_type="nodelet::Nodelet">
    <description>Bullet simulator of the Rugbot in an SDF world: owns /clock, takes track_cmd/cmd_vel,
      publishes both laser scans, imu/data, odom and tf, motor_status, the SwissRanger and stereo
      clouds, webcam and thermal images, co2, and sim/ground_truth, sim/victims, sim/events.</description>
  </class>
</library>
