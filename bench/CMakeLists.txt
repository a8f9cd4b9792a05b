# Google Benchmark micro-benchmarks of the hot paths (the whole-trial figures come from
# `forage bench`).
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
foreach(src ${bench_sources})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE forage_cli_lib benchmark::benchmark_main)
  target_compile_definitions(${name} PRIVATE FORAGE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endforeach()
