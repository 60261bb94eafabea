# Behaviour-tree runtime: statuses, control nodes, tree, typed blackboard. Standard library
# only, plus the header-only nlohmann-json behind bt/json.h (the one JSON reader and writer).
add_library(swarmbt_bt blackboard.cpp composite.cpp decorators.cpp diagnostic.cpp diagnostic_cap.cpp file_io.cpp json.cpp
            limits.cpp number_reader.cpp xml_escape.cpp xml_prescan.cpp
            status_probe.cpp status_tracker.cpp tree_outline.cpp flatbuffer.cpp groot1_log.cpp groot2_log.cpp)
target_link_libraries(swarmbt_bt PUBLIC nlohmann_json::nlohmann_json)
swarmbt_public(swarmbt_bt bt arena_allocator.h blackboard.h diagnostic.h diagnostic_cap.h file_io.h json.h limits.h node.h number_reader.h random.h
               status.h tree.h vec2.h)
