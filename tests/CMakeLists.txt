# One GoogleTest program per module: tests/<module>/*.cpp -> swarmbt_test_<module>.
# Tests find fixtures through SWARMBT_SOURCE_DIR (tests/data/, examples/) and the built
# command-line program through SWARMBT_EXE.
include(GoogleTest)
set(SWARMBT_TEST_MODULES bt nodes xml groot sim gp viz app api fuzz docs CACHE STRING
    "Test programs to build (a sanitizer build may take only some)")
set(SWARMBT_TEST_SOURCES "" CACHE STRING
    "A regular expression: build only the test sources whose paths match it (empty: all; the TSan build takes a few)")
if(SWARMBT_MPI)
  list(APPEND SWARMBT_TEST_MODULES mpi)  # `mpirun -n 3 swarmbt evolve`: built only with MPI
endif()
foreach(module ${SWARMBT_TEST_MODULES})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/*.cpp)
  if(SWARMBT_TEST_SOURCES)
    list(FILTER sources INCLUDE REGEX "${SWARMBT_TEST_SOURCES}")
  endif()
  if(NOT sources)
    continue()
  endif()
  set(target swarmbt_test_${module})
  add_executable(${target} ${sources})
  target_link_libraries(${target} PRIVATE GTest::gtest GTest::gtest_main GTest::gmock Threads::Threads)
  foreach(lib swarmbt_bt swarmbt_nodes swarmbt_xml swarmbt_sim swarmbt_gp swarmbt_viz swarmbt_fuzz_checks)
    if(TARGET ${lib})
      target_link_libraries(${target} PRIVATE ${lib})
    endif()
  endforeach()
  target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(${target} PRIVATE SWARMBT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                               SWARMBT_EXE="$<TARGET_FILE:swarmbt>")
  add_dependencies(${target} swarmbt)
  if(module STREQUAL "mpi")
    target_compile_definitions(${target} PRIVATE SWARMBT_MPIRUN="${MPIEXEC_EXECUTABLE}")
  endif()
  gtest_discover_tests(${target} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endforeach()

# tests/api checks that the installed headers (swarmbt_public() in cmake/install.cmake) include
# no internal header.
if(TARGET swarmbt_test_api)
  get_property(public_headers GLOBAL PROPERTY SWARMBT_PUBLIC_HEADERS)
  string(JOIN "," public_headers_text ${public_headers})
  target_compile_definitions(swarmbt_test_api PRIVATE SWARMBT_PUBLIC_HEADERS="${public_headers_text}")
endif()

# tests/fuzz also runs the command-line fuzz target's seeds, through the whole program.
if(TARGET swarmbt_test_fuzz)
  target_link_libraries(swarmbt_test_fuzz PRIVATE swarmbt_cli_checks)
endif()

# tests/docs: every command shown in README.md and docs/*.md runs (docs_commands.py says how),
# and every link between them resolves (docs_links.py).
if("docs" IN_LIST SWARMBT_TEST_MODULES)
  find_package(Python3 REQUIRED COMPONENTS Interpreter)
  add_test(NAME DocsCommands.EveryShownCommandRuns
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/docs/docs_commands.py ${PROJECT_SOURCE_DIR}
                   $<TARGET_FILE:swarmbt>)
  set_tests_properties(DocsCommands.EveryShownCommandRuns PROPERTIES TIMEOUT 900)
  add_test(NAME DocsLinks.EveryLinkResolves
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/docs/docs_links.py ${PROJECT_SOURCE_DIR})
endif()
