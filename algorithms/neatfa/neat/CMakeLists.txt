# NEAT (Stanley & Miikkulainen 2002) as a standalone library: it knows nothing about foraging.
# tasks/ holds the paper's benchmarks (XOR, double pole balancing) shared by tests and the CLI.
file(GLOB neat_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/tasks/*.cpp)
add_library(forage_neat ${neat_sources})
target_include_directories(forage_neat PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(forage_neat PUBLIC forage_common Eigen3::Eigen nlohmann_json::nlohmann_json
  tomlplusplus::tomlplusplus fmt::fmt PRIVATE hwy::hwy)
