cmake_minimum_required(VERSION 3.0.2)
project(rugbot_mapping)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
add_compile_options(-Wall -Wextra)

find_package(catkin REQUIRED COMPONENTS rugbot_common roscpp rosbag sensor_msgs nav_msgs geometry_msgs nodelet pluginlib rugbot_msgs tf2 tf2_ros tf2_msgs)
find_package(Eigen3 REQUIRED)
find_package(yaml-cpp REQUIRED)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES ${PROJECT_NAME}_core ${PROJECT_NAME}_logs
)

# ROS-free core: the grid, the matcher, the SLAM front end, files and the relation metric.
add_library(${PROJECT_NAME}_core
  src/occupancy_grid.cpp
  src/scan_matcher.cpp
  src/scan_slam.cpp
  src/relation_metric.cpp
  src/pose_graph.cpp
  src/graph_slam.cpp
  src/correlative_search.cpp
  src/icp_matcher.cpp
  src/odometry_buffer.cpp
  src/slam_params.cpp
)
target_include_directories(${PROJECT_NAME}_core PUBLIC include ${EIGEN3_INCLUDE_DIR} ${rugbot_common_INCLUDE_DIRS})

# Recorded logs and the config file, for the offline tools: a bag's scans with their odometry and
# the laser's mount, and the SLAM's parameter set from config/rugbot.yaml.
add_library(${PROJECT_NAME}_logs src/laser_log.cpp src/slam_config.cpp)
target_include_directories(${PROJECT_NAME}_logs PUBLIC include ${catkin_INCLUDE_DIRS})
target_link_libraries(${PROJECT_NAME}_logs ${PROJECT_NAME}_core ${catkin_LIBRARIES} yaml-cpp)
add_dependencies(${PROJECT_NAME}_logs ${catkin_EXPORTED_TARGETS})

# The offline runner: a bag in, a trajectory and a map out (scripts/slam-offline).
add_executable(slam_offline src/slam_offline_main.cpp)
target_link_libraries(slam_offline ${PROJECT_NAME}_logs)

# Scores any trajectory against a relation file (scripts/relation-errors).
add_executable(relation_errors src/relation_errors_main.cpp)
target_link_libraries(relation_errors ${PROJECT_NAME}_core)

# Live SLAM as a nodelet.
add_library(${PROJECT_NAME}_nodelets src/nodelets/slam_nodelet.cpp)
target_include_directories(${PROJECT_NAME}_nodelets PRIVATE include ${catkin_INCLUDE_DIRS})
target_link_libraries(${PROJECT_NAME}_nodelets ${PROJECT_NAME}_core ${catkin_LIBRARIES})
add_dependencies(${PROJECT_NAME}_nodelets ${catkin_EXPORTED_TARGETS})

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(${PROJECT_NAME}_core_test test/mapping_test.cpp)
  target_link_libraries(${PROJECT_NAME}_core_test ${PROJECT_NAME}_core gtest_main)
  # The failure modes found on real logs, each on a recorded piece of the log it happened on.
  catkin_add_gtest(${PROJECT_NAME}_log_test test/log_test.cpp)
  target_link_libraries(${PROJECT_NAME}_log_test ${PROJECT_NAME}_logs gtest_main)
  target_compile_definitions(${PROJECT_NAME}_log_test PRIVATE
    RUGBOT_MAPPING_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/test/data"
    RUGBOT_CONFIG="${CMAKE_CURRENT_SOURCE_DIR}/../../config/rugbot.yaml")
  # One lap of the yellow arena in the simulator: walls and pose against the world.
  find_package(rostest REQUIRED)
  add_rostest(test/slam_sim_lap.test)
endif()

install(TARGETS ${PROJECT_NAME}_core ${PROJECT_NAME}_logs ${PROJECT_NAME}_nodelets slam_offline relation_errors
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(FILES nodelet_plugins.xml DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
