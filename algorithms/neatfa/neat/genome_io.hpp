#pragma once
// Genomes as readable JSON and as Graphviz DOT.
//
// JSON: {"id": 7, "nodes": [{"id": 0, "type": "input"}, ...],
//        "connections": [{"innovation": 3, "from": 0, "to": 2, "weight": -0.5,
//                         "enabled": true}, ...]}
// Weights are written with round-trip precision, so save + load gives the same genome.
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "algorithms/neatfa/neat/genome.hpp"
#include "common/json_fields.hpp"

namespace forage::neat {

nlohmann::json genome_to_json(const Genome& g);
// Validates types and every Genome invariant; errors are UserErrors starting with `where`
// (e.g. "champion.json" or "run.ckpt: genomes[4]") and naming the offending element.
Genome genome_from_json(const nlohmann::json& j, const std::string& where);

void save_genome(const Genome& g, const std::filesystem::path& path);  // atomically
Genome load_genome(const std::filesystem::path& path);

// Inputs and bias on the bottom rank, outputs on the top; disabled connections dashed, edge
// width by weight magnitude, red for negative weights.
std::string genome_to_dot(const Genome& g);

// The JSON field checks shared with every other loader (common/json_fields.hpp), under the
// names this library's callers use.
namespace json_field = ::forage::json_field;
using ::forage::parse_json;

}  // namespace forage::neat
