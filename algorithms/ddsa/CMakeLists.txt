# DDSA: the spiral planner and the robots that follow it.
add_library(forage_algo_ddsa spiral_plan.cpp ddsa_brain.cpp ddsa.cpp)
target_link_libraries(forage_algo_ddsa PUBLIC forage_arena forage_algo_navigation)
