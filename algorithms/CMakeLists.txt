# Every folder below with a CMakeLists.txt is an algorithm; it defines the library
# forage_algo_<folder>. registry.cpp has the one registration line per algorithm.
add_library(forage_algorithms registry.cpp)
target_link_libraries(forage_algorithms PUBLIC forage_arena)
file(GLOB algorithm_dirs LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir ${algorithm_dirs})
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt)
    get_filename_component(name ${dir} NAME)
    add_subdirectory(${name})
    target_link_libraries(forage_algorithms PUBLIC forage_algo_${name})
  endif()
endforeach()
