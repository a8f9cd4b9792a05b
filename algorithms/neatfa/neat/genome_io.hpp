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

// Checked access to JSON members for the loaders of this library: a missing member or a wrong
// type is a UserError "<where>.<key>: must be ...".
namespace json_field {
const nlohmann::json& member(const nlohmann::json& j, const char* key, const std::string& where);
int64_t integer(const nlohmann::json& j, const char* key, const std::string& where);
uint64_t unsigned_integer(const nlohmann::json& j, const char* key, const std::string& where);
double number(const nlohmann::json& j, const char* key, const std::string& where);
bool boolean(const nlohmann::json& j, const char* key, const std::string& where);
std::string string(const nlohmann::json& j, const char* key, const std::string& where);
const nlohmann::json& array(const nlohmann::json& j, const char* key, const std::string& where);
}  // namespace json_field

// Parses JSON text; a syntax error is a UserError naming `where` and the byte offset.
nlohmann::json parse_json(const std::string& text, const std::string& where);

}  // namespace forage::neat
