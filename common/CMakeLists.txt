add_library(forage_common
  atomic_file.cpp
  json_fields.cpp
  evaluation.cpp
  hypothesis_tests.cpp
  interrupt.cpp
  line_file.cpp
  mpi_launch.cpp
  parallel.cpp
  portable_math_lanes.cpp
  progress.cpp
  settings.cpp
  simd.cpp
  toml_reader.cpp
)
target_include_directories(forage_common PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(forage_common PUBLIC fmt::fmt tomlplusplus::tomlplusplus Threads::Threads
  ZLIB::ZLIB nlohmann_json::nlohmann_json PRIVATE hwy::hwy)
# The MPI backend when OpenMPI was found (FORAGE_WITH_MPI), else entry points that refuse mpirun.
if(MPI_CXX_FOUND)
  target_sources(forage_common PRIVATE mpi_backend.cpp)
  target_link_libraries(forage_common PUBLIC MPI::MPI_CXX)
else()
  target_sources(forage_common PRIVATE mpi_none.cpp)
endif()
