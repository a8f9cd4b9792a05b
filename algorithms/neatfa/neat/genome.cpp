#include "algorithms/neatfa/neat/genome.hpp"

#include <algorithm>
#include <cmath>
#include <set>
#include <utility>

#include "common/error.hpp"

namespace forage::neat {

std::string_view node_type_name(NodeType t) {
  switch (t) {
    case NodeType::kInput:
      return "input";
    case NodeType::kBias:
      return "bias";
    case NodeType::kOutput:
      return "output";
    case NodeType::kHidden:
      return "hidden";
  }
  return "?";
}

int Genome::count(NodeType type) const {
  return static_cast<int>(
      std::count_if(nodes.begin(), nodes.end(), [&](const NodeGene& n) { return n.type == type; }));
}

int Genome::enabled_connections() const {
  return static_cast<int>(std::count_if(connections.begin(), connections.end(),
                                        [](const ConnectionGene& c) { return c.enabled; }));
}

int Genome::node_index(int id) const {
  auto it = std::lower_bound(nodes.begin(), nodes.end(), id,
                             [](const NodeGene& n, int v) { return n.id < v; });
  return it != nodes.end() && it->id == id ? static_cast<int>(it - nodes.begin()) : -1;
}

bool Genome::has_connection(int from, int to) const {
  return std::any_of(connections.begin(), connections.end(),
                     [&](const ConnectionGene& c) { return c.from == from && c.to == to; });
}

void Genome::validate(const std::string& where) const {
  // Type order: inputs, bias, outputs, hidden (each block in id order).
  int last_rank = 0;
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    const NodeGene& n = nodes[i];
    if (i > 0 && n.id <= nodes[i - 1].id) {
      fail("{}: nodes[{}]: id {} is duplicated or out of order", where, i, n.id);
    }
    if (n.id < 0) fail("{}: nodes[{}]: negative id {}", where, i, n.id);
    const int rank = static_cast<int>(n.type);
    if (rank < last_rank) {
      fail("{}: nodes[{}]: {} node after a {} node (order: input, bias, output, hidden)", where, i,
           node_type_name(n.type), node_type_name(static_cast<NodeType>(last_rank)));
    }
    last_rank = rank;
  }
  if (count(NodeType::kBias) > 1) fail("{}: more than one bias node", where);
  if (count(NodeType::kInput) == 0 || count(NodeType::kOutput) == 0) {
    fail("{}: needs at least one input and one output node", where);
  }
  std::set<std::pair<int, int>> pairs;
  for (std::size_t i = 0; i < connections.size(); ++i) {
    const ConnectionGene& c = connections[i];
    if (c.innovation < 0) fail("{}: connections[{}]: negative innovation", where, i);
    if (i > 0 && c.innovation <= connections[i - 1].innovation) {
      fail("{}: connections[{}]: innovation {} is duplicated or out of order", where, i,
           c.innovation);
    }
    const int from = node_index(c.from);
    const int to = node_index(c.to);
    if (from < 0) fail("{}: connections[{}]: from node {} does not exist", where, i, c.from);
    if (to < 0) fail("{}: connections[{}]: to node {} does not exist", where, i, c.to);
    const NodeType tt = nodes[to].type;
    if (tt == NodeType::kInput || tt == NodeType::kBias) {
      fail("{}: connections[{}]: targets {} node {}", where, i, node_type_name(tt), c.to);
    }
    if (!std::isfinite(c.weight)) fail("{}: connections[{}]: weight is not finite", where, i);
    if (!pairs.emplace(c.from, c.to).second) {
      fail("{}: connections[{}]: a second connection {} -> {}", where, i, c.from, c.to);
    }
  }
}

namespace {

// Depth-first search over connections (optionally only enabled ones) from `start`.
template <typename Accept>
bool reachable(const Genome& g, int start, int goal, Accept accept) {
  std::vector<char> seen(g.nodes.size(), 0);
  std::vector<int> stack = {start};
  while (!stack.empty()) {
    const int id = stack.back();
    stack.pop_back();
    if (id == goal) return true;
    const int idx = g.node_index(id);
    if (seen[idx]) continue;
    seen[idx] = 1;
    for (const auto& c : g.connections) {
      if (c.from == id && accept(c)) stack.push_back(c.to);
    }
  }
  return false;
}

}  // namespace

bool path_exists(const Genome& g, int from, int to) {
  return reachable(g, from, to, [](const ConnectionGene&) { return true; });
}

bool has_enabled_cycle(const Genome& g) {
  // Kahn's algorithm: a cycle leaves nodes that never reach in-degree zero.
  std::vector<int> indegree(g.nodes.size(), 0);
  for (const auto& c : g.connections) {
    if (c.enabled) ++indegree[g.node_index(c.to)];
  }
  std::vector<int> ready;
  for (std::size_t i = 0; i < g.nodes.size(); ++i) {
    if (indegree[i] == 0) ready.push_back(g.nodes[i].id);
  }
  std::size_t done = 0;
  while (!ready.empty()) {
    const int id = ready.back();
    ready.pop_back();
    ++done;
    for (const auto& c : g.connections) {
      if (c.enabled && c.from == id && --indegree[g.node_index(c.to)] == 0) ready.push_back(c.to);
    }
  }
  return done != g.nodes.size();
}

}  // namespace forage::neat
