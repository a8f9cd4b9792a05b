# The experiment runner (experiments/runner) and the command line: each subcommand lives in its
# own cli/cmd_*.cpp and is listed in cli/commands.cpp.
add_library(forage_experiments runner/experiment_spec.cpp runner/experiment_inputs.cpp
  runner/experiment_runner.cpp runner/trial_statistics.cpp)
target_include_directories(forage_experiments PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(forage_experiments PUBLIC forage_algorithms forage_arena_io forage_common
  nlohmann_json::nlohmann_json)
target_compile_definitions(forage_experiments PRIVATE FORAGE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

file(GLOB cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
add_library(forage_cli_lib ${cli_sources})
target_include_directories(forage_cli_lib PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(forage_cli_lib PUBLIC forage_experiments forage_algorithms forage_common CLI11::CLI11
  nlohmann_json::nlohmann_json)
target_compile_definitions(forage_cli_lib PRIVATE FORAGE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# `forage view` serves the viewer from the source tree (--viewer-dir overrides it).
target_compile_definitions(forage_cli_lib PRIVATE FORAGE_VIEWER_DIR="${PROJECT_SOURCE_DIR}/viewer")
add_executable(forage main.cpp)
target_link_libraries(forage PRIVATE forage_cli_lib)
