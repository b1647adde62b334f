cmake_minimum_required(VERSION 3.0.2)
project(rugbot_victims)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
add_compile_options(-Wall -Wextra)

find_package(catkin REQUIRED COMPONENTS rugbot_common
  roscpp nodelet pluginlib rugbot_msgs geometry_msgs visualization_msgs tf2_ros tf2_geometry_msgs tf2_eigen
  sensor_msgs nav_msgs std_msgs cv_bridge)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES ${PROJECT_NAME}_core
  DEPENDS OpenCV
)

###########
## Build ##
###########

find_package(OpenCV REQUIRED COMPONENTS core imgproc video imgcodecs)
find_package(Eigen3 REQUIRED)

# ROS-free core: detectors (OpenCV), locating blobs, CO2 evidence, the tracker.
add_library(${PROJECT_NAME}_core
  src/victim_tracker.cpp
  src/victim_merger.cpp
  src/motion_detector.cpp
  src/thermal_detector.cpp
  src/blob_locator.cpp
  src/co2_monitor.cpp
  src/victims_report.cpp
  src/map_occlusion.cpp
)
target_include_directories(${PROJECT_NAME}_core PUBLIC include ${OpenCV_INCLUDE_DIRS} ${EIGEN3_INCLUDE_DIR} ${rugbot_common_INCLUDE_DIRS})
target_link_libraries(${PROJECT_NAME}_core PUBLIC ${OpenCV_LIBS})

add_library(${PROJECT_NAME}_nodelets
  src/ros_conversions.cpp
  src/nodelets/victim_tracker_nodelet.cpp
  src/nodelets/motion_detector_nodelet.cpp
  src/nodelets/thermal_detector_nodelet.cpp
  src/nodelets/co2_monitor_nodelet.cpp
  src/nodelets/victim_merger_nodelet.cpp
)
target_include_directories(${PROJECT_NAME}_nodelets PRIVATE include ${catkin_INCLUDE_DIRS})
target_link_libraries(${PROJECT_NAME}_nodelets ${PROJECT_NAME}_core ${catkin_LIBRARIES})
add_dependencies(${PROJECT_NAME}_nodelets ${catkin_EXPORTED_TARGETS})

#############
## Testing ##
#############

if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  catkin_add_gtest(${PROJECT_NAME}_core_test test/victim_tracker_test.cpp test/victim_merger_test.cpp test/detectors_test.cpp)
  target_link_libraries(${PROJECT_NAME}_core_test ${PROJECT_NAME}_core gtest_main)

  add_rostest_gtest(${PROJECT_NAME}_tracker_rostest test/victim_tracker.test test/victim_tracker_rostest.cpp)
  target_include_directories(${PROJECT_NAME}_tracker_rostest PRIVATE ${catkin_INCLUDE_DIRS})
  target_link_libraries(${PROJECT_NAME}_tracker_rostest ${catkin_LIBRARIES})
  add_dependencies(${PROJECT_NAME}_tracker_rostest ${catkin_EXPORTED_TARGETS})
  # In the simulator's yellow arena: each victim in view is reported where it is; the decoy is not.
  add_rostest(test/detectors.test)
  add_rostest(test/victim_merger.test)
  foreach(scenario victim1 victim2 victim3 decoy)
    add_rostest(test/victims_sim_${scenario}.test)
  endforeach()
  # worlds/test/victim_shapes.world: each of the random arenas' victim shapes before a wall, placed and reported once.
  foreach(scenario shape_torso shape_lying shape_sitting shape_cylinder shape_head shape_debris)
    add_rostest(test/victims_sim_${scenario}.test)
  endforeach()
endif()

#############
## Install ##
#############

install(TARGETS ${PROJECT_NAME}_core ${PROJECT_NAME}_nodelets
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(FILES nodelet_plugins.xml DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
