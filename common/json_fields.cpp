#include "common/json_fields.hpp"

#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "common/error.hpp"

namespace forage {

nlohmann::json parse_json(const std::string& text, const std::string& where) {
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    fail("{}: not valid JSON (byte {}): {}", where, e.byte, e.what());
  } catch (const nlohmann::json::exception& e) {  // e.g. a number beyond double range
    fail("{}: unreadable JSON: {}", where, e.what());
  }
}

namespace json_field {
namespace {

// Any JSON integer as int64, or a UserError if it is not one or does not fit.
int64_t as_int64(const nlohmann::json& v, const std::string& what) {
  if (!v.is_number_integer()) fail("{}: must be an integer", what);
  if (v.is_number_unsigned() && v.get<uint64_t>() > uint64_t(std::numeric_limits<int64_t>::max())) {
    fail("{}: too large", what);
  }
  return v.get<int64_t>();
}

int64_t in_range(int64_t v, const std::string& what, int64_t lo, int64_t hi) {
  if (v < lo || v > hi) fail("{}: must be in [{}, {}], got {}", what, lo, hi, v);
  return v;
}

}  // namespace

const nlohmann::json& member(const nlohmann::json& j, const char* key, const std::string& where) {
  if (!j.is_object()) fail("{}: must be an object", where);
  auto it = j.find(key);
  if (it == j.end()) fail("{}: missing \"{}\"", where, key);
  return *it;
}

int64_t integer(const nlohmann::json& j, const char* key, const std::string& where) {
  return as_int64(member(j, key, where), fmt::format("{}.{}", where, key));
}

int64_t integer(const nlohmann::json& j, const char* key, const std::string& where, int64_t lo,
                int64_t hi) {
  return in_range(integer(j, key, where), fmt::format("{}.{}", where, key), lo, hi);
}

uint64_t unsigned_integer(const nlohmann::json& j, const char* key, const std::string& where) {
  const auto& v = member(j, key, where);
  if (!v.is_number_unsigned() && !(v.is_number_integer() && v.get<int64_t>() >= 0)) {
    fail("{}.{}: must be a non-negative integer", where, key);
  }
  return v.get<uint64_t>();
}

double number(const nlohmann::json& j, const char* key, const std::string& where) {
  const auto& v = member(j, key, where);
  if (!v.is_number()) fail("{}.{}: must be a number", where, key);
  const double d = v.get<double>();
  if (!std::isfinite(d)) fail("{}.{}: must be finite", where, key);
  return d;
}

bool boolean(const nlohmann::json& j, const char* key, const std::string& where) {
  const auto& v = member(j, key, where);
  if (!v.is_boolean()) fail("{}.{}: must be true or false", where, key);
  return v.get<bool>();
}

std::string string(const nlohmann::json& j, const char* key, const std::string& where) {
  const auto& v = member(j, key, where);
  if (!v.is_string()) fail("{}.{}: must be a string", where, key);
  return v.get<std::string>();
}

const nlohmann::json& array(const nlohmann::json& j, const char* key, const std::string& where) {
  const auto& v = member(j, key, where);
  if (!v.is_array()) fail("{}.{}: must be an array", where, key);
  return v;
}

int64_t element(const nlohmann::json& a, std::size_t i, const std::string& where, int64_t lo,
                int64_t hi) {
  const std::string what = fmt::format("{}[{}]", where, i);
  return in_range(as_int64(a.at(i), what), what, lo, hi);
}

void only_keys(const nlohmann::json& j, std::initializer_list<const char*> keys,
               const std::string& where) {
  if (!j.is_object()) fail("{}: must be an object", where);
  for (const auto& [key, value] : j.items()) {
    bool known = false;
    for (const char* k : keys) known = known || key == k;
    if (!known) fail("{}.{}: unknown key", where, key);
  }
}

}  // namespace json_field
}  // namespace forage
