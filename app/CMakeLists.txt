# The `swarmbt` command-line program. Each subcommand is one app/cmd_*.cpp that registers itself.
# Everything but main.cpp is the library swarmbt_app (the program as a function, app/program.h),
# which the command-line fuzz target (fuzz/) links too. The commands register themselves at
# static initialisation and nothing refers to them, so it is linked whole (WHOLE_ARCHIVE):
# otherwise the linker would leave them out.
file(GLOB SWARMBT_COMMANDS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cmd_*.cpp)
add_library(swarmbt_app STATIC program.cpp cli_messages.cpp command.cpp common.cpp limit_options.cpp mpi_launch.cpp
            number_options.cpp reading_option.cpp robustness_table.cpp run_progress.cpp robustness_values.cpp simulator_fitness.cpp
            ${SWARMBT_COMMANDS})
# The MPI evaluation farm (docs/cluster.md), when an MPI is found; everything else works without.
if(SWARMBT_MPI)
  target_sources(swarmbt_app PRIVATE mpi_farm.cpp evaluation_bytes.cpp)
  target_compile_definitions(swarmbt_app PRIVATE SWARMBT_WITH_MPI)
  target_link_libraries(swarmbt_app PUBLIC MPI::MPI_CXX)
endif()
target_link_libraries(swarmbt_app PUBLIC swarmbt_xml swarmbt_nodes swarmbt_bt CLI11::CLI11 Threads::Threads)
foreach(lib swarmbt_sim swarmbt_gp swarmbt_viz)
  if(TARGET ${lib})
    target_link_libraries(swarmbt_app PUBLIC ${lib})
  endif()
endforeach()

add_executable(swarmbt main.cpp)
target_link_libraries(swarmbt PRIVATE "$<LINK_LIBRARY:WHOLE_ARCHIVE,swarmbt_app>")
