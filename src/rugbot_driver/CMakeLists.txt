cmake_minimum_required(VERSION 3.0.2)
project(rugbot_driver)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
add_compile_options(-Wall -Wextra)

find_package(catkin REQUIRED COMPONENTS rugbot_common
  roscpp nodelet pluginlib rugbot_msgs geometry_msgs nav_msgs sensor_msgs rosgraph_msgs tf2 tf2_ros
  visualization_msgs diagnostic_msgs)

# Simulator libraries (Debian packages: libbullet-dev, libembree-dev, libsdformat-dev,
# libassimp-dev, liburdfdom-dev).
find_package(PkgConfig REQUIRED)
pkg_check_modules(BULLET REQUIRED bullet)  # Debian's BulletConfig.cmake gives relative paths
find_package(embree 3 REQUIRED)
find_package(sdformat12 REQUIRED)
find_package(assimp REQUIRED)
find_package(Eigen3 REQUIRED)
find_package(urdfdom_headers QUIET)
find_library(URDFDOM_MODEL_LIBRARY urdfdom_model REQUIRED)
find_library(TINYXML2_LIBRARY tinyxml2 REQUIRED)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES ${PROJECT_NAME}_core ${PROJECT_NAME}_sim ${PROJECT_NAME}_cube
  CATKIN_DEPENDS rugbot_msgs
)

###########
## Build ##
###########

# ROS-free core: never sees the catkin include path (ROS headers are in /usr/include on Debian,
# so that alone does not stop a ROS include; scripts/check_core_includes.py does).
add_library(${PROJECT_NAME}_core
  src/track_drive.cpp
  src/track_odometry.cpp
  src/kinematic_base.cpp
)
target_include_directories(${PROJECT_NAME}_core PUBLIC include)

# ROS-free CubeSystem protocol (docs/cube_protocol.md): codec, serial port, pseudo-terminal.
find_package(Boost REQUIRED)  # boost/crc.hpp, header-only
add_library(${PROJECT_NAME}_cube
  src/cube/protocol.cpp
  src/cube/frame_decoder.cpp
  src/cube/serial_port.cpp
  src/cube/pseudo_terminal.cpp
  src/cube/tick_odometry.cpp
  src/cube/cube_link.cpp
  src/cube/firmware.cpp
)
target_include_directories(${PROJECT_NAME}_cube PUBLIC include)
target_include_directories(${PROJECT_NAME}_cube SYSTEM PRIVATE ${Boost_INCLUDE_DIRS})
find_package(Threads REQUIRED)
target_link_libraries(${PROJECT_NAME}_cube PUBLIC ${PROJECT_NAME}_core Threads::Threads)

# ROS-free simulator core: world loading, physics, ray-cast sensors. Bullet, Embree, sdformat
# and assimp stay behind pimpl in the .cpp files; the public headers need only Eigen.
add_library(${PROJECT_NAME}_sim
  src/sim/world_loader.cpp
  src/sim/ray_caster.cpp
  src/sim/bullet_shapes.cpp
  src/sim/bullet_ray_caster.cpp
  src/sim/physics.cpp
  src/sim/sensors.cpp
  src/sim/sensor_mounts.cpp
  src/sim/simulator.cpp
  src/sim/cube_bridge.cpp
)
target_include_directories(${PROJECT_NAME}_sim PUBLIC include ${EIGEN3_INCLUDE_DIR})
target_include_directories(${PROJECT_NAME}_sim SYSTEM PRIVATE ${BULLET_INCLUDE_DIRS})
target_link_libraries(${PROJECT_NAME}_sim PUBLIC ${PROJECT_NAME}_core ${PROJECT_NAME}_cube
  PRIVATE embree sdformat12::sdformat12 assimp ${BULLET_LIBRARIES} ${URDFDOM_MODEL_LIBRARY} ${TINYXML2_LIBRARY})

add_library(${PROJECT_NAME}_nodelets
  src/nodelets/kinematic_base_nodelet.cpp
  src/nodelets/simulator_nodelet.cpp
  src/nodelets/cube_driver_nodelet.cpp
)
target_include_directories(${PROJECT_NAME}_nodelets PRIVATE include ${catkin_INCLUDE_DIRS})
target_link_libraries(${PROJECT_NAME}_nodelets ${PROJECT_NAME}_core ${PROJECT_NAME}_sim ${PROJECT_NAME}_cube ${catkin_LIBRARIES})

# The Cube's firmware on a pseudo-terminal (ROS-free).
add_executable(cube_emulator src/cube/cube_emulator_main.cpp)
target_link_libraries(cube_emulator ${PROJECT_NAME}_cube)

# Loads a world as the simulator does and settles the robot at its start (ROS-free).
add_executable(world_check src/sim/world_check_main.cpp)
target_link_libraries(world_check ${PROJECT_NAME}_sim)
add_dependencies(${PROJECT_NAME}_nodelets ${catkin_EXPORTED_TARGETS})

#############
## Testing ##
#############

if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  catkin_add_gtest(${PROJECT_NAME}_core_test
    test/track_drive_test.cpp
    test/track_odometry_test.cpp
    test/kinematic_base_test.cpp
  )
  target_link_libraries(${PROJECT_NAME}_core_test ${PROJECT_NAME}_core gtest_main)

  catkin_add_gtest(${PROJECT_NAME}_cube_test
    test/cube/protocol_test.cpp
    test/cube/serial_port_test.cpp
    test/cube/cube_link_test.cpp
    test/cube/firmware_test.cpp
  )
  target_link_libraries(${PROJECT_NAME}_cube_test ${PROJECT_NAME}_cube gtest_main)

  catkin_add_gtest(${PROJECT_NAME}_sim_test
    test/sim/world_loader_test.cpp
    test/sim/sensors_test.cpp
    test/sim/physics_test.cpp
    test/sim/simulator_test.cpp
    test/sim/multi_robot_test.cpp
    WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/test/sim)
  target_compile_definitions(${PROJECT_NAME}_sim_test PRIVATE
    RUGBOT_WORLDS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../../worlds"
    RUGBOT_URDF="${CMAKE_CURRENT_SOURCE_DIR}/../../urdf/rugbot.urdf"
    SIM_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/test/sim/data")
  target_link_libraries(${PROJECT_NAME}_sim_test ${PROJECT_NAME}_sim gtest_main)

  add_rostest(test/simulator.test)
  add_rostest(test/cube_driver.test)
  add_rostest(test/cube_driver_frozen_clock.test)
  add_rostest(test/cube_hil.test)
  add_rostest_gtest(${PROJECT_NAME}_kinematic_base_rostest test/kinematic_base.test
    test/kinematic_base_rostest.cpp)
  target_include_directories(${PROJECT_NAME}_kinematic_base_rostest PRIVATE ${catkin_INCLUDE_DIRS})
  target_link_libraries(${PROJECT_NAME}_kinematic_base_rostest ${catkin_LIBRARIES})
  add_dependencies(${PROJECT_NAME}_kinematic_base_rostest ${catkin_EXPORTED_TARGETS})
endif()

#############
## Install ##
#############

install(TARGETS ${PROJECT_NAME}_core ${PROJECT_NAME}_sim ${PROJECT_NAME}_cube ${PROJECT_NAME}_nodelets cube_emulator world_check
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION}
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(FILES nodelet_plugins.xml DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
