#pragma once
// The contract every fuzz target checks: a loader given any bytes either returns or throws
// UserError (bad input, reported as one line and exit status 2). Anything else escaping, a
// crash or a sanitizer report is a bug; libFuzzer reports the escaping exception as a crash.
#include <cstddef>
#include <cstdint>
#include <string>

#include "common/error.hpp"

namespace forage::fuzz {

template <typename Fn>
void expect_loaded_or_refused(Fn&& load) {
  try {
    load();
  } catch (const UserError&) {
    // Expected for almost every input.
  }
}

inline std::string text_of(const uint8_t* data, std::size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

}  // namespace forage::fuzz
