#include "common/simd.hpp"

// The levels first, before Highway reads them.
#include "common/hwy_targets.hpp"

#include <hwy/highway.h>
#include <hwy/targets.h>

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <cstdlib>

#include "common/error.hpp"

namespace forage {
namespace {

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char ch) { return static_cast<char>(std::tolower(ch)); });
  return s;
}

int64_t target_named(const std::string& name) {
  for (const int64_t t : hwy::SupportedAndGeneratedTargets()) {
    if (lower(hwy::TargetName(t)) == name) return t;
  }
  std::string known;
  for (const std::string& n : simd_targets()) known += (known.empty() ? "" : ", ") + n;
  fail("FORAGE_SIMD: this CPU or build has no SIMD level '{}' (it has: {})", name, known);
}

}  // namespace

void apply_simd_environment() {
  static const bool applied = [] {
    if (const char* name = std::getenv("FORAGE_SIMD"); name && *name) use_simd_target(name);
    return true;
  }();
  (void)applied;
}

std::vector<std::string> simd_targets() {
  std::vector<std::string> names;
  for (const int64_t t : hwy::SupportedAndGeneratedTargets())
    names.push_back(lower(hwy::TargetName(t)));
  return names;
}

std::string simd_target() {
  apply_simd_environment();
  return simd_targets().front();
}

void use_simd_target(const std::string& name) {
  hwy::SetSupportedTargetsForTest(0);  // choose among all the CPU has
  hwy::SetSupportedTargetsForTest(target_named(lower(name)));
}

}  // namespace forage
