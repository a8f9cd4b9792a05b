#include "algorithms/neatfa/synthetic_genome.hpp"

#include <algorithm>
#include <set>
#include <utility>

#include "common/error.hpp"
#include "common/rng.hpp"

namespace forage {

neat::Genome synthetic_genome(int inputs, int outputs, int nodes, int connections, uint64_t seed) {
  const int hidden = nodes - inputs - outputs;
  const int64_t targets = nodes - inputs;
  if (hidden < 0 || connections < 0 || connections > targets * nodes) {
    fail("synthetic genome: {} nodes cannot hold {} inputs, {} outputs and {} connections", nodes,
         inputs, outputs, connections);
  }
  neat::Genome g;
  for (int i = 0; i < nodes; ++i) {
    const neat::NodeType type = i < inputs             ? neat::NodeType::kInput
                                : i < inputs + outputs ? neat::NodeType::kOutput
                                                       : neat::NodeType::kHidden;
    g.nodes.push_back({i, type});
  }
  Rng rng(seed);
  std::set<std::pair<int, int>> used;
  // Every output and hidden node gets one incoming link first, so that none is pruned.
  for (int to = inputs; to < nodes && static_cast<int>(used.size()) < connections; ++to) {
    used.insert({static_cast<int>(rng.below(nodes)), to});
  }
  while (static_cast<int>(used.size()) < connections) {
    used.insert(
        {static_cast<int>(rng.below(nodes)), inputs + static_cast<int>(rng.below(targets))});
  }
  int64_t innovation = 0;
  for (const auto& [from, to] : used) {
    g.connections.push_back({innovation++, from, to, rng.uniform(-1.0, 1.0), true});
  }
  g.validate("synthetic genome");
  return g;
}

neat::Genome grow_genome(const neat::Genome& genome, int nodes, int connections, uint64_t seed) {
  neat::Genome g = genome;
  const int old_nodes = static_cast<int>(g.nodes.size());
  const int inputs = g.count(neat::NodeType::kInput) + g.count(neat::NodeType::kBias);
  const int outputs = g.count(neat::NodeType::kOutput);
  const int added_nodes = nodes - old_nodes;
  const int64_t targets = nodes - inputs;
  if (added_nodes < 0 || g.enabled_connections() + std::max(added_nodes, 0) > connections ||
      connections - g.enabled_connections() + static_cast<int64_t>(g.connections.size()) >
          targets * nodes) {
    fail(
        "grow_nodes / grow_connections: a genome of {} nodes and {} connections cannot grow to {} "
        "and {} (growing only adds)",
        old_nodes, g.enabled_connections(), nodes, connections);
  }
  Rng rng(seed);
  int next_id = g.nodes.empty() ? 0 : g.nodes.back().id + 1;
  int64_t innovation = g.connections.empty() ? 0 : g.connections.back().innovation + 1;
  auto connect = [&](int from, int to, double weight) {
    g.connections.push_back({innovation++, from, to, weight, true});
  };
  std::vector<int> output_ids;
  for (const neat::NodeGene& n : g.nodes) {
    if (n.type == neat::NodeType::kOutput) output_ids.push_back(n.id);
  }
  const int first_new_id = next_id;
  for (int k = 0; k < added_nodes; ++k) {
    g.nodes.push_back({next_id, neat::NodeType::kHidden});
    connect(next_id++, output_ids[rng.below(outputs)], 0.0);  // kept, but without effect
  }
  while (g.enabled_connections() < connections) {
    const int from = g.nodes[rng.below(g.nodes.size())].id;
    const int to = g.nodes[inputs + rng.below(g.nodes.size() - inputs)].id;
    if (g.has_connection(from, to)) continue;
    connect(from, to, to >= first_new_id ? rng.uniform(-1.0, 1.0) : 0.0);
  }
  g.validate("grown genome");
  return g;
}

}  // namespace forage
