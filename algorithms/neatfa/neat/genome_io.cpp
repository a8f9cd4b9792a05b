#include "algorithms/neatfa/neat/genome_io.hpp"

#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "common/atomic_file.hpp"
#include "common/error.hpp"

namespace forage::neat {
namespace {

NodeType node_type_from_name(const std::string& name, const std::string& where) {
  for (NodeType t : {NodeType::kInput, NodeType::kBias, NodeType::kOutput, NodeType::kHidden}) {
    if (node_type_name(t) == name) return t;
  }
  fail("{}.type: unknown node type \"{}\" (expected input, bias, output or hidden)", where, name);
}

int node_id(const nlohmann::json& j, const char* key, const std::string& where) {
  return static_cast<int>(json_field::integer(j, key, where, 0, std::numeric_limits<int>::max()));
}

}  // namespace

nlohmann::json genome_to_json(const Genome& g) {
  nlohmann::json nodes = nlohmann::json::array();
  for (const auto& n : g.nodes) nodes.push_back({{"id", n.id}, {"type", node_type_name(n.type)}});
  nlohmann::json connections = nlohmann::json::array();
  for (const auto& c : g.connections) {
    connections.push_back({{"innovation", c.innovation},
                           {"from", c.from},
                           {"to", c.to},
                           {"weight", c.weight},
                           {"enabled", c.enabled}});
  }
  return {{"id", g.id}, {"nodes", std::move(nodes)}, {"connections", std::move(connections)}};
}

Genome genome_from_json(const nlohmann::json& j, const std::string& where) {
  Genome g;
  json_field::only_keys(j, {"id", "nodes", "connections"}, where);
  g.id = json_field::unsigned_integer(j, "id", where);
  const auto& nodes = json_field::array(j, "nodes", where);
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    const std::string at = fmt::format("{}: nodes[{}]", where, i);
    json_field::only_keys(nodes[i], {"id", "type"}, at);
    g.nodes.push_back({node_id(nodes[i], "id", at),
                       node_type_from_name(json_field::string(nodes[i], "type", at), at)});
  }
  const auto& connections = json_field::array(j, "connections", where);
  for (std::size_t i = 0; i < connections.size(); ++i) {
    const auto& c = connections[i];
    const std::string at = fmt::format("{}: connections[{}]", where, i);
    json_field::only_keys(c, {"innovation", "from", "to", "weight", "enabled"}, at);
    g.connections.push_back({json_field::integer(c, "innovation", at), node_id(c, "from", at),
                             node_id(c, "to", at), json_field::number(c, "weight", at),
                             json_field::boolean(c, "enabled", at)});
  }
  g.validate(where);
  return g;
}

void save_genome(const Genome& g, const std::filesystem::path& path) {
  write_file_atomically(path, genome_to_json(g).dump(2) + "\n");
}

Genome load_genome(const std::filesystem::path& path) {
  return genome_from_json(parse_json(read_file(path), path.string()), path.string());
}

std::string genome_to_dot(const Genome& g) {
  std::string out = fmt::format("digraph genome_{} {{\n  rankdir=BT;\n", g.id);
  std::string sources = "  { rank=source;";
  std::string sinks = "  { rank=sink;";
  for (const auto& n : g.nodes) {
    const char* shape = n.type == NodeType::kHidden ? "circle" : "box";
    out += fmt::format("  n{} [label=\"{} {}\" shape={}];\n", n.id, node_type_name(n.type), n.id,
                       shape);
    if (n.type == NodeType::kInput || n.type == NodeType::kBias)
      sources += fmt::format(" n{};", n.id);
    if (n.type == NodeType::kOutput) sinks += fmt::format(" n{};", n.id);
  }
  out += sources + " }\n" + sinks + " }\n";
  for (const auto& c : g.connections) {
    out += fmt::format(
        "  n{} -> n{} [label=\"{:.3g}\" penwidth={:.2f} color={}{}];  // innovation {}\n", c.from,
        c.to, c.weight, 0.5 + std::min(std::abs(c.weight), 5.0) * 0.5,
        c.weight < 0 ? "red" : "black", c.enabled ? "" : " style=dashed", c.innovation);
  }
  return out + "}\n";
}

}  // namespace forage::neat
