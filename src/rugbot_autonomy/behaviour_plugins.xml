<library path="lib/librugbot_autonomy_behaviours">
  <class name="rugbot_autonomy/ObstacleAvoidance" type="rugbot_autonomy::ObstacleAvoidance"
         base_class_type="rugbot_autonomy::Behaviour">
    <description>Default behaviour: Eq. (2) and (3) of the paper on the Obstacle severities.</description>
  </class>
</library>
