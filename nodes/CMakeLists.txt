# Execution nodes (SPEC §5), argument types (§3.1), the robot blackboard (§4) and the node
# manifest that the parser, the GP and the Groot export all read.
add_library(swarmbt_nodes actions.cpp arg_types.cpp conditions.cpp manifest.cpp robot_blackboard.cpp robot_io.cpp
            ${CMAKE_CURRENT_BINARY_DIR}/behaviours_embedded.cpp)
target_link_libraries(swarmbt_nodes PUBLIC swarmbt_bt)
swarmbt_public(swarmbt_nodes nodes arg_types.h manifest.h robot_blackboard.h robot_io.h)

# The shipped behaviour library (behaviours.xml) is compiled in, so the program works from any
# directory; changing the file re-runs the configure step.
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS behaviours.xml)
file(READ behaviours.xml SWARMBT_BEHAVIOURS_XML)
configure_file(behaviours_embedded.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/behaviours_embedded.cpp @ONLY)
