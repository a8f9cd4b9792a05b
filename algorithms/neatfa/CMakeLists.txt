add_subdirectory(neat)
# Placeholder until the NeatFA controller lands: algorithms/CMakeLists.txt links every
# algorithm folder's forage_algo_<folder>.
add_library(forage_algo_neatfa INTERFACE)
target_link_libraries(forage_algo_neatfa INTERFACE forage_neat)
