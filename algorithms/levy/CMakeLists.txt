# The Levy-walk forager (a baseline of the swarm-foraging literature) and its trainer.
add_library(forage_algo_levy levy.cpp levy_params.cpp)
target_link_libraries(forage_algo_levy PUBLIC forage_arena forage_algo_navigation
  forage_algo_training)
