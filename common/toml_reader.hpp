#pragma once
// Validated reading of TOML configuration. Every key is checked for type and range, and a key
// that nothing read is an error (a typo must not be silently ignored). Messages name the file
// and the dotted key: "world.toml: world.robot_radius: must be in [0.01, 1], got -3".
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <toml++/toml.h>

namespace forage {

class TomlReader {
 public:
  // Parses a file; a syntax error is a UserError with the line and column.
  static TomlReader from_file(const std::filesystem::path& path);
  static TomlReader from_string(std::string_view text, std::string source_name);
  // Wraps an already built table (e.g. converted from a JSON checkpoint) so that it gets the
  // same validation and messages as a file.
  static TomlReader from_table(toml::table table, std::string source_name);

  // Each getter leaves `value` unchanged when the key is absent and returns whether it was there.
  bool get(std::string_view key, double& value, double lo, double hi);
  bool get(std::string_view key, int& value, int lo, int hi);
  bool get(std::string_view key, int64_t& value, int64_t lo, int64_t hi);
  bool get(std::string_view key, uint64_t& value);
  bool get(std::string_view key, bool& value);
  bool get(std::string_view key, std::string& value);
  // A string that becomes part of a file or folder name (an experiment, a controller, a
  // distribution): 1-64 letters, digits, '-', '_' or '.', not starting with '.', so that no
  // configuration can write outside its output folder.
  bool get_name(std::string_view key, std::string& value);
  // A string that must be one of `choices`.
  bool get_choice(std::string_view key, std::string& value,
                  const std::vector<std::string>& choices);
  bool get(std::string_view key, std::vector<std::string>& value);
  bool get(std::string_view key, std::vector<int>& value, int lo, int hi);
  bool get(std::string_view key, std::vector<double>& value, double lo, double hi);

  bool has(std::string_view key) const;
  // A nested table; absent is an empty table. A non-table value under the key is an error.
  TomlReader table(std::string_view key);
  // An array of tables ([[key]]).
  std::vector<TomlReader> tables(std::string_view key);
  std::vector<std::string> keys() const;

  // Errors if any key of this table (not of nested tables read separately) was never read.
  void finish() const;

  [[noreturn]] void error(std::string_view key, std::string_view message) const;
  const std::string& source() const { return *source_; }
  std::string path_of(std::string_view key) const;
  const toml::table& raw() const { return *table_; }

 private:
  TomlReader(std::shared_ptr<const toml::table> root, const toml::table* table,
             std::shared_ptr<const std::string> source, std::string prefix);
  const toml::node* lookup(std::string_view key);

  std::shared_ptr<const toml::table> root_;
  const toml::table* table_;
  std::shared_ptr<const std::string> source_;
  std::string prefix_;
  std::set<std::string, std::less<>> read_;
};

}  // namespace forage
