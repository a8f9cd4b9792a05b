#include "common/toml_reader.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>

#include "common/atomic_file.hpp"
#include "common/error.hpp"

namespace forage {

TomlReader::TomlReader(std::shared_ptr<const toml::table> root, const toml::table* table,
                       std::shared_ptr<const std::string> source, std::string prefix)
    : root_(std::move(root)),
      table_(table),
      source_(std::move(source)),
      prefix_(std::move(prefix)) {}

TomlReader TomlReader::from_string(std::string_view text, std::string source_name) {
  auto source = std::make_shared<const std::string>(std::move(source_name));
  if (text.find('\0') != std::string_view::npos) {
    fail("{}: not a text file (contains a NUL byte)", *source);
  }
  try {
    auto root = std::make_shared<const toml::table>(toml::parse(text, *source));
    const toml::table* t = root.get();
    return TomlReader(std::move(root), t, source, "");
  } catch (const toml::parse_error& e) {
    fail("{}: line {}, column {}: {}", *source, e.source().begin.line, e.source().begin.column,
         e.description());
  }
}

TomlReader TomlReader::from_table(toml::table table, std::string source_name) {
  auto root = std::make_shared<const toml::table>(std::move(table));
  const toml::table* t = root.get();
  return TomlReader(std::move(root), t, std::make_shared<const std::string>(std::move(source_name)),
                    "");
}

TomlReader TomlReader::from_file(const std::filesystem::path& path) {
  return from_string(read_file(path), path.string());
}

std::string TomlReader::path_of(std::string_view key) const {
  return prefix_.empty() ? std::string(key) : prefix_ + "." + std::string(key);
}

void TomlReader::error(std::string_view key, std::string_view message) const {
  fail("{}: {}: {}", *source_, path_of(key), message);
}

bool TomlReader::has(std::string_view key) const {
  return table_->contains(key);
}

const toml::node* TomlReader::lookup(std::string_view key) {
  const toml::node* n = table_->get(key);
  if (n != nullptr) read_.emplace(key);
  return n;
}

bool TomlReader::get(std::string_view key, double& value, double lo, double hi) {
  const toml::node* n = lookup(key);
  if (n == nullptr) return false;
  double v;
  if (auto f = n->value_exact<double>()) {
    v = *f;
  } else if (auto i = n->value_exact<int64_t>()) {
    v = static_cast<double>(*i);
  } else {
    error(key, "must be a number");
  }
  if (!std::isfinite(v)) error(key, "must be a finite number");
  if (v < lo || v > hi) error(key, fmt::format("must be in [{}, {}], got {}", lo, hi, v));
  value = v;
  return true;
}

bool TomlReader::get(std::string_view key, int64_t& value, int64_t lo, int64_t hi) {
  const toml::node* n = lookup(key);
  if (n == nullptr) return false;
  auto i = n->value_exact<int64_t>();
  if (!i) error(key, "must be an integer");
  if (*i < lo || *i > hi) error(key, fmt::format("must be in [{}, {}], got {}", lo, hi, *i));
  value = *i;
  return true;
}

bool TomlReader::get(std::string_view key, int& value, int lo, int hi) {
  int64_t v = value;
  if (!get(key, v, lo, hi)) return false;
  value = static_cast<int>(v);
  return true;
}

bool TomlReader::get(std::string_view key, uint64_t& value) {
  const toml::node* n = lookup(key);
  if (n == nullptr) return false;
  auto i = n->value_exact<int64_t>();
  if (!i) error(key, "must be an integer");
  if (*i < 0) error(key, fmt::format("must not be negative, got {}", *i));
  value = static_cast<uint64_t>(*i);
  return true;
}

bool TomlReader::get(std::string_view key, bool& value) {
  const toml::node* n = lookup(key);
  if (n == nullptr) return false;
  auto b = n->value_exact<bool>();
  if (!b) error(key, "must be true or false");
  value = *b;
  return true;
}

bool TomlReader::get(std::string_view key, std::string& value) {
  const toml::node* n = lookup(key);
  if (n == nullptr) return false;
  auto s = n->value_exact<std::string>();
  if (!s) error(key, "must be a string");
  value = *s;
  return true;
}

bool TomlReader::get_name(std::string_view key, std::string& value) {
  std::string v;
  if (!get(key, v)) return false;
  const bool plain = std::all_of(v.begin(), v.end(), [](unsigned char c) {
    return std::isalnum(c) || c == '-' || c == '_' || c == '.';
  });
  if (v.empty() || v.size() > 64 || v[0] == '.' || !plain) {
    error(key, "must be 1 to 64 letters, digits, '-', '_' or '.', not starting with '.'");
  }
  value = v;
  return true;
}

bool TomlReader::get_choice(std::string_view key, std::string& value,
                            const std::vector<std::string>& choices) {
  std::string v;
  if (!get(key, v)) return false;
  for (const auto& c : choices) {
    if (c == v) {
      value = v;
      return true;
    }
  }
  error(key, fmt::format("unknown value '{}' (expected one of: {})", v, fmt::join(choices, ", ")));
}

namespace {
template <typename Fn>
void for_each_element(TomlReader& r, const toml::node* n, std::string_view key, Fn&& fn) {
  const toml::array* arr = n->as_array();
  if (arr == nullptr) r.error(key, "must be an array");
  for (std::size_t i = 0; i < arr->size(); ++i) fn(i, (*arr)[i]);
}
}  // namespace

bool TomlReader::get(std::string_view key, std::vector<std::string>& value) {
  const toml::node* n = lookup(key);
  if (n == nullptr) return false;
  std::vector<std::string> out;
  for_each_element(*this, n, key, [&](std::size_t i, const toml::node& e) {
    auto s = e.value_exact<std::string>();
    if (!s) error(key, fmt::format("element {} must be a string", i));
    out.push_back(*s);
  });
  value = std::move(out);
  return true;
}

bool TomlReader::get(std::string_view key, std::vector<int>& value, int lo, int hi) {
  const toml::node* n = lookup(key);
  if (n == nullptr) return false;
  std::vector<int> out;
  for_each_element(*this, n, key, [&](std::size_t i, const toml::node& e) {
    auto v = e.value_exact<int64_t>();
    if (!v) error(key, fmt::format("element {} must be an integer", i));
    if (*v < lo || *v > hi) {
      error(key, fmt::format("element {} must be in [{}, {}], got {}", i, lo, hi, *v));
    }
    out.push_back(static_cast<int>(*v));
  });
  value = std::move(out);
  return true;
}

bool TomlReader::get(std::string_view key, std::vector<double>& value, double lo, double hi) {
  const toml::node* n = lookup(key);
  if (n == nullptr) return false;
  std::vector<double> out;
  for_each_element(*this, n, key, [&](std::size_t i, const toml::node& e) {
    double v;
    if (auto f = e.value_exact<double>()) {
      v = *f;
    } else if (auto k = e.value_exact<int64_t>()) {
      v = static_cast<double>(*k);
    } else {
      error(key, fmt::format("element {} must be a number", i));
    }
    if (!std::isfinite(v) || v < lo || v > hi) {
      error(key, fmt::format("element {} must be in [{}, {}], got {}", i, lo, hi, v));
    }
    out.push_back(v);
  });
  value = std::move(out);
  return true;
}

TomlReader TomlReader::table(std::string_view key) {
  static const toml::table kEmpty;
  const toml::node* n = lookup(key);
  if (n == nullptr) return TomlReader(root_, &kEmpty, source_, path_of(key));
  const toml::table* t = n->as_table();
  if (t == nullptr) error(key, "must be a table");
  return TomlReader(root_, t, source_, path_of(key));
}

std::vector<TomlReader> TomlReader::tables(std::string_view key) {
  std::vector<TomlReader> out;
  const toml::node* n = lookup(key);
  if (n == nullptr) return out;
  const toml::array* arr = n->as_array();
  if (arr == nullptr) error(key, "must be an array of tables");
  for (std::size_t i = 0; i < arr->size(); ++i) {
    const toml::table* t = (*arr)[i].as_table();
    if (t == nullptr) error(key, fmt::format("element {} must be a table", i));
    out.push_back(TomlReader(root_, t, source_, fmt::format("{}[{}]", path_of(key), i)));
  }
  return out;
}

std::vector<std::string> TomlReader::keys() const {
  std::vector<std::string> out;
  for (const auto& [k, v] : *table_) out.emplace_back(k.str());
  return out;
}

void TomlReader::finish() const {
  for (const auto& [k, v] : *table_) {
    if (!read_.contains(k.str())) error(k.str(), "unknown key");
  }
}

}  // namespace forage
