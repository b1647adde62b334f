cmake_minimum_required(VERSION 3.0.2)
project(rugbot_driver)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
add_compile_options(-Wall -Wextra)

find_package(catkin REQUIRED COMPONENTS
  roscpp nodelet pluginlib rugbot_msgs geometry_msgs nav_msgs sensor_msgs rosgraph_msgs tf2 tf2_ros)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES ${PROJECT_NAME}_core
  CATKIN_DEPENDS rugbot_msgs
)

###########
## Build ##
###########

# ROS-free core: never sees the catkin include path, so a stray ROS include fails to compile.
add_library(${PROJECT_NAME}_core
  src/track_drive.cpp
  src/kinematic_base.cpp
)
target_include_directories(${PROJECT_NAME}_core PUBLIC include)

add_library(${PROJECT_NAME}_nodelets
  src/nodelets/kinematic_base_nodelet.cpp
)
target_include_directories(${PROJECT_NAME}_nodelets PRIVATE include ${catkin_INCLUDE_DIRS})
target_link_libraries(${PROJECT_NAME}_nodelets ${PROJECT_NAME}_core ${catkin_LIBRARIES})
add_dependencies(${PROJECT_NAME}_nodelets ${catkin_EXPORTED_TARGETS})

#############
## Testing ##
#############

if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  catkin_add_gtest(${PROJECT_NAME}_core_test
    test/track_drive_test.cpp
    test/kinematic_base_test.cpp
  )
  target_link_libraries(${PROJECT_NAME}_core_test ${PROJECT_NAME}_core gtest_main)

  add_rostest_gtest(${PROJECT_NAME}_kinematic_base_rostest test/kinematic_base.test
    test/kinematic_base_rostest.cpp)
  target_include_directories(${PROJECT_NAME}_kinematic_base_rostest PRIVATE ${catkin_INCLUDE_DIRS})
  target_link_libraries(${PROJECT_NAME}_kinematic_base_rostest ${catkin_LIBRARIES})
  add_dependencies(${PROJECT_NAME}_kinematic_base_rostest ${catkin_EXPORTED_TARGETS})
endif()

#############
## Install ##
#############

install(TARGETS ${PROJECT_NAME}_core ${PROJECT_NAME}_nodelets
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(FILES nodelet_plugins.xml DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
