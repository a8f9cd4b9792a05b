#include "algorithms/neatfa/neat/network.hpp"

#include <algorithm>
#include <stdexcept>

#include "common/error.hpp"

namespace forage::neat {
namespace {

template <int kLanes>
using Block = Eigen::Array<float, kLanes, 1>;

// Inputs beyond this are clamped and weights too: sums of finite terms then stay finite.
constexpr float kValueLimit = 1e6f;

float clamp_weight(double w) {
  return static_cast<float>(std::clamp(w, double(-kValueLimit), double(kValueLimit)));
}

// The sigmoids are written as tanh (1 / (1 + exp(-a x)) = (1 + tanh(a x / 2)) / 2): Eigen's
// vectorised float tanh is a rational function, about three times cheaper than exp plus a
// division, and the activation is a third of a step's cost.
template <int kLanes>
Block<kLanes> activate_block(Activation a, const Block<kLanes>& x) {
  switch (a) {
    case Activation::kSteepenedSigmoid:
      return 0.5f + 0.5f * (2.45f * x).tanh();
    case Activation::kSigmoid:
      return 0.5f + 0.5f * (0.5f * x).tanh();
    case Activation::kBipolarSigmoid:
      return (0.5f * x).tanh();
    case Activation::kTanh:
      return x.tanh();
  }
  throw std::logic_error("activate_block: bad activation");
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
  for (int i = 0; i < inputs_; ++i) {
    auto col = s.values_.col(i);
    col = (col == col).select(col.max(-kValueLimit).min(kValueLimit), 0.0f);  // NaN -> 0
  }
  if (stride == kSmallBlock) {
    run_blocks<kSmallBlock>(s);
  } else {
    run_blocks<kBlock>(s);
  }
  // Recurrent mode computes nodes in column order, so the new values are one contiguous run.
  if (mode_ == NetworkMode::kRecurrent) {
    s.values_.middleCols(first_output(), static_cast<int>(column_.size())) = s.next_;
  }
}

// The hot loop: for each block of lanes, each computed node accumulates its weighted sources
// in SIMD registers (kLanes / packet-size independent accumulators, which hides the latency
// of the additions), then the block is activated in place.
template <int kLanes>
void Network::run_blocks(NetworkState& s) const {
  namespace ei = Eigen::internal;
  using Packet = typename ei::find_best_packet<float, kLanes>::type;
  constexpr int kWidth = ei::unpacket_traits<Packet>::size;
  constexpr int kPackets = kLanes / kWidth;
  static_assert(kPackets * kWidth == kLanes);

  const int stride = s.stride_;
  const bool recurrent = mode_ == NetworkMode::kRecurrent;
  const float* values = s.values_.data();
  float* out = recurrent ? s.next_.data() : s.values_.data();
  const int computed = static_cast<int>(column_.size());
  for (int base = 0; base < stride; base += kLanes) {
    for (int k = 0; k < computed; ++k) {
      Packet acc[kPackets];
      for (int p = 0; p < kPackets; ++p) acc[p] = ei::pset1<Packet>(0.0f);
      for (int c = begin_[k]; c < begin_[k + 1]; ++c) {
        const Packet w = ei::pset1<Packet>(weight_[c]);
        const float* src = values + std::size_t(source_[c]) * stride + base;
        for (int p = 0; p < kPackets; ++p) {
          acc[p] = ei::padd(acc[p], ei::pmul(w, ei::ploadu<Packet>(src + p * kWidth)));
        }
      }
      float* dst = out + std::size_t(recurrent ? k : column_[k]) * stride + base;
      for (int p = 0; p < kPackets; ++p) ei::pstoreu(dst + p * kWidth, acc[p]);
      Eigen::Map<Block<kLanes>> block(dst);
      block = activate_block<kLanes>(activation_, block);
    }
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
