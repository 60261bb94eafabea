# Fuzzing (docs/reliability.md). fuzz_checks: each reader with the properties every input
# must keep; the normal test suite (tests/fuzz/) runs the seed corpus and every regression
# input through it. With SWARMBT_FUZZ=ON (clang, -fsanitize=fuzzer-no-link on the whole
# build) one libFuzzer program per reader is built: fuzz_tree, fuzz_library, fuzz_scenario,
# fuzz_config, fuzz_trace, fuzz_generator (the scenario generators, from structured bytes), and
# fuzz_cli (the whole program, app/program.h, from argument vectors).
add_library(swarmbt_fuzz_checks STATIC fuzz_checks.cpp)
target_link_libraries(swarmbt_fuzz_checks PUBLIC swarmbt_xml swarmbt_sim swarmbt_gp swarmbt_viz)
target_include_directories(swarmbt_fuzz_checks PUBLIC ${PROJECT_SOURCE_DIR})

# The command line's check, apart: it takes the whole program (swarmbt_app, linked whole for
# its self-registering commands) and copies examples and fixtures from the source tree.
add_library(swarmbt_cli_checks STATIC cli_arguments.cpp cli_sandbox.cpp cli_checks.cpp)
target_link_libraries(swarmbt_cli_checks PUBLIC swarmbt_fuzz_checks "$<LINK_LIBRARY:WHOLE_ARCHIVE,swarmbt_app>"
                      PRIVATE tinyxml2::tinyxml2)
target_compile_definitions(swarmbt_cli_checks PRIVATE SWARMBT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

if(SWARMBT_FUZZ)
  foreach(target tree library scenario config trace generator cli)
    add_executable(fuzz_${target} ${target}_fuzzer.cpp)
    target_link_libraries(fuzz_${target} PRIVATE swarmbt_fuzz_checks)
    target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  endforeach()
  target_link_libraries(fuzz_cli PRIVATE swarmbt_cli_checks)
endif()
