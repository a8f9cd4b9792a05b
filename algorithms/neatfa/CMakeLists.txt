add_subdirectory(neat)
add_library(forage_algo_neatfa
  neatfa.cpp
  neatfa_evolution.cpp
  neatfa_trainer.cpp
  synthetic_genome.cpp
)
target_link_libraries(forage_algo_neatfa PUBLIC forage_arena forage_neat forage_algo_training)
# The default genome (the committed general controller) is found in the source tree.
target_compile_definitions(forage_algo_neatfa PRIVATE FORAGE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
