# The `swarmbt` command-line program. Each subcommand is one app/cmd_*.cpp that registers itself.
file(GLOB SWARMBT_COMMANDS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cmd_*.cpp)
add_executable(swarmbt main.cpp common.cpp limit_options.cpp mpi_launch.cpp number_options.cpp robustness_table.cpp run_progress.cpp
               robustness_values.cpp simulator_fitness.cpp ${SWARMBT_COMMANDS})
# The MPI evaluation farm (docs/cluster.md), when an MPI is found; everything else works without.
if(SWARMBT_MPI)
  target_sources(swarmbt PRIVATE mpi_farm.cpp evaluation_bytes.cpp)
  target_compile_definitions(swarmbt PRIVATE SWARMBT_WITH_MPI)
  target_link_libraries(swarmbt PRIVATE MPI::MPI_CXX)
endif()
target_link_libraries(swarmbt PRIVATE swarmbt_xml swarmbt_nodes swarmbt_bt CLI11::CLI11 Threads::Threads)
foreach(lib swarmbt_sim swarmbt_gp swarmbt_viz)
  if(TARGET ${lib})
    target_link_libraries(swarmbt PRIVATE ${lib})
  endif()
endforeach()
