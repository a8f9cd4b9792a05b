#include "algorithms/neatfa/neat/network.hpp"

#include <algorithm>
#include <cstddef>
#include <cstring>
#include <stdexcept>

#include "algorithms/neatfa/neat/network_kernel.hpp"
#include "common/error.hpp"
#include "common/multiversion.hpp"

namespace forage::neat {
namespace {

// Inputs beyond this are clamped and weights too: sums of finite terms then stay finite.
constexpr float kValueLimit = 1e6f;

float clamp_weight(double w) {
  return static_cast<float>(std::clamp(w, double(-kValueLimit), double(kValueLimit)));
}

// Every input within the limit and NaN as 0, in place: a plain loop, compiled for each x86-64
// level so that it runs at the CPU's full vector width (Eigen's own vectors are fixed when it
// is compiled, SSE2 here).
FORAGE_MULTIVERSION void clamp_inputs(float* v, std::size_t n) {
  for (std::size_t k = 0; k < n; ++k) {
    const float x = v[k];
    v[k] = x == x ? std::min(std::max(x, -kValueLimit), kValueLimit) : 0.0f;
  }
}

}  // namespace

Network::Network(const Genome& g, Activation activation, NetworkMode mode, double bias)
    : activation_(activation), mode_(mode), bias_(static_cast<float>(bias)) {
  inputs_ = g.count(NodeType::kInput);
  outputs_ = g.count(NodeType::kOutput);
  has_bias_ = g.count(NodeType::kBias) > 0;
  const int n = static_cast<int>(g.nodes.size());

  // Enabled incoming connections per node index.
  std::vector<std::vector<int>> incoming(n);
  for (std::size_t c = 0; c < g.connections.size(); ++c) {
    if (g.connections[c].enabled) incoming[g.node_index(g.connections[c].to)].push_back(int(c));
  }
  // Keep the nodes an output depends on (walking connections backwards from the outputs).
  std::vector<char> keep(n, 0);
  std::vector<int> stack;
  for (int i = 0; i < n; ++i) {
    const NodeType t = g.nodes[i].type;
    if (t != NodeType::kHidden) keep[i] = 1;
    if (t == NodeType::kOutput) stack.push_back(i);
  }
  while (!stack.empty()) {
    const int i = stack.back();
    stack.pop_back();
    for (int c : incoming[i]) {
      const int from = g.node_index(g.connections[c].from);
      if (!keep[from]) {
        keep[from] = 1;
        stack.push_back(from);
      }
    }
  }
  // Columns follow node order (inputs, bias, outputs, hidden), skipping pruned nodes.
  std::vector<int> column(n, -1);
  std::vector<int> computed;  // node indices of outputs and kept hidden nodes, column order
  for (int i = 0; i < n; ++i) {
    if (!keep[i]) continue;
    column[i] = columns_++;
    if (g.nodes[i].type == NodeType::kOutput || g.nodes[i].type == NodeType::kHidden) {
      computed.push_back(i);
    }
  }

  if (mode == NetworkMode::kFeedForward) {
    // Kahn's algorithm over the kept nodes; leftovers lie on a cycle.
    std::vector<int> pending(n, 0);
    std::vector<std::vector<int>> outgoing(n);
    for (int i : computed) {
      for (int c : incoming[i]) {
        const int from = g.node_index(g.connections[c].from);
        if (g.nodes[from].type == NodeType::kOutput || g.nodes[from].type == NodeType::kHidden) {
          ++pending[i];
          outgoing[from].push_back(i);
        }
      }
    }
    std::vector<int> order;
    for (int i : computed) {
      if (pending[i] == 0) order.push_back(i);
    }
    for (std::size_t next = 0; next < order.size(); ++next) {
      for (int to : outgoing[order[next]]) {
        if (--pending[to] == 0) order.push_back(to);
      }
    }
    if (order.size() != computed.size()) {
      fail("genome {}: has a cycle, so it cannot be decoded as a feed-forward network", g.id);
    }
    computed = std::move(order);
  }

  begin_.push_back(0);
  for (int i : computed) {
    std::vector<std::pair<int, float>> in;
    for (int c : incoming[i]) {
      in.emplace_back(column[g.node_index(g.connections[c].from)],
                      clamp_weight(g.connections[c].weight));
    }
    std::sort(in.begin(), in.end());
    for (const auto& [src, w] : in) {
      source_.push_back(src);
      weight_.push_back(w);
    }
    column_.push_back(column[i]);
    begin_.push_back(static_cast<int>(source_.size()));
  }
}

void Network::step(NetworkState& s) const {
  if (s.values_.cols() != columns_ || s.inputs_ != inputs_ || s.outputs_ != outputs_) {
    throw std::invalid_argument("Network::step: the state was made for another network");
  }
  const int stride = s.stride_;
  // The input columns are one contiguous run (column-major).
  clamp_inputs(s.values_.data(), static_cast<std::size_t>(stride) * inputs_);
  const bool recurrent = mode_ == NetworkMode::kRecurrent;
  run_network_kernel({begin_.data(), source_.data(), weight_.data(), column_.data(),
                      static_cast<int>(column_.size()), stride, recurrent, activation_,
                      s.values_.data(), recurrent ? s.next_.data() : s.values_.data()});
  // Recurrent mode computes nodes in column order, so the new values are one contiguous run.
  if (recurrent) {
    std::memcpy(s.values_.col(first_output()).data(), s.next_.data(),
                sizeof(float) * static_cast<std::size_t>(s.next_.size()));
  }
}

void Network::activate(NetworkState& s, std::span<const double> in, std::span<double> out) const {
  if (in.size() != std::size_t(inputs_) || out.size() != std::size_t(outputs_)) {
    throw std::invalid_argument("Network::activate: wrong number of inputs or outputs");
  }
  for (int i = 0; i < inputs_; ++i) s.values_(0, i) = static_cast<float>(in[i]);
  step(s);
  for (int j = 0; j < outputs_; ++j) out[j] = s.values_(0, first_output() + j);
}

NetworkState::NetworkState(const Network& net, int lanes)
    : lanes_(lanes),
      stride_(lanes <= Network::kSmallBlock
                  ? Network::kSmallBlock
                  : (lanes + Network::kBlock - 1) / Network::kBlock * Network::kBlock),
      inputs_(net.inputs()),
      outputs_(net.outputs()),
      first_output_(net.first_output()),
      has_bias_(net.has_bias()),
      bias_(net.bias()),
      values_(stride_, net.columns()),
      next_(net.mode() == NetworkMode::kRecurrent ? stride_ : 0,
            net.mode() == NetworkMode::kRecurrent ? net.columns() - net.first_output() : 0) {
  if (lanes < 1) throw std::invalid_argument("NetworkState: needs at least one lane");
  reset();
}

void NetworkState::reset() {
  values_.setZero();
  if (has_bias_) values_.col(inputs_).setConstant(bias_);
}

void NetworkState::reset_lane(int lane) {
  values_.row(lane).setZero();
  if (has_bias_) values_(lane, inputs_) = bias_;
}

}  // namespace forage::neat
