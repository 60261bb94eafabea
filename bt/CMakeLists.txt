# Behaviour-tree runtime: statuses, control nodes, tree, typed blackboard. Standard library
# only, plus the header-only nlohmann-json behind bt/json.h (the one JSON reader and writer).
add_library(swarmbt_bt blackboard.cpp composite.cpp decorators.cpp diagnostic.cpp file_io.cpp json.cpp xml_escape.cpp)
target_include_directories(swarmbt_bt PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(swarmbt_bt PUBLIC nlohmann_json::nlohmann_json)
