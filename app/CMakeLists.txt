# The `swarmbt` command-line program. Each subcommand is one app/cmd_*.cpp that registers itself.
file(GLOB SWARMBT_COMMANDS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cmd_*.cpp)
add_executable(swarmbt main.cpp common.cpp limit_options.cpp number_options.cpp ${SWARMBT_COMMANDS})
target_link_libraries(swarmbt PRIVATE swarmbt_xml swarmbt_nodes swarmbt_bt CLI11::CLI11 Threads::Threads)
foreach(lib swarmbt_sim swarmbt_gp swarmbt_viz)
  if(TARGET ${lib})
    target_link_libraries(swarmbt PRIVATE ${lib})
  endif()
endforeach()
