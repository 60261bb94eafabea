# Behaviour-tree runtime: statuses, control nodes, tree, typed blackboard. Standard library only.
add_library(swarmbt_bt blackboard.cpp composite.cpp decorators.cpp diagnostic.cpp file_io.cpp xml_escape.cpp)
target_include_directories(swarmbt_bt PUBLIC ${PROJECT_SOURCE_DIR})
