# XML: read compact and explicit BehaviorTree.CPP-style files, check and build executable
# trees, write canonical compact XML, expand behaviours. Diagnostics name file, line and path.
add_library(swarmbt_xml behaviour_library.cpp builder.cpp element_path.cpp expand.cpp inlined_size.cpp suggestion.cpp tree_document.cpp
            tree_index.cpp
            reading_options.cpp values.cpp writer.cpp xml_errors.cpp controller.cpp
            groot_export.cpp groot_import.cpp groot_names.cpp groot_ports.cpp
            tree_outline.cpp groot2_log_xml.cpp)
target_link_libraries(swarmbt_xml PUBLIC swarmbt_nodes tinyxml2::tinyxml2)
swarmbt_public(swarmbt_xml xml behaviour_library.h builder.h controller.h expand.h groot_export.h groot_import.h reading_options.h
               groot_names.h tree_document.h writer.h)
