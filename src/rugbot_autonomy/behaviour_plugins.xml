<library path="lib/librugbot_autonomy_behaviours">
  <class name="rugbot_autonomy/ObstacleAvoidance" type="rugbot_autonomy::ObstacleAvoidance"
         base_class_type="rugbot_autonomy::Behaviour">
    <description>Default behaviour: Eq. (2) and (3) of the paper on the Obstacle severities.</description>
  </class>
  <class name="rugbot_autonomy/LargestOpening" type="rugbot_autonomy::LargestOpening"
         base_class_type="rugbot_autonomy::Behaviour">
    <description>Turns in place to the widest gap in the front scan (Sec. III-E.2); interruptible.</description>
  </class>
  <class name="rugbot_autonomy/BackOff" type="rugbot_autonomy::BackOff"
         base_class_type="rugbot_autonomy::Behaviour">
    <description>Stuck, Ditch, RollPitch, MotorsStalling: reverses along the trail, then Largest Opening;
      bounded, and asks the operator for help after repeated tries (Sec. III-E.3).</description>
  </class>
  <class name="rugbot_autonomy/VictimFound" type="rugbot_autonomy::VictimFound"
         base_class_type="rugbot_autonomy::Behaviour">
    <description>The victim flags: stops and waits for the operator or a time-out; not interruptible (Sec. III-E.4).</description>
  </class>
  <class name="rugbot_autonomy/MotionPlanner" type="rugbot_autonomy::MotionPlanner"
         base_class_type="rugbot_autonomy::Behaviour">
    <description>PlannerTimer: turns onto, then follows, the planned path to a frontier (Sec. III-E.5).</description>
  </class>
</library>
