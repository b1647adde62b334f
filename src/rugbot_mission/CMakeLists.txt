cmake_minimum_required(VERSION 3.0.2)
project(rugbot_mission)

find_package(catkin REQUIRED)
catkin_python_setup()
catkin_package()

if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  # The scorecard's parts on hand-made maps and worlds (no simulator).
  add_rostest(test/scorecard.test)
endif()

catkin_install_python(PROGRAMS scripts/mission scripts/bag_tf_filter
  DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
