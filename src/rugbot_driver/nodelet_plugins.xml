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
  <class name="rugbot_driver/cube" type="rugbot_driver::CubeDriverNodelet"
         base_class_type="nodelet::Nodelet">
    <description>CubeSystem base driver over a serial line (docs/cube_protocol.md): track_cmd/cmd_vel
      down at a fixed rate with a steady-clock deadman; odom and tf (gyro heading), motor_status,
      joint_states and diagnostics up; reopens a lost port with backoff.</description>
  </class>
</library>
