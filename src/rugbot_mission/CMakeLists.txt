cmake_minimum_required(VERSION 3.0.2)
project(rugbot_mission)

find_package(catkin REQUIRED)
catkin_python_setup()
catkin_package()

if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  # The scorecard's parts on hand-made maps and worlds (no simulator).
  add_rostest(test/scorecard.test)
  # A simulated SLAM log's parts (the route follower, the relations), then one recorded end to end.
  add_rostest(test/sim_log_parts.test)
  add_rostest(test/sim_log.test)
endif()

catkin_install_python(PROGRAMS scripts/mission scripts/bag_tf_filter scripts/sim_log_recorder
  DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
