#pragma once
// The genotype: node genes and connection genes, each connection carrying the innovation number
// of the structural mutation that first created it (Stanley & Miikkulainen 2002). Plain data.
//
// Invariants (checked by validate(); every operator in this library preserves them):
//  - nodes sorted by id, ids unique; input nodes first (ids 0..inputs-1), then the bias node
//    if any, then outputs, then hidden nodes;
//  - connections sorted by innovation, innovations unique, endpoints existing nodes, targets
//    never input or bias nodes, weights finite, at most one connection per (from, to).
#include <cstdint>
#include <string>
#include <vector>

namespace forage::neat {

enum class NodeType { kInput, kBias, kOutput, kHidden };

struct NodeGene {
  int id;
  NodeType type;
  bool operator==(const NodeGene&) const = default;
};

struct ConnectionGene {
  int64_t innovation;
  int from;  // node ids
  int to;
  double weight;
  bool enabled;
  bool operator==(const ConnectionGene&) const = default;
};

struct Genome {
  uint64_t id = 0;  // unique in a run; a champion copied unchanged keeps its id
  std::vector<NodeGene> nodes;
  std::vector<ConnectionGene> connections;

  bool operator==(const Genome&) const = default;

  int count(NodeType type) const;
  int enabled_connections() const;
  // Nodes' indices by id (binary search); -1 when absent.
  int node_index(int id) const;
  bool has_connection(int from, int to) const;

  // UserError ("<where>: ...") on any broken invariant.
  void validate(const std::string& where) const;
};

// Whether a path from -> ... -> to exists over all connections, enabled or not (so that
// re-enabling a gene can never close a cycle in a network that must stay feed-forward).
bool path_exists(const Genome& g, int from, int to);
// Whether the enabled connections contain a cycle (including a self-loop).
bool has_enabled_cycle(const Genome& g);

std::string_view node_type_name(NodeType t);

}  // namespace forage::neat
