// Traces (forage view FILE): written to a file, since the reader streams from one, plain or
// gzip (the reader recognises gzip by its magic bytes, so the fuzzer reaches zlib's error
// paths as soon as an input starts with 1f 8b).
#include <unistd.h>

#include <cstdio>
#include <string>

#include "arena/io/trace.hpp"
#include "fuzz/fuzz_target.hpp"

using namespace forage;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  static const std::string path = "/tmp/forage-fuzz-trace-" + std::to_string(::getpid());
  FILE* f = std::fopen(path.c_str(), "wb");
  if (f == nullptr) return 0;
  std::fwrite(data, 1, size, f);
  std::fclose(f);
  fuzz::expect_loaded_or_refused([&] { read_trace(path); });
  return 0;
}
