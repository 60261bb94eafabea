# The Groot palettes (SPEC §14), generated from the node manifest and the shipped behaviour
# library. Not part of the default build: after changing a node or a behaviour, run
#   cmake --build BUILD --target groot_templates
# and commit the two files; tests/groot checks that the committed files are up to date.
add_custom_target(groot_templates
  COMMAND swarmbt groot --palette --groot 1 -o ${CMAKE_CURRENT_SOURCE_DIR}/palette_groot1.xml
  COMMAND swarmbt groot --palette --groot 2 -o ${CMAKE_CURRENT_SOURCE_DIR}/palette_groot2.xml
  DEPENDS swarmbt
  COMMENT "Writing the Groot palettes groot_templates/palette_groot1.xml and palette_groot2.xml"
  VERBATIM)
