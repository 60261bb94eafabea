# What `cmake --install` puts under the prefix (docs/library.md):
#   include/swarmbt/{bt,nodes,xml,sim,gp}/*.h   the public headers (include them as "xml/controller.h")
#   lib/libswarmbt_*.a                          the libraries
#   lib/cmake/swarmbt/swarmbtConfig.cmake       find_package(swarmbt) with targets swarmbt::bt ... swarmbt::gp
#   share/swarmbt/behaviours.xml                the behaviour library (also compiled into swarmbt::nodes)
#   share/swarmbt/groot/palette_groot{1,2}.xml  the Groot palettes
#   bin/swarmbt                                 the command-line program
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(SWARMBT_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/swarmbt)

# swarmbt_public(TARGET NAME HEADER...): TARGET becomes swarmbt::NAME (in this build too) and
# installs with the listed headers of its folder, the library's public API. Headers not listed
# are internal: they are not installed, and no public header may include them
# (tests/api checks it).
function(swarmbt_public target name)
  add_library(swarmbt::${name} ALIAS ${target})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${name})
  target_include_directories(${target} PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
                                              $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/swarmbt>)
  install(TARGETS ${target} EXPORT swarmbtTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
          LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  install(FILES ${ARGN} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/swarmbt/${name})
  foreach(header ${ARGN})
    set_property(GLOBAL APPEND PROPERTY SWARMBT_PUBLIC_HEADERS ${name}/${header})
  endforeach()
endfunction()

function(swarmbt_install_package)
  install(EXPORT swarmbtTargets NAMESPACE swarmbt:: DESTINATION ${SWARMBT_INSTALL_CMAKEDIR})
  configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/swarmbtConfig.cmake.in
                                ${PROJECT_BINARY_DIR}/swarmbtConfig.cmake
                                INSTALL_DESTINATION ${SWARMBT_INSTALL_CMAKEDIR}
                                PATH_VARS CMAKE_INSTALL_DATADIR)
  write_basic_package_version_file(${PROJECT_BINARY_DIR}/swarmbtConfigVersion.cmake
                                   COMPATIBILITY SameMinorVersion)
  install(FILES ${PROJECT_BINARY_DIR}/swarmbtConfig.cmake ${PROJECT_BINARY_DIR}/swarmbtConfigVersion.cmake
          DESTINATION ${SWARMBT_INSTALL_CMAKEDIR})
  install(FILES ${PROJECT_SOURCE_DIR}/nodes/behaviours.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/swarmbt)
  install(FILES ${PROJECT_SOURCE_DIR}/groot_templates/palette_groot1.xml
                ${PROJECT_SOURCE_DIR}/groot_templates/palette_groot2.xml
          DESTINATION ${CMAKE_INSTALL_DATADIR}/swarmbt/groot)
  install(TARGETS swarmbt RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endfunction()
