cmake_minimum_required(VERSION 3.25)
project(swarmbt VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
# -Wrestrict: g++ 12 false positives inside std::string (GCC bug 105329).
add_compile_options(-Wall -Wextra -Wpedantic)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  add_compile_options(-Wno-restrict)
endif()

option(SWARMBT_TESTS "Build the unit tests" ON)
option(SWARMBT_BENCH "Build the Google Benchmark programs" ON)
# Sanitizer and fuzzing builds (docs/reliability.md, .ci/sanitize): e.g.
#   -DSWARMBT_SANITIZE=address,undefined,float-cast-overflow -DSWARMBT_FUZZ=ON  (clang)
#   -DSWARMBT_SANITIZE=thread
set(SWARMBT_SANITIZE "" CACHE STRING "Comma-separated -fsanitize= list for the whole build (empty: none)")
option(SWARMBT_FUZZ "Build the libFuzzer targets of fuzz/ (clang; instruments the whole build)" OFF)
if(SWARMBT_SANITIZE)
  add_compile_options(-fsanitize=${SWARMBT_SANITIZE} -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=${SWARMBT_SANITIZE})
endif()
if(SWARMBT_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

find_package(tinyxml2 REQUIRED)
find_package(box2d REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Threads REQUIRED)
# Optional: an MPI (Debian: libopenmpi-dev openmpi-bin) gives `mpirun -n K swarmbt evolve`.
find_package(MPI COMPONENTS CXX QUIET)
option(SWARMBT_WITH_MPI "Build the MPI evaluation farm when an MPI is found" ON)
set(SWARMBT_MPI OFF)
if(SWARMBT_WITH_MPI AND MPI_CXX_FOUND)
  set(SWARMBT_MPI ON)
endif()
message(STATUS "swarmbt: MPI evaluation farm ${SWARMBT_MPI}")

include(cmake/install.cmake)  # swarmbt_public(): the installed targets and headers

# One library per top-level folder; the link graph enforces the dependency direction
# bt <- nodes <- xml <- gp, and bt/nodes <- sim.
add_subdirectory(bt)
add_subdirectory(nodes)
add_subdirectory(xml)
add_subdirectory(sim)
add_subdirectory(gp)
add_subdirectory(viz)
add_subdirectory(app)
add_subdirectory(groot_templates)
add_subdirectory(fuzz)
swarmbt_install_package()

if(SWARMBT_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(SWARMBT_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
