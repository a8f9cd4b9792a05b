#pragma once
// The world's rule-set settings (SPEC 1) as JSON, for every output that must say which rules
// made it: `forage run --json`, experiment manifests, traces. The error models are part of the
// rules: every output says which errors it was made under (all 0: none).
#include <nlohmann/json.hpp>

#include "arena/config.hpp"

namespace forage {

nlohmann::ordered_json world_rules_json(const WorldConfig& config);
nlohmann::ordered_json errors_json(const ErrorModels& errors);

}  // namespace forage
