# The command line. Each subcommand lives in its own cmd_*.cpp and is listed in commands.cpp.
file(GLOB cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
add_library(forage_cli_lib ${cli_sources})
target_include_directories(forage_cli_lib PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(forage_cli_lib PUBLIC forage_algorithms forage_common CLI11::CLI11
  nlohmann_json::nlohmann_json)
# `forage view` serves the viewer from the source tree (--viewer-dir overrides it).
target_compile_definitions(forage_cli_lib PRIVATE FORAGE_VIEWER_DIR="${PROJECT_SOURCE_DIR}/viewer")
add_executable(forage main.cpp)
target_link_libraries(forage PRIVATE forage_cli_lib)
