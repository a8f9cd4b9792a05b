# One GoogleTest executable per component: tests/test_<component>.cpp. The NEAT library's tests
# (test_neat*.cpp) link NEAT alone, which keeps it independent of the foraging code.
include(GoogleTest)
file(GLOB test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
foreach(src ${test_sources})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  if(name MATCHES "^test_neat($|_)")
    target_link_libraries(${name} PRIVATE forage_neat GTest::gtest_main)
  else()
    target_link_libraries(${name} PRIVATE forage_cli_lib GTest::gtest_main)
    add_dependencies(${name} forage)
  endif()
  target_compile_definitions(${name} PRIVATE
    FORAGE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    FORAGE_BINARY="$<TARGET_FILE:forage>"
    FORAGE_MPIEXEC="${MPIEXEC_EXECUTABLE}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900)
endforeach()

# The replay viewer in a real browser (tests/browser/run.sh): Debian's chromium driven by
# playwright-core. Skipped (exit 77) only where chromium cannot be installed.
add_test(NAME viewer_browser
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/browser/run.sh $<TARGET_FILE:forage>
          ${CMAKE_CURRENT_BINARY_DIR}/browser)
set_tests_properties(viewer_browser PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 900 LABELS browser)
