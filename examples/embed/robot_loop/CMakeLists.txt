# A robot-style control loop that uses an installed swarmbt (docs/library.md):
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=/where/swarmbt/is/installed && cmake --build build
#   ./build/robot_loop [TREE]
cmake_minimum_required(VERSION 3.25)
project(swarmbt_robot_loop LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(swarmbt 0.1 REQUIRED)

add_executable(robot_loop main.cpp)
# swarmbt::xml reads and builds trees; it brings swarmbt::nodes and swarmbt::bt with it.
target_link_libraries(robot_loop PRIVATE swarmbt::xml)
target_compile_definitions(robot_loop PRIVATE ROBOT_LOOP_TREE="${CMAKE_CURRENT_SOURCE_DIR}/evolved.xml")
