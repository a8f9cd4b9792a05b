# libFuzzer targets for the loaders (docs/fuzzing.md). Built only by the `fuzz` preset: clang,
# with the whole build instrumented (-fsanitize=fuzzer-no-link plus ASan and UBSan) and
# libFuzzer's main linked into these executables alone.
foreach(target fuzz_config fuzz_genome fuzz_checkpoint fuzz_trace)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE forage_experiments forage_algorithms forage_arena_io)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
add_custom_target(fuzz_all DEPENDS fuzz_config fuzz_genome fuzz_checkpoint fuzz_trace)
