#pragma once
// The world configuration read from TOML: a [world] table over the defaults of WorldConfig.
#include <string>
#include <string_view>
#include <vector>

#include "arena/config.hpp"

namespace forage {

class TomlReader;

// Reads the keys of a [world] table over the defaults in `config`, validating each, and checks
// the result for consistency (validate_world_config).
void read_world_config(TomlReader& table, WorldConfig& config);
// Loads a world configuration file: a [world] table (every key optional) and nothing else.
WorldConfig load_world_config(const std::string& path);
// A UserError naming `key` of `table` unless every name is one of config's distributions.
void check_distribution_names(const TomlReader& table, std::string_view key,
                              const std::vector<std::string>& names, const WorldConfig& config);

}  // namespace forage
