#pragma once
// Named settings handed to an algorithm: from the command line (`--params FILE`,
// `--genome FILE`, `--set key=value`) or from an experiment file. The algorithm takes the keys
// it knows, and any key left over is an error, so a typo never passes silently.
#include <initializer_list>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <string_view>

namespace forage {

class Settings {
 public:
  void set(const std::string& key, const std::string& value) { values_[key] = value; }
  // Parses "key=value"; anything else is a UserError.
  void set_assignment(const std::string& assignment);
  bool has(std::string_view key) const { return values_.find(key) != values_.end(); }

  std::optional<std::string> take(std::string_view key);
  std::string take_string(std::string_view key, const std::string& fallback);
  // The index in `choices` of the value (the fallback's if absent); any other value is an error
  // listing the choices.
  int take_choice(std::string_view key, int fallback,
                  std::initializer_list<std::string_view> choices);
  double take_number(std::string_view key, double fallback, double lo, double hi);
  int take_int(std::string_view key, int fallback, int lo, int hi);
  bool take_bool(std::string_view key, bool fallback);

  // Errors naming the first key nothing took.
  void finish(std::string_view algorithm) const;

 private:
  std::map<std::string, std::string, std::less<>> values_;
  std::set<std::string, std::less<>> taken_;
};

}  // namespace forage
