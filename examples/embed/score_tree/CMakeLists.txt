# Scores a tree with swarmbt's simulator, and optionally evolves it further, from an installed
# swarmbt (docs/library.md):
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=/where/swarmbt/is/installed && cmake --build build
#   ./build/score_tree TREE [--runs K] [--scenario FILE] [--evolve DIR]
cmake_minimum_required(VERSION 3.25)
project(swarmbt_score_tree LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(swarmbt 0.1 REQUIRED)

add_executable(score_tree main.cpp)
target_link_libraries(score_tree PRIVATE swarmbt::sim swarmbt::gp swarmbt::xml)
