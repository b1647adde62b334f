cmake_minimum_required(VERSION 3.0.2)
project(rugbot_common)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
add_compile_options(-Wall -Wextra)

find_package(catkin REQUIRED COMPONENTS rosconsole)

# Header only.
catkin_package(
  INCLUDE_DIRS include
  CATKIN_DEPENDS rosconsole
)

if(CATKIN_ENABLE_TESTING)
  find_package(roscpp REQUIRED)
  catkin_add_gtest(${PROJECT_NAME}_test test/guarded_callback_test.cpp)
  target_include_directories(${PROJECT_NAME}_test PRIVATE include ${catkin_INCLUDE_DIRS} ${roscpp_INCLUDE_DIRS})
  target_link_libraries(${PROJECT_NAME}_test ${catkin_LIBRARIES} ${roscpp_LIBRARIES} gtest_main)
endif()

install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
