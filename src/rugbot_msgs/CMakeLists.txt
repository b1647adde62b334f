cmake_minimum_required(VERSION 3.0.2)
project(rugbot_msgs)

find_package(catkin REQUIRED COMPONENTS message_generation std_msgs geometry_msgs sensor_msgs)

add_message_files(FILES
  SituationFlag.msg
  Situation.msg
  TrackCommand.msg
  MotorStatus.msg
  Co2.msg
  VictimDetection.msg
  Victim.msg
  VictimArray.msg
  OctomapBinary.msg
  AutonomyState.msg
  AutonomyTrace.msg
  SimEvent.msg
  SimVictim.msg
  SimVictimArray.msg
)
add_service_files(FILES
  ConfirmVictim.srv
  SaveMap.srv
  Screenshot.srv
)
generate_messages(DEPENDENCIES std_msgs geometry_msgs sensor_msgs)

catkin_package(CATKIN_DEPENDS message_runtime std_msgs geometry_msgs sensor_msgs)
