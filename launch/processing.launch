<launch>
  <!-- The processing nodelets, loaded into an existing manager (image_proc.launch style). -->
  <arg name="manager"/>
  <arg name="bond" default="--no-bond"/>
  <node pkg="nodelet" type="nodelet" name="situation"
        args="load rugbot_perception/situation $(arg manager) $(arg bond)"/>
  <node pkg="nodelet" type="nodelet" name="autonomy"
        args="load rugbot_autonomy/autonomy $(arg manager) $(arg bond)"/>
  <node pkg="nodelet" type="nodelet" name="victim_tracker"
        args="load rugbot_victims/victim_tracker $(arg manager) $(arg bond)"/>
</launch>
