# CPFA (SPEC 3): the controller, its parameter files, and its trainer (the shared tuners).
file(GLOB cpfa_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(forage_algo_cpfa ${cpfa_sources})
target_link_libraries(forage_algo_cpfa PUBLIC forage_arena forage_algo_navigation
  forage_algo_training)
# The shipped parameter sets are read from the source tree: a build from a clean clone finds
# them without an install step.
target_compile_definitions(forage_algo_cpfa PRIVATE
  FORAGE_CPFA_PRESET_DIR="${CMAKE_CURRENT_SOURCE_DIR}/presets")

# Counts pheromone and site-fidelity use per trial (results/cpfa/behaviour.md).
add_executable(cpfa_usage tools/cpfa_usage.cpp)
target_link_libraries(cpfa_usage PRIVATE forage_algo_cpfa CLI11::CLI11)
