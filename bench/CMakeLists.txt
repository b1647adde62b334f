cmake_minimum_required(VERSION 3.0.2)
project(rugbot_bench)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
add_compile_options(-Wall -Wextra)

find_package(catkin REQUIRED COMPONENTS rugbot_driver rugbot_perception rugbot_victims rugbot_autonomy nav_msgs std_srvs roscpp nodelet sensor_msgs rugbot_msgs tf2_ros rugbot_mapping rosbag)
find_package(Eigen3 REQUIRED)
catkin_package()

# Benchmarks link the ROS-free cores only.
add_executable(sim_bench src/sim_bench.cpp)
target_include_directories(sim_bench PRIVATE ${catkin_INCLUDE_DIRS} ${EIGEN3_INCLUDE_DIR})
target_link_libraries(sim_bench ${catkin_LIBRARIES})
target_compile_definitions(sim_bench PRIVATE
  RUGBOT_WORLDS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../worlds"
  RUGBOT_URDF="${CMAKE_CURRENT_SOURCE_DIR}/../urdf/rugbot.urdf")

add_executable(situation_bench src/situation_bench.cpp)
target_include_directories(situation_bench PRIVATE ${catkin_INCLUDE_DIRS})
target_link_libraries(situation_bench ${catkin_LIBRARIES})

add_executable(situation_latency src/situation_latency.cpp)
target_include_directories(situation_latency PRIVATE ${catkin_INCLUDE_DIRS})
target_link_libraries(situation_latency ${catkin_LIBRARIES})
add_dependencies(situation_latency ${catkin_EXPORTED_TARGETS})

add_executable(autonomy_latency src/autonomy_latency.cpp)
target_include_directories(autonomy_latency PRIVATE ${catkin_INCLUDE_DIRS})
target_link_libraries(autonomy_latency ${catkin_LIBRARIES})
add_dependencies(autonomy_latency ${catkin_EXPORTED_TARGETS})

find_package(OpenCV REQUIRED COMPONENTS core imgproc video)
add_executable(motion_bench src/motion_bench.cpp)
target_include_directories(motion_bench PRIVATE ${catkin_INCLUDE_DIRS} ${OpenCV_INCLUDE_DIRS})
target_link_libraries(motion_bench ${catkin_LIBRARIES} ${OpenCV_LIBS})

find_package(PCL REQUIRED COMPONENTS common filters)
add_executable(octomap_bench src/octomap_bench.cpp)
target_include_directories(octomap_bench PRIVATE ${catkin_INCLUDE_DIRS} ${EIGEN3_INCLUDE_DIR} ${PCL_INCLUDE_DIRS})
target_link_libraries(octomap_bench ${catkin_LIBRARIES} ${PCL_LIBRARIES})
target_compile_definitions(octomap_bench PRIVATE
  RUGBOT_WORLDS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../worlds"
  RUGBOT_URDF="${CMAKE_CURRENT_SOURCE_DIR}/../urdf/rugbot.urdf")

# The SLAM on every log against Cartographer's figures and MRPT's ICP-SLAM (libmrpt-slam-dev).
find_package(mrpt-slam REQUIRED)
add_executable(slam_bench src/slam_bench.cpp)
target_include_directories(slam_bench PRIVATE ${catkin_INCLUDE_DIRS})
target_link_libraries(slam_bench ${catkin_LIBRARIES} mrpt::slam)

# The loop closer's correlative search by branch and bound against the exhaustive one, on a real log.
add_executable(correlative_search_bench src/correlative_search_bench.cpp)
target_include_directories(correlative_search_bench PRIVATE ${catkin_INCLUDE_DIRS})
target_link_libraries(correlative_search_bench ${catkin_LIBRARIES})
