#pragma once
// Runs a check at every SIMD level this CPU runs and the build has (common/simd.hpp), each under
// a trace naming the level, then goes back to the best level.
#include <gtest/gtest.h>

#include <string>

#include "common/simd.hpp"

namespace forage {

template <class Check>
void at_every_simd_level(Check check) {
  const std::string best = simd_target();
  for (const std::string& level : simd_targets()) {
    SCOPED_TRACE(level);
    use_simd_target(level);
    check();
  }
  use_simd_target(best);
}

}  // namespace forage
