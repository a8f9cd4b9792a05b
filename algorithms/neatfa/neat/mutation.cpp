#include "algorithms/neatfa/neat/mutation.hpp"

#include <algorithm>

namespace forage::neat {

int fixed_node_count(const Config& c) {
  return c.inputs + (c.bias_node ? 1 : 0) + c.outputs;
}

InnovationTracker initial_tracker(const Config& c) {
  const int reserved =
      c.initial_topology == InitialTopology::kRandomHidden ? c.initial_hidden_max : 0;
  return InnovationTracker(0, fixed_node_count(c) + reserved);
}

void insert_connection(Genome& g, const ConnectionGene& c) {
  auto it = std::lower_bound(
      g.connections.begin(), g.connections.end(), c.innovation,
      [](const ConnectionGene& x, int64_t innovation) { return x.innovation < innovation; });
  g.connections.insert(it, c);
}

namespace {

void insert_node(Genome& g, const NodeGene& n) {
  auto it = std::lower_bound(g.nodes.begin(), g.nodes.end(), n.id,
                             [](const NodeGene& x, int id) { return x.id < id; });
  g.nodes.insert(it, n);
}

bool is_source_only(NodeType t) {
  return t == NodeType::kInput || t == NodeType::kBias;
}

// Whether a connection from -> to is allowed by the recurrence settings.
bool link_allowed(const Genome& g, const Config& c, int from, int to) {
  if (from == to) return c.allow_self_loops;
  return c.allow_recurrent || !path_exists(g, to, from);
}

// The initial connections: inputs (and bias) to outputs; with hidden nodes, every pair that
// feeds forward (sources -> hidden -> outputs, hidden to later hidden) and, when recurrence is
// allowed, every other pair too.
bool initial_link(const Config& c, const NodeGene& from, const NodeGene& to) {
  if (is_source_only(to.type)) return false;
  if (is_source_only(from.type)) return true;
  if (c.initial_topology == InitialTopology::kMinimal) return false;
  const bool forward =
      (from.type == NodeType::kHidden && to.type == NodeType::kOutput) ||
      (from.type == NodeType::kHidden && to.type == NodeType::kHidden && from.id < to.id);
  if (forward) return true;
  return c.allow_recurrent && (from.id != to.id || c.allow_self_loops);
}

// Which of `candidates` splittable connections (in innovation order) add-node splits. In a
// genome of fewer than kSmallGenome connection genes, the original NEAT code walks from the
// oldest candidate and moves on with probability kMoveOn at each, so the initial input-output
// links are split far more often than the newest ones. On XOR this saves about 600 of the
// 5,200 evaluations a uniform pick needs (docs/neat.md). Larger genomes pick uniformly.
long pick_split(std::size_t genes, long candidates, Rng& rng) {
  constexpr std::size_t kSmallGenome = 15;
  constexpr double kMoveOn = 0.3;
  if (genes >= kSmallGenome) return static_cast<long>(rng.below(candidates));
  long pick = 0;
  while (pick + 1 < candidates && rng.bernoulli(kMoveOn)) ++pick;
  return pick;
}

}  // namespace

Genome initial_genome(const Config& c, Rng& rng, InnovationTracker& tracker) {
  Genome g;
  int id = 0;
  for (int i = 0; i < c.inputs; ++i) g.nodes.push_back({id++, NodeType::kInput});
  if (c.bias_node) g.nodes.push_back({id++, NodeType::kBias});
  for (int i = 0; i < c.outputs; ++i) g.nodes.push_back({id++, NodeType::kOutput});
  if (c.initial_topology == InitialTopology::kRandomHidden) {
    const int hidden = static_cast<int>(rng.below(c.initial_hidden_max + 1));
    for (int i = 0; i < hidden; ++i) g.nodes.push_back({id++, NodeType::kHidden});
  }
  for (const NodeGene& from : g.nodes) {
    for (const NodeGene& to : g.nodes) {
      if (!initial_link(c, from, to)) continue;
      const double w = rng.uniform(-c.weight_init_range, c.weight_init_range);
      insert_connection(g, {tracker.link(from.id, to.id), from.id, to.id, w, true});
    }
  }
  return g;
}

void mutate_weights(Genome& g, const Config& c, Rng& rng) {
  for (auto& conn : g.connections) {
    const double delta = rng.uniform(-c.weight_power, c.weight_power);
    if (rng.bernoulli(c.weight_replace_prob)) {
      conn.weight = delta;
    } else {
      conn.weight += delta;
    }
    conn.weight = std::clamp(conn.weight, -c.weight_limit, c.weight_limit);
  }
}

bool mutate_add_node(Genome& g, Rng& rng, InnovationTracker& tracker) {
  // A connection from the bias is never split: the new node would see only a constant.
  auto splittable = [&](const ConnectionGene& c) {
    return c.enabled && g.nodes[g.node_index(c.from)].type != NodeType::kBias;
  };
  const auto candidates = std::count_if(g.connections.begin(), g.connections.end(), splittable);
  if (candidates == 0) return false;
  auto pick = pick_split(g.connections.size(), candidates, rng);
  auto it = std::find_if(g.connections.begin(), g.connections.end(),
                         [&](const ConnectionGene& c) { return splittable(c) && pick-- == 0; });
  const ConnectionGene old = *it;
  const InnovationTracker::Split s = tracker.split(old.innovation, old.from, old.to);
  // This genome already made this split with this tracker (possible only when one genome is
  // mutated twice in a generation): repeating it would duplicate the node.
  if (g.node_index(s.node) >= 0) return false;
  it->enabled = false;
  insert_node(g, {s.node, NodeType::kHidden});
  insert_connection(g, {s.in_innovation, old.from, s.node, 1.0, true});
  insert_connection(g, {s.out_innovation, s.node, old.to, old.weight, true});
  return true;
}

bool mutate_add_link(Genome& g, const Config& c, Rng& rng, InnovationTracker& tracker) {
  const int first_target = c.inputs + (c.bias_node ? 1 : 0);  // node index of the first output
  const int n = static_cast<int>(g.nodes.size());
  for (int attempt = 0; attempt < c.add_link_attempts; ++attempt) {
    const int from = g.nodes[rng.below(n)].id;
    const int to = g.nodes[first_target + rng.below(n - first_target)].id;
    if (g.has_connection(from, to) || !link_allowed(g, c, from, to)) continue;
    const double w = rng.uniform(-c.weight_init_range, c.weight_init_range);
    insert_connection(g, {tracker.link(from, to), from, to, w, true});
    return true;
  }
  return false;
}

void mutate_toggle_enable(Genome& g, Rng& rng) {
  if (g.connections.empty()) return;
  // Safe without a cycle check: feed-forward genomes are acyclic over all connections.
  ConnectionGene& conn = g.connections[rng.below(g.connections.size())];
  conn.enabled = !conn.enabled;
}

void mutate(Genome& g, const Config& c, Rng& rng, InnovationTracker& tracker) {
  if (rng.bernoulli(c.add_node_prob)) {
    mutate_add_node(g, rng, tracker);
  } else if (rng.bernoulli(c.add_link_prob)) {
    mutate_add_link(g, c, rng, tracker);
  } else {
    if (rng.bernoulli(c.weight_mutation_prob)) mutate_weights(g, c, rng);
    if (rng.bernoulli(c.toggle_enable_prob)) mutate_toggle_enable(g, rng);
  }
}

}  // namespace forage::neat
