<launch>
  <!-- The simulated Rugbot and its processing nodelets in one manager.
       world:=FILE        the SDF world (default: the orange arena)
       driver:=bullet     the Bullet simulator (default); driver:=kinematic is a physics-free
                          stand-in base without sensors, for tests of the processing alone;
                          driver:=cube is hardware in the loop: the simulator runs the Cube's
                          firmware on a pseudo-terminal (cube_port) and the real CubeSystem driver
                          drives it over that serial line
       real_time_factor:=1  sim speed (0: as fast as the machine allows)
       cameras:=true      SwissRanger, stereo, webcam and thermal (false: lasers, gyro, CO2 only)
       seed:=1            every noise source of the simulator derives from it
       start_x:= start_y:= start_yaw:=  the robot's start pose [m, rad] (default: the world's)
       profile:=arena     a speed profile from config/profiles/ over Table I's values (default: none)
       search:=true       the search mission's settings (config/search.yaml) over both (default: false)
       rviz:=true         an rviz window (needs a display; use the screenshot tool off-screen)
       record:=FILE.bag   record the sensor topics (lz4) for replay.launch (default: no bag)
       record_clouds:=true  the 3D clouds into the bag too (most of its size; default: false)
       victims_report:=DIR  the victims report's folder (default: $ROS_HOME/rugbot/victims/<time>)
       robots:=2          two Rugbots in one world, in namespaces robot1 and robot2 with their
                          frames prefixed (launch/robot_stack.launch each), tied by world ->
                          robotN/map at their start poses; victim_merger publishes the merged
                          victims (one victim seen by both is one) on /victims in `world`.
                          start_x.. place robot1, start2_x start2_y start2_yaw robot2 (default:
                          0.8 m to robot1's right). Not with driver:=kinematic or cube.
                          record:= records both robots into one bag, each under its namespace
                          (replay.launch robot:=robot2 replays one).
       area1:="[-8, -3, 0, 3]" area2:=..  with robots:=2, each robot's search area, a box in
                          world [min_x, min_y, max_x, max_y]: it searches there first (default: all) -->
  <arg name="world" default="$(dirname)/../worlds/orange_arena.world" doc="the SDF world (default: the orange arena)"/>
  <arg name="driver" default="bullet" doc="bullet (the simulator), kinematic (a physics-free base without sensors) or cube (hardware in the loop on a pty)"/>
  <arg name="real_time_factor" default="1.0" doc="sim speed (0: as fast as the machine allows)"/>
  <arg name="cameras" default="true" doc="SwissRanger, stereo, webcam and thermal (false: lasers, gyro, CO2 only)"/>
  <arg name="seed" default="1" doc="every noise source of the simulator derives from it"/>
  <arg name="rviz" default="false" doc="an rviz window (needs a display; use the screenshot tool off-screen)"/>
  <arg name="profile" default="" doc="a speed profile from config/profiles/ over Table I's values (default: none)"/>
  <arg name="search" default="false" doc="the search mission's settings (config/search.yaml)"/>
  <arg name="start_x" default="" doc="the robot's start x [m] (default: the world's)"/>
  <arg name="start_y" default="" doc="the robot's start y [m] (default: the world's)"/>
  <arg name="start_yaw" default="" doc="the robot's start heading [rad] (default: the world's)"/>
  <arg name="record" default="" doc="record the sensor topics (lz4) into this bag for replay.launch (default: no bag)"/>
  <arg name="record_clouds" default="false" doc="the 3D clouds into the bag too (most of its size)"/>
  <arg name="robots" default="1" doc="robots in the world, 1 or 2 (namespaces robot1, robot2)"/>
  <arg name="start2_x" default="" doc="robot2's start x [m] (default: 0.8 m to robot1's right)"/>
  <arg name="start2_y" default="" doc="robot2's start y [m]"/>
  <arg name="start2_yaw" default="" doc="robot2's start heading [rad]"/>
  <arg name="area1" default="[]" doc="with robots:=2, robot1's search area in world [min_x, min_y, max_x, max_y] (default: all)"/>
  <arg name="area2" default="[]" doc="with robots:=2, robot2's search area (default: all)"/>
  <arg name="victims_report" default="" doc="the victims report's folder (default: $ROS_HOME/rugbot/victims/&lt;time&gt;)"/>
  <arg name="manager" default="rugbot_manager" doc="the processing nodelet manager's name"/>
  <arg name="cube_port" default="/tmp/rugbot_$(anon cube_pty)" doc="with driver:=cube, the pseudo-terminal the simulated Cube's firmware serves"/>

  <param name="/use_sim_time" value="true"/>
  <rosparam command="load" file="$(dirname)/../config/rugbot.yaml"/>
  <rosparam if="$(eval profile != '')" command="load" file="$(dirname)/../config/profiles/$(arg profile).yaml"/>
  <rosparam if="$(arg search)" command="load" file="$(dirname)/../config/search.yaml"/>
  <include if="$(eval robots == 1)" file="$(dirname)/robot_model.launch"/>
  <param if="$(eval robots != 1)" name="robot_description" textfile="$(dirname)/../urdf/rugbot.urdf"/>

  <!-- The base driver runs in a process of its own, so a failing processing nodelet cannot
       leave the base driving. -->
  <node pkg="nodelet" type="nodelet" name="base_manager" args="manager" output="screen" required="true"/>
  <node if="$(eval driver == 'kinematic')" pkg="nodelet" type="nodelet" name="base"
        args="load rugbot_driver/kinematic_base base_manager" output="screen">
    <!-- cmd_vel is the autonomy's (a stock teleop's Twist takes over as teleop): the base's own is
         base/cmd_vel, so nothing reaches the tracks past the autonomy (docs/safety.md). -->
    <remap from="cmd_vel" to="base/cmd_vel"/>
    <param name="publish_clock" value="true"/>
    <param name="real_time_factor" value="$(arg real_time_factor)"/>
  </node>
  <node if="$(eval driver in ('bullet', 'cube'))" pkg="nodelet" type="nodelet" name="sim"
        args="load rugbot_driver/simulator base_manager" output="screen">
    <!-- cmd_vel is the autonomy's (a stock teleop's Twist takes over as teleop): the base's own is
         base/cmd_vel, so nothing reaches the tracks past the autonomy (docs/safety.md). -->
    <remap from="cmd_vel" to="base/cmd_vel"/>
    <remap from="robot1/cmd_vel" to="robot1/base/cmd_vel"/>
    <remap from="robot2/cmd_vel" to="robot2/base/cmd_vel"/>
    <rosparam command="load" file="$(dirname)/../config/simulator.yaml"/>
    <param name="world" value="$(arg world)"/>
    <param name="real_time_factor" value="$(arg real_time_factor)"/>
    <param name="cameras" value="$(arg cameras)"/>
    <param name="seed" value="$(arg seed)"/>
    <param if="$(eval start_x != '')" name="start_x" value="$(arg start_x)"/>
    <param if="$(eval start_y != '')" name="start_y" value="$(arg start_y)"/>
    <param if="$(eval start_yaw != '')" name="start_yaw" value="$(arg start_yaw)"/>
    <param if="$(eval driver == 'cube')" name="cube_link" value="$(arg cube_port)"/>
    <param name="robots" value="$(arg robots)"/>
    <param if="$(eval start2_x != '')" name="robot2/start_x" value="$(arg start2_x)"/>
    <param if="$(eval start2_y != '')" name="robot2/start_y" value="$(arg start2_y)"/>
    <param if="$(eval start2_yaw != '')" name="robot2/start_yaw" value="$(arg start2_yaw)"/>
  </node>
  <node if="$(eval driver == 'cube')" pkg="nodelet" type="nodelet" name="cube"
        args="load rugbot_driver/cube base_manager" output="screen">
    <remap from="cmd_vel" to="base/cmd_vel"/>
    <param name="port" value="$(arg cube_port)"/>
  </node>

  <group if="$(eval robots == 1)">
    <node pkg="nodelet" type="nodelet" name="$(arg manager)" args="manager" output="screen"/>
    <include file="$(dirname)/processing.launch">
      <arg name="manager" value="$(arg manager)"/>
    </include>

    <param if="$(eval victims_report != '')" name="/victim_tracker/report_directory" value="$(arg victims_report)"/>
    <include if="$(eval record != '')" file="$(dirname)/record.launch">
      <arg name="bag" value="$(arg record)"/>
      <arg name="clouds" value="$(arg record_clouds)"/>
    </include>

    <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz"
          args="-d $(dirname)/../rviz/rugbot.rviz --disable-anti-aliasing --no-stereo"/>
  </group>

  <group if="$(eval robots == 2)">
    <include ns="robot1" file="$(dirname)/robot_stack.launch">
      <arg name="name" value="robot1"/>
      <arg name="teammates" value="[robot2/base_link]"/>
      <arg name="teammate_maps" value="[/robot2/map]"/>
      <arg name="search_area" value="$(arg area1)"/>
      <arg name="profile" value="$(arg profile)"/>
      <arg name="search" value="$(arg search)"/>
      <arg name="victims_report" value="$(eval victims_report + '/robot1' if victims_report else '')"/>
    </include>
    <include ns="robot2" file="$(dirname)/robot_stack.launch">
      <arg name="name" value="robot2"/>
      <arg name="teammates" value="[robot1/base_link]"/>
      <arg name="teammate_maps" value="[/robot1/map]"/>
      <arg name="search_area" value="$(arg area2)"/>
      <arg name="profile" value="$(arg profile)"/>
      <arg name="search" value="$(arg search)"/>
      <arg name="victims_report" value="$(eval victims_report + '/robot2' if victims_report else '')"/>
    </include>
    <node pkg="nodelet" type="nodelet" name="victim_merger" args="standalone rugbot_victims/victim_merger" output="screen">
      <rosparam param="robots">[robot1, robot2]</rosparam>
      <param name="frame" value="world"/>
      <param if="$(eval victims_report != '')" name="report_directory" value="$(arg victims_report)/merged"/>
    </node>
    <!-- One map of the team for the operator: rviz draws unknown cells opaque, so two maps drawn
         one over the other hide each other. -->
    <node pkg="nodelet" type="nodelet" name="team_map" args="standalone rugbot_autonomy/team_map">
      <rosparam param="maps">[/robot1/map, /robot2/map]</rosparam>
      <param name="frame" value="world"/>
    </node>
    <include if="$(eval record != '')" file="$(dirname)/record.launch">
      <arg name="bag" value="$(arg record)"/>
      <arg name="clouds" value="$(arg record_clouds)"/>
      <arg name="namespaces" value="robot1 robot2"/>
    </include>
    <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz"
          args="-d $(dirname)/../rviz/two_robots.rviz --disable-anti-aliasing --no-stereo"/>
  </group>
</launch>
