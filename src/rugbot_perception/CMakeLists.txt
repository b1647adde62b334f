cmake_minimum_required(VERSION 3.0.2)
project(rugbot_perception)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
add_compile_options(-Wall -Wextra)

find_package(catkin REQUIRED COMPONENTS rugbot_common roscpp nodelet pluginlib rugbot_msgs sensor_msgs std_msgs nav_msgs
  std_srvs tf2 tf2_ros tf2_eigen visualization_msgs pcl_conversions)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES ${PROJECT_NAME}_core ${PROJECT_NAME}_conversions ${PROJECT_NAME}_octomap
  DEPENDS OCTOMAP PCL
  CATKIN_DEPENDS rugbot_msgs sensor_msgs visualization_msgs
)

###########
## Build ##
###########

# ROS-free core.
add_library(${PROJECT_NAME}_core
  src/situation.cpp
  src/laser_scan.cpp
  src/front_laser_severity.cpp
  src/situation_builder.cpp
  src/stuck_detector.cpp
  src/attitude_monitor.cpp
  src/inclined_laser_hazards.cpp
  src/victim_flags.cpp
  src/disc_obstacles.cpp
  src/steep_obstacles.cpp
  src/slope_filter.cpp
  src/ground_returns.cpp
)
target_include_directories(${PROJECT_NAME}_core PUBLIC include)

# ROS-free 3D mapping: the depth sensors' filter chain (PCL) and the fast OctoMap inserter.
find_package(octomap REQUIRED)
find_package(Eigen3 REQUIRED)
find_package(PCL REQUIRED COMPONENTS common filters)
add_library(${PROJECT_NAME}_octomap src/octomap_inserter.cpp src/cloud_filter.cpp src/occupied_voxels.cpp)
target_include_directories(${PROJECT_NAME}_octomap PUBLIC include ${OCTOMAP_INCLUDE_DIRS} ${EIGEN3_INCLUDE_DIR} ${PCL_INCLUDE_DIRS})
target_link_libraries(${PROJECT_NAME}_octomap PUBLIC ${OCTOMAP_LIBRARIES} ${PCL_LIBRARIES})

# Message <-> core conversions and the Situation's markers, shared with the autonomy.
add_library(${PROJECT_NAME}_conversions src/conversions.cpp src/situation_markers.cpp src/cloud_conversions.cpp)
target_include_directories(${PROJECT_NAME}_conversions PUBLIC include ${catkin_INCLUDE_DIRS})
target_link_libraries(${PROJECT_NAME}_conversions ${PROJECT_NAME}_core ${catkin_LIBRARIES})
add_dependencies(${PROJECT_NAME}_conversions ${catkin_EXPORTED_TARGETS})

add_library(${PROJECT_NAME}_nodelets
  src/nodelets/situation_nodelet.cpp
  src/nodelets/cloud_filter_nodelet.cpp
  src/nodelets/ground_filter_nodelet.cpp
  src/nodelets/octomap_nodelet.cpp
)
target_link_libraries(${PROJECT_NAME}_nodelets ${PROJECT_NAME}_conversions ${PROJECT_NAME}_octomap ${catkin_LIBRARIES})

#############
## Testing ##
#############

if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  catkin_add_gtest(${PROJECT_NAME}_core_test test/front_laser_severity_test.cpp test/slope_filter_test.cpp
    test/ground_returns_test.cpp
    test/situation_builder_test.cpp
    test/stuck_attitude_test.cpp
    test/rep117_safety_test.cpp
    test/inclined_laser_hazards_test.cpp
    test/disc_obstacles_test.cpp
    test/steep_obstacles_test.cpp)
  target_link_libraries(${PROJECT_NAME}_core_test ${PROJECT_NAME}_core gtest_main)

  catkin_add_gtest(${PROJECT_NAME}_octomap_test test/octomap_inserter_test.cpp test/cloud_filter_test.cpp)
  target_link_libraries(${PROJECT_NAME}_octomap_test ${PROJECT_NAME}_octomap gtest_main)

  catkin_add_gtest(${PROJECT_NAME}_octomap_view_test test/occupied_voxels_test.cpp)
  target_link_libraries(${PROJECT_NAME}_octomap_view_test ${PROJECT_NAME}_octomap ${PROJECT_NAME}_conversions gtest_main)

  catkin_add_gtest(${PROJECT_NAME}_markers_test test/situation_markers_test.cpp)
  target_link_libraries(${PROJECT_NAME}_markers_test ${PROJECT_NAME}_conversions gtest_main)

  add_rostest_gtest(${PROJECT_NAME}_situation_rostest test/situation.test test/situation_rostest.cpp)
  target_link_libraries(${PROJECT_NAME}_situation_rostest ${PROJECT_NAME}_conversions ${catkin_LIBRARIES})
  # The OctoMap in the simulator: the ramp and the step appear; the saved .bt loads back.
  add_executable(${PROJECT_NAME}_octomap_sim_rostest EXCLUDE_FROM_ALL test/octomap_sim_rostest.cpp)
  target_include_directories(${PROJECT_NAME}_octomap_sim_rostest PRIVATE ${catkin_INCLUDE_DIRS} ${GTEST_INCLUDE_DIRS})
  target_link_libraries(${PROJECT_NAME}_octomap_sim_rostest ${PROJECT_NAME}_octomap ${catkin_LIBRARIES} ${GTEST_LIBRARIES})
  add_dependencies(${PROJECT_NAME}_octomap_sim_rostest ${catkin_EXPORTED_TARGETS})
  add_dependencies(tests ${PROJECT_NAME}_octomap_sim_rostest)
  add_rostest(test/octomap_sim_ramp.test DEPENDENCIES ${PROJECT_NAME}_octomap_sim_rostest)
  add_rostest(test/octomap_sim_step.test DEPENDENCIES ${PROJECT_NAME}_octomap_sim_rostest)
  # The Situation in the Bullet simulator: facing a wall, at a ditch edge, up a ramp, over a ramp
  # passage (the ground filter), in a corner.
  foreach(scenario wall ditch ramp ramp_passage corner)
    add_rostest(test/situation_sim_${scenario}.test)
  endforeach()
endif()

#############
## Install ##
#############

install(TARGETS ${PROJECT_NAME}_core ${PROJECT_NAME}_conversions ${PROJECT_NAME}_octomap ${PROJECT_NAME}_nodelets
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(FILES nodelet_plugins.xml DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
