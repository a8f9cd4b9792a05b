#include "algorithms/neatfa/neat/genome_io.hpp"

#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "common/atomic_file.hpp"
#include "common/error.hpp"

namespace forage::neat {

namespace json_field {

const nlohmann::json& member(const nlohmann::json& j, const char* key, const std::string& where) {
  if (!j.is_object()) fail("{}: must be an object", where);
  auto it = j.find(key);
  if (it == j.end()) fail("{}: missing \"{}\"", where, key);
  return *it;
}

int64_t integer(const nlohmann::json& j, const char* key, const std::string& where) {
  const auto& v = member(j, key, where);
  if (!v.is_number_integer()) fail("{}.{}: must be an integer", where, key);
  if (v.is_number_unsigned() && v.get<uint64_t>() > uint64_t(std::numeric_limits<int64_t>::max())) {
    fail("{}.{}: too large", where, key);
  }
  return v.get<int64_t>();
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

}  // namespace json_field

namespace {

NodeType node_type_from_name(const std::string& name, const std::string& where) {
  for (NodeType t : {NodeType::kInput, NodeType::kBias, NodeType::kOutput, NodeType::kHidden}) {
    if (node_type_name(t) == name) return t;
  }
  fail("{}.type: unknown node type \"{}\" (expected input, bias, output or hidden)", where, name);
}

int node_id(const nlohmann::json& j, const char* key, const std::string& where) {
  const int64_t v = json_field::integer(j, key, where);
  if (v < 0 || v > std::numeric_limits<int>::max()) fail("{}.{}: out of range", where, key);
  return static_cast<int>(v);
}

}  // namespace

nlohmann::json parse_json(const std::string& text, const std::string& where) {
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    fail("{}: not valid JSON (byte {}): {}", where, e.byte, e.what());
  } catch (const nlohmann::json::exception& e) {  // e.g. a number beyond double range
    fail("{}: unreadable JSON: {}", where, e.what());
  }
}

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
  g.id = json_field::unsigned_integer(j, "id", where);
  const auto& nodes = json_field::array(j, "nodes", where);
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    const std::string at = fmt::format("{}: nodes[{}]", where, i);
    g.nodes.push_back({node_id(nodes[i], "id", at),
                       node_type_from_name(json_field::string(nodes[i], "type", at), at)});
  }
  const auto& connections = json_field::array(j, "connections", where);
  for (std::size_t i = 0; i < connections.size(); ++i) {
    const auto& c = connections[i];
    const std::string at = fmt::format("{}: connections[{}]", where, i);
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
