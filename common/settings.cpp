#include "common/settings.hpp"

#include <charconv>
#include <cmath>
#include <cstdlib>

#include "common/error.hpp"

namespace forage {

void Settings::set_assignment(const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0) {
    fail("--set: expected key=value, got '{}'", assignment);
  }
  set(assignment.substr(0, eq), assignment.substr(eq + 1));
}

std::optional<std::string> Settings::take(std::string_view key) {
  auto it = values_.find(key);
  if (it == values_.end()) return std::nullopt;
  taken_.emplace(key);
  return it->second;
}

std::string Settings::take_string(std::string_view key, const std::string& fallback) {
  auto v = take(key);
  return v ? *v : fallback;
}

int Settings::take_choice(std::string_view key, int fallback,
                          std::initializer_list<std::string_view> choices) {
  auto v = take(key);
  if (!v) return fallback;
  int k = 0;
  for (const std::string_view c : choices) {
    if (*v == c) return k;
    ++k;
  }
  fail("setting {}: unknown value '{}' (expected one of: {})", key, *v, fmt::join(choices, ", "));
}

double Settings::take_number(std::string_view key, double fallback, double lo, double hi) {
  auto v = take(key);
  if (!v) return fallback;
  char* end = nullptr;
  const double x = std::strtod(v->c_str(), &end);
  if (v->empty() || end != v->c_str() + v->size() || !std::isfinite(x)) {
    fail("setting {}: '{}' is not a number", key, *v);
  }
  if (x < lo || x > hi) fail("setting {}: must be in [{}, {}], got {}", key, lo, hi, x);
  return x;
}

int Settings::take_int(std::string_view key, int fallback, int lo, int hi) {
  auto v = take(key);
  if (!v) return fallback;
  int x = 0;
  auto [ptr, ec] = std::from_chars(v->data(), v->data() + v->size(), x);
  if (ec != std::errc() || ptr != v->data() + v->size()) {
    fail("setting {}: '{}' is not an integer", key, *v);
  }
  if (x < lo || x > hi) fail("setting {}: must be in [{}, {}], got {}", key, lo, hi, x);
  return x;
}

bool Settings::take_bool(std::string_view key, bool fallback) {
  auto v = take(key);
  if (!v) return fallback;
  if (*v == "true" || *v == "1" || *v == "on" || *v == "yes") return true;
  if (*v == "false" || *v == "0" || *v == "off" || *v == "no") return false;
  fail("setting {}: expected true or false, got '{}'", key, *v);
}

void Settings::finish(std::string_view algorithm) const {
  for (const auto& [k, v] : values_) {
    if (!taken_.contains(k)) fail("algorithm {} has no setting '{}'", algorithm, k);
  }
}

}  // namespace forage
