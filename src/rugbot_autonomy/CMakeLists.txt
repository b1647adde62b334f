cmake_minimum_required(VERSION 3.0.2)
project(rugbot_autonomy)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
add_compile_options(-Wall -Wextra)

find_package(catkin REQUIRED COMPONENTS rugbot_common
  roscpp nodelet pluginlib rugbot_msgs rugbot_perception sensor_msgs geometry_msgs std_srvs nav_msgs tf2 tf2_ros tf2_eigen
  pcl_conversions)
# The guard's depth obstacles use perception's cloud filter (PCL, Eigen) in the nodelet.
find_package(PCL REQUIRED COMPONENTS common)
find_package(Eigen3 REQUIRED)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES ${PROJECT_NAME}_core
  CATKIN_DEPENDS rugbot_perception
)

###########
## Build ##
###########

# ROS-free core: the behaviours, their selector, the executive, the planners and the guard. It sees only
# rugbot_perception's include directory (its ROS-free core headers; scripts/check_core_includes.py).
add_library(${PROJECT_NAME}_core
  src/behaviour.cpp
  src/behaviour_selector.cpp
  src/supervisor.cpp
  src/executive.cpp
  src/exploration_planner.cpp
  src/track_drive.cpp
  src/collision_guard.cpp
  src/escape_planner.cpp
  src/frontier_planner.cpp
  src/search_coverage.cpp
  src/shared_map.cpp
  src/behaviours/obstacle_avoidance.cpp
  src/behaviours/largest_opening.cpp
  src/behaviours/back_off.cpp
  src/behaviours/victim_found.cpp
  src/behaviours/motion_planner.cpp
)
target_include_directories(${PROJECT_NAME}_core PUBLIC include ${rugbot_perception_INCLUDE_DIRS} ${rugbot_common_INCLUDE_DIRS})
target_link_libraries(${PROJECT_NAME}_core rugbot_perception_core)

# pluginlib exports of the behaviours.
add_library(${PROJECT_NAME}_behaviours src/behaviours/plugins.cpp)
target_include_directories(${PROJECT_NAME}_behaviours PRIVATE include ${catkin_INCLUDE_DIRS})
target_link_libraries(${PROJECT_NAME}_behaviours ${PROJECT_NAME}_core ${catkin_LIBRARIES})

add_library(${PROJECT_NAME}_nodelets src/nodelets/autonomy_nodelet.cpp src/nodelets/autonomy_config.cpp
  src/nodelets/planner_thread.cpp src/nodelets/team_map_nodelet.cpp)
target_include_directories(${PROJECT_NAME}_nodelets PRIVATE include ${catkin_INCLUDE_DIRS} ${PCL_INCLUDE_DIRS}
  ${EIGEN3_INCLUDE_DIR})
target_link_libraries(${PROJECT_NAME}_nodelets ${PROJECT_NAME}_core ${catkin_LIBRARIES} ${PCL_LIBRARIES})
add_dependencies(${PROJECT_NAME}_nodelets ${catkin_EXPORTED_TARGETS})

#############
## Testing ##
#############

if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  catkin_add_gtest(${PROJECT_NAME}_core_test
    test/behaviour_selector_test.cpp
    test/obstacle_avoidance_test.cpp
    test/supervisor_test.cpp
    test/executive_test.cpp
    test/exploration_planner_test.cpp
    test/behaviours_test.cpp
    test/frontier_planner_test.cpp
    test/search_coverage_test.cpp
    test/collision_guard_test.cpp
    test/escape_planner_test.cpp
    test/shared_map_test.cpp
  )
  target_link_libraries(${PROJECT_NAME}_core_test ${PROJECT_NAME}_core gtest_main)

  # The behaviours on the full simulated stack (Bullet, sim time); the arena is 5 sim-minutes.
  foreach(scenario dead_end ditch victim arena)
    add_rostest(test/autonomy_sim_${scenario}.test)
  endforeach()
  add_rostest(test/team_map.test)
  add_rostest_gtest(${PROJECT_NAME}_autonomy_rostest test/autonomy.test test/autonomy_rostest.cpp)
  target_include_directories(${PROJECT_NAME}_autonomy_rostest PRIVATE ${catkin_INCLUDE_DIRS})
  target_link_libraries(${PROJECT_NAME}_autonomy_rostest ${catkin_LIBRARIES})
  add_dependencies(${PROJECT_NAME}_autonomy_rostest ${catkin_EXPORTED_TARGETS})
endif()

#############
## Install ##
#############

install(TARGETS ${PROJECT_NAME}_core ${PROJECT_NAME}_behaviours ${PROJECT_NAME}_nodelets
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(FILES nodelet_plugins.xml behaviour_plugins.xml DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
