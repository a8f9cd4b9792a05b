#include "algorithms/neatfa/neat/innovation.hpp"

namespace forage::neat {

int64_t InnovationTracker::link(int from, int to) {
  auto [it, added] = links_.try_emplace({from, to}, next_innovation_);
  if (added) ++next_innovation_;
  return it->second;
}

InnovationTracker::Split InnovationTracker::split(int64_t connection_innovation, int from, int to) {
  auto it = splits_.find(connection_innovation);
  if (it != splits_.end()) return it->second;
  const int node = next_node_id_++;
  // Registered as links too, so an add-link of the same pair this generation matches them.
  const Split s{node, link(from, node), link(node, to)};
  splits_.emplace(connection_innovation, s);
  return s;
}

}  // namespace forage::neat
