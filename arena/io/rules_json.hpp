#pragma once
// The world's rule-set settings (SPEC 1) as JSON, for every output that must say which rules
// made it: `forage run --json`, experiment manifests, traces.
#include <nlohmann/json.hpp>

#include "arena/config.hpp"

namespace forage {

nlohmann::ordered_json world_rules_json(const WorldConfig& config);

}  // namespace forage
