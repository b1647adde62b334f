cmake_minimum_required(VERSION 3.0.2)
project(rugbot_operator)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
add_compile_options(-Wall -Wextra)

find_package(catkin REQUIRED COMPONENTS roscpp rviz pluginlib rugbot_msgs topic_tools std_srvs nav_msgs sensor_msgs)
find_package(Qt5 REQUIRED COMPONENTS Widgets)

# Full-stack scenarios live in the checkout's top-level test/ (package rugbot_scenarios).
get_filename_component(RUGBOT_SCENARIOS_DIR ${CMAKE_CURRENT_SOURCE_DIR}/../../test ABSOLUTE)
catkin_add_env_hooks(50.rugbot_scenarios SHELLS sh DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/env-hooks)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES ${PROJECT_NAME}_core
)

###########
## Build ##
###########

# ROS-free: when a screenshot may be taken, the joystick device, teleop mapping, stale streams.
add_library(${PROJECT_NAME}_core src/screenshot_request.cpp src/joystick.cpp src/teleop_mapping.cpp src/link_monitor.cpp)
target_include_directories(${PROJECT_NAME}_core PUBLIC include)

# rviz plugins: the screenshot display and the operator panel (a Q_OBJECT: moc).
set(CMAKE_AUTOMOC ON)
add_library(${PROJECT_NAME}_rviz src/rviz/screenshot_display.cpp src/rviz/operator_panel.cpp src/rviz/operator_panel.h)
target_include_directories(${PROJECT_NAME}_rviz PRIVATE include)
# SYSTEM: OGRE's headers (under rviz's) warn at -Wextra; the warnings are not this package's.
target_include_directories(${PROJECT_NAME}_rviz SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
target_link_libraries(${PROJECT_NAME}_rviz ${PROJECT_NAME}_core ${catkin_LIBRARIES} Qt5::Widgets)
add_dependencies(${PROJECT_NAME}_rviz ${catkin_EXPORTED_TARGETS})

#############
## Testing ##
#############

if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  catkin_add_gtest(${PROJECT_NAME}_core_test test/screenshot_request_test.cpp test/operator_core_test.cpp)
  target_link_libraries(${PROJECT_NAME}_core_test ${PROJECT_NAME}_core gtest_main)
  add_rostest(test/screenshot.test)
endif()

#############
## Install ##
#############

install(TARGETS ${PROJECT_NAME}_core ${PROJECT_NAME}_rviz
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
install(FILES plugin_description.xml DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
catkin_install_python(PROGRAMS scripts/rviz_screenshot scripts/png_check
  DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
