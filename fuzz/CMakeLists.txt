# Fuzzing (docs/reliability.md). fuzz_checks: each reader with the properties every input
# must keep; the normal test suite (tests/fuzz/) runs the seed corpus and every regression
# input through it. With SWARMBT_FUZZ=ON (clang, -fsanitize=fuzzer-no-link on the whole
# build) one libFuzzer program per reader is built: fuzz_tree, fuzz_library, fuzz_scenario,
# fuzz_config, fuzz_trace, and fuzz_generator (the scenario generators, from structured bytes).
add_library(swarmbt_fuzz_checks STATIC fuzz_checks.cpp)
target_link_libraries(swarmbt_fuzz_checks PUBLIC swarmbt_xml swarmbt_sim swarmbt_gp swarmbt_viz)
target_include_directories(swarmbt_fuzz_checks PUBLIC ${PROJECT_SOURCE_DIR})

if(SWARMBT_FUZZ)
  foreach(target tree library scenario config trace generator)
    add_executable(fuzz_${target} ${target}_fuzzer.cpp)
    target_link_libraries(fuzz_${target} PRIVATE swarmbt_fuzz_checks)
    target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  endforeach()
endif()
