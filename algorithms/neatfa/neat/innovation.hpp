#pragma once
// Innovation numbers and node ids. Within one generation (one reproduction), the same
// structural mutation gets the same numbers in every genome that makes it: adding a link
// from -> to, or splitting the connection with a given innovation. Make one tracker per
// generation, starting from the run's counters (which never go back, so numbers are unique).
#include <cstdint>
#include <map>
#include <utility>

namespace forage::neat {

class InnovationTracker {
 public:
  struct Split {
    int node;                // the new hidden node's id
    int64_t in_innovation;   // from -> node
    int64_t out_innovation;  // node -> to
  };

  InnovationTracker() = default;
  InnovationTracker(int64_t next_innovation, int next_node_id)
      : next_innovation_(next_innovation), next_node_id_(next_node_id) {}

  int64_t link(int from, int to);
  // `connection_innovation`: the split connection; from/to: its endpoints.
  Split split(int64_t connection_innovation, int from, int to);
  // A node id not tied to an innovation (initial hidden nodes are numbered by the caller).
  int new_node_id() { return next_node_id_++; }

  int64_t next_innovation() const { return next_innovation_; }
  int next_node_id() const { return next_node_id_; }

 private:
  int64_t next_innovation_ = 0;
  int next_node_id_ = 0;
  std::map<std::pair<int, int>, int64_t> links_;
  std::map<int64_t, Split> splits_;
};

}  // namespace forage::neat
