<launch>
  <!-- One Rugbot of several (sim.launch robots:=2), in the namespace it is included in: its
       description and tf with its frames prefixed ("robot2/base_link"), and its processing
       nodelets in a manager of its own. The simulator, shared by all, drives it.
       name:=robot2        the namespace, and the prefix of its frames
       profile:=arena      a speed profile from config/profiles/ (default: none)
       search:=true        the search mission's settings, config/search.yaml (default: false)
       victims_report:=DIR its victims report's folder (default: $ROS_HOME/rugbot/victims/<time>)
       teammates:="[robot1/base_link]"  the other robots' base frames: the collision guard keeps
                           them off (behind the robot no laser sees one come), and the victim
                           tracker drops detections on one (a moving teammate is motion)
       teammate_maps:="[/robot1/map]"  their maps: the frontier planner leaves what they have
                           mapped alone (frontiers only; each robot plans its way on its own map)
       search_area:="[-8, -3, 0, 3]"  the part of the site its operator gives it, a box in world
                           [min_x, min_y, max_x, max_y]: it searches there first (default: all) -->
  <arg name="name" doc="the namespace (e.g. robot2), and the prefix of its frames (required)"/>
  <arg name="profile" default="" doc="a speed profile from config/profiles/ (default: none)"/>
  <arg name="search" default="false" doc="the search mission's settings, config/search.yaml"/>
  <arg name="victims_report" default="" doc="its victims report's folder (default: $ROS_HOME/rugbot/victims/&lt;time&gt;)"/>
  <arg name="teammates" default="[]" doc="the other robots' base frames, e.g. &quot;[robot1/base_link]&quot;: kept off by the guard, dropped by the victim tracker"/>
  <arg name="teammate_maps" default="[]" doc='their maps, e.g. "[/robot1/map]": frontiers they mapped are explored'/>
  <arg name="search_area" default="[]" doc="its part of the site, a box in world [min_x, min_y, max_x, max_y]: searched first (default: all)"/>

  <rosparam command="load" file="$(dirname)/../config/rugbot.yaml"/>
  <rosparam if="$(eval profile != '')" command="load" file="$(dirname)/../config/profiles/$(arg profile).yaml"/>
  <rosparam if="$(arg search)" command="load" file="$(dirname)/../config/search.yaml"/>
  <include file="$(dirname)/robot_model.launch">
    <arg name="tf_prefix" value="$(arg name)"/>
  </include>
  <node pkg="nodelet" type="nodelet" name="manager" args="manager" output="screen"/>
  <include file="$(dirname)/processing.launch">
    <arg name="manager" value="manager"/>
    <arg name="frame_prefix" value="$(arg name)/"/>
  </include>
  <param if="$(eval victims_report != '')" name="victim_tracker/report_directory" value="$(arg victims_report)"/>
  <rosparam param="victim_tracker/teammate_frames" subst_value="true">$(arg teammates)</rosparam>
  <rosparam param="autonomy/teammate_frames" subst_value="true">$(arg teammates)</rosparam>
  <rosparam param="autonomy/teammate_maps" subst_value="true">$(arg teammate_maps)</rosparam>
  <rosparam param="autonomy/search_area" subst_value="true">$(arg search_area)</rosparam>
  <param name="autonomy/search_area_frame" value="world"/>
</launch>
