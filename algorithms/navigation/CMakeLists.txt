#Waypoint navigation for localised robots, shared by CPFA, DDSA and the random walk.
add_library(forage_algo_navigation navigation.cpp)
    target_link_libraries(forage_algo_navigation PUBLIC forage_arena)
