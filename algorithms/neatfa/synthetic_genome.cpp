#include "algorithms/neatfa/synthetic_genome.hpp"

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
    const neat::NodeType type = i < inputs                ? neat::NodeType::kInput
                                : i < inputs + outputs    ? neat::NodeType::kOutput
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
    used.insert({static_cast<int>(rng.below(nodes)), inputs + static_cast<int>(rng.below(targets))});
  }
  int64_t innovation = 0;
  for (const auto& [from, to] : used) {
    g.connections.push_back({innovation++, from, to, rng.uniform(-1.0, 1.0), true});
  }
  g.validate("synthetic genome");
  return g;
}

}  // namespace forage
