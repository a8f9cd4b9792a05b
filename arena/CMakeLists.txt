# The simulation core: no file formats (those are forage_arena_io, in io/).
file(GLOB arena_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(forage_arena ${arena_sources})
target_include_directories(forage_arena PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(forage_arena PUBLIC forage_common box2d::box2d Eigen3::Eigen PRIVATE hwy::hwy)

add_subdirectory(io)
