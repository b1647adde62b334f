<launch>
  <!-- The full simulated stack (launch/sim.launch, headless, arena speed profile) for the autonomy
       scenarios of autonomy_sim_*.test; the scenario's checker starts the autonomy. -->
  <arg name="world" doc="the test world (required)"/>
  <arg name="start_x" doc="the robot's start x [m] (required)"/>
  <arg name="start_y" doc="the robot's start y [m] (required)"/>
  <arg name="start_yaw" doc="the robot's start heading [rad] (required)"/>
  <arg name="cameras" default="false" doc="the simulated cameras (false: lasers, gyro, CO2)"/>
  <arg name="real_time_factor" default="1.0" doc="sim speed (0: as fast as possible)"/>
  <include file="$(dirname)/../../../launch/sim.launch">
    <arg name="world" value="$(arg world)"/>
    <arg name="start_x" value="$(arg start_x)"/>
    <arg name="start_y" value="$(arg start_y)"/>
    <arg name="start_yaw" value="$(arg start_yaw)"/>
    <arg name="cameras" value="$(arg cameras)"/>
    <arg name="real_time_factor" value="$(arg real_time_factor)"/>
    <arg name="profile" value="arena"/>
    <arg name="seed" value="5"/>
  </include>
  <!-- The test's own calibration and report folders, so it never touches a user's. -->
  <param name="/situation/inclined_laser/calibration_file" value="$(optenv ROS_LOG_DIR /tmp)/autonomy_sim_test/calibration.txt"/>
  <param name="/victim_tracker/report_directory" value="$(optenv ROS_LOG_DIR /tmp)/autonomy_sim_test/victims"/>
  <param name="/slam/save_on_shutdown" value="false"/>
</launch>
