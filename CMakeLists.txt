cmake_minimum_required(VERSION 3.24)
project(forage VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(FORAGE_WITH_MPI "Build the MPI evaluation backend when OpenMPI is found" ON)
# Off by default: the hot loops pick their SIMD level at run time (Highway), and the rest is
# plain x86-64, so every CPU computes the same bits. On, the compiler may use the building
# CPU's instructions everywhere (results stay the same: docs/reproducibility.md).
option(FORAGE_NATIVE "Optimise for the building machine's CPU (-march=native)" OFF)
option(FORAGE_FUZZ "Build the libFuzzer targets of fuzz/ (clang only; the fuzz preset)" OFF)

# Every dependency is a Debian package (scripts/bootstrap installs them); nothing is fetched.
find_package(Threads REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(box2d 2.4 REQUIRED)
find_package(fmt REQUIRED)
find_package(NLopt REQUIRED)
find_package(CLI11 REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)
find_package(ZLIB REQUIRED)
find_package(hwy REQUIRED)
if(FORAGE_WITH_MPI)
  find_package(MPI COMPONENTS CXX)
endif()

# No fused multiply-add contraction: results must not depend on the vector width. Nothing
# reads errno, so a square root is the bare instruction (the same correctly rounded value)
# without a test and a call to set errno for a negative argument.
add_compile_options(-Wall -Wextra -ffp-contract=off -fno-math-errno)
if(FORAGE_NATIVE)
  add_compile_options(-march=native)
endif()

enable_testing()

add_subdirectory(common)
add_subdirectory(arena)
add_subdirectory(algorithms)
add_subdirectory(experiments)
add_subdirectory(tests)
add_subdirectory(bench)
if(FORAGE_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "FORAGE_FUZZ needs clang (libFuzzer): cmake --preset fuzz")
  endif()
  add_subdirectory(fuzz)
endif()
