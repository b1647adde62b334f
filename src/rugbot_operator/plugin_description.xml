<library path="lib/librugbot_operator_rviz">
  <class name="rugbot_operator/Screenshot" type="rugbot_operator::ScreenshotDisplay"
         base_class_type="rviz::Display">
    <description>Saves a PNG of the 3D view on the ~screenshot service once the other displays have
      data; used by the off-screen screenshot tool.</description>
  </class>
  <class name="rugbot_operator/Operator" type="rugbot_operator::OperatorPanel" base_class_type="rviz::Panel">
    <description>The operator station: start and stop the autonomy, the behaviour and flags, the victims
      with confirm and reject, keyboard and joystick teleop, stale streams; one robot at a time.</description>
  </class>
</library>
