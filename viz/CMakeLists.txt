# Views of a run: the trace reader, the replay page, still frames, fitness and robustness plots.
# Depends on swarmbt_bt and the standard library only.
add_library(swarmbt_viz fitness_plot.cpp plot_ticks.cpp png_export.cpp replay.cpp robustness_plot.cpp scene_svg.cpp
            svg_text.cpp trace.cpp
            ${CMAKE_CURRENT_BINARY_DIR}/replay_template_embedded.cpp)
target_link_libraries(swarmbt_viz PUBLIC swarmbt_bt)

# The replay page's template is compiled in; changing it re-runs the configure step.
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS replay_template.html)
file(READ replay_template.html SWARMBT_REPLAY_TEMPLATE)
configure_file(replay_template_embedded.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/replay_template_embedded.cpp @ONLY)
