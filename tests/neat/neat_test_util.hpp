#pragma once
// Hand-built genomes for the NEAT tests.
#include <tuple>
#include <vector>

#include "algorithms/neatfa/neat/genome.hpp"

namespace forage::neat::testing {

struct Link {
  int64_t innovation;
  int from, to;
  double weight;
  bool enabled = true;
};

// Node ids: inputs 0..inputs-1, the bias (if any), outputs, then the given hidden ids.
inline Genome make_genome(int inputs, bool bias, int outputs, std::vector<int> hidden,
                          std::vector<Link> links, uint64_t id = 0) {
  Genome g;
  g.id = id;
  int next = 0;
  for (int i = 0; i < inputs; ++i) g.nodes.push_back({next++, NodeType::kInput});
  if (bias) g.nodes.push_back({next++, NodeType::kBias});
  for (int i = 0; i < outputs; ++i) g.nodes.push_back({next++, NodeType::kOutput});
  for (int h : hidden) g.nodes.push_back({h, NodeType::kHidden});
  for (const Link& l : links)
    g.connections.push_back({l.innovation, l.from, l.to, l.weight, l.enabled});
  g.validate("test genome");
  return g;
}

}  // namespace forage::neat::testing
