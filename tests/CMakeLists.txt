# One GoogleTest executable per component, laid out like the sources: tests/<layer>/test_<x>.cpp.
# Each layer's tests link that layer alone, so a test of the arena cannot reach an algorithm
# and NEAT's tests cannot reach foraging:
#   neat/        forage_neat (the NEAT library)
#   arena/       forage_arena and its files (forage_arena_io)
#   algorithms/  forage_algorithms (every registered algorithm and the trainers)
#   experiments/ forage_cli_lib (the experiment runner and the command line)
# Tests of any layer but NEAT may also run the built `forage` binary (tests/test_helpers.hpp).
include(GoogleTest)

set(layer_libraries_neat forage_neat)
set(layer_libraries_arena forage_arena forage_arena_io)
set(layer_libraries_algorithms forage_algorithms)
set(layer_libraries_experiments forage_cli_lib)

# Each build tree's tests keep their scratch files (GoogleTest's TempDir()) in a folder of their
# own, not in /tmp: two test runs on one machine (two clones, two presets) would otherwise write
# the same folders at once.
set(test_scratch ${CMAKE_CURRENT_BINARY_DIR}/scratch)
file(MAKE_DIRECTORY ${test_scratch})

foreach(layer neat arena algorithms experiments)
  file(GLOB test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/test_*.cpp)
  foreach(src ${test_sources})
    get_filename_component(name ${src} NAME_WE)
    add_executable(${name} ${src})
    target_link_libraries(${name} PRIVATE ${layer_libraries_${layer}} GTest::gtest_main)
    target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
    if(NOT layer STREQUAL "neat")
      add_dependencies(${name} forage)
    endif()
    target_compile_definitions(${name} PRIVATE
      FORAGE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
      FORAGE_BINARY="$<TARGET_FILE:forage>"
      FORAGE_MPIEXEC="${MPIEXEC_EXECUTABLE}")
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900 LABELS ${layer}
      ENVIRONMENT "TEST_TMPDIR=${test_scratch}")
  endforeach()
endforeach()

# The replay viewer in a real browser (tests/browser/run.sh): Debian's chromium driven by
# playwright-core. Skipped (exit 77) only where chromium cannot be installed.
add_test(NAME viewer_browser
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/browser/run.sh $<TARGET_FILE:forage>
          ${CMAKE_CURRENT_BINARY_DIR}/browser)
set_tests_properties(viewer_browser PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 900 LABELS browser)
