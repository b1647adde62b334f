# The Bullet simulator (rugbot_driver/simulator). Sensor defaults are the paper's devices; each
# period is a whole number of physics steps. Mount poses come from urdf/rugbot.urdf.
physics_rate: 200.0      # [Hz]
odom_rate: 50.0          # [Hz] odom, tf odom->base_link, joint_states, sim/ground_truth
motor_rate: 20.0         # [Hz] motor_status
cmd_timeout: 0.5         # [s] of sim time without a command: the tracks stop
imu: {rate: 100.0}
co2: {rate: 2.0}
front_laser:             # Hokuyo URG-04LX: 682 beams over 240 deg, 0.02-5.6 m, 10 Hz
  beams: 682
  angle_min: -2.0943951
  angle_max: 2.0943951
  range_min: 0.02
  range_max: 5.6
  rate: 10.0
  noise_floor: 0.01      # [m] sigma up to 1 m, then 1 percent of the range
  noise_fraction: 0.01
down_laser:              # the same device, pitched 77 deg down (urdf: laser_down)
  beams: 682
  angle_min: -2.0943951
  angle_max: 2.0943951
  range_min: 0.02
  range_max: 5.6
  rate: 10.0
swissranger: {width: 176, height: 144, horizontal_fov: 0.829, vertical_fov: 0.691, range_max: 7.5, rate: 5.0}
stereo: {width: 160, height: 120, horizontal_fov: 1.047, vertical_fov: 0.82, range_max: 8.0, rate: 5.0}
webcam: {width: 160, height: 120, horizontal_fov: 1.047, rate: 5.0, noise: 2.0}
thermal: {width: 160, height: 120, horizontal_fov: 0.785, rate: 5.0, noise: 0.1}
robot: {mass: 35.0, max_track_speed: 1.75, track_friction: 1.0}
