#pragma once
// The phenome: a genome decoded into flat arrays (SharpNEAT-style), immutable, and stepped on
// separate NetworkState objects, each holding B independent copies ("lanes") of the node
// values. The inner loop runs across lanes, so one call advances e.g. 60 robots at once.
//
//   neat::Network net(genome, config.activation, neat::NetworkMode::kRecurrent);
//   neat::NetworkState state(net, 60);
//   state.inputs() = ...;        // lanes x inputs (column i: input i of every lane)
//   net.step(state);
//   use(state.outputs());        // lanes x outputs
//
// Node columns: inputs (0..inputs-1), the bias node if the genome has one (a constant, 1 unless
// the network is built with another value), the
// outputs, then the hidden nodes that can influence an output (others are pruned: they
// cannot change any output). Values are floats.
//
// Timing. kFeedForward: nodes are computed in topological order, so outputs depend on this
// step's inputs only; a cyclic genome is an error. kRecurrent: one synchronous step, each
// non-input node computes f(sum of w * source value) where an input source gives this step's
// input and every other source gives its value from the previous step. An input reaches a node
// one hop away in the same step; every further hop adds one step of delay (input -> hidden ->
// output: the output sees the input one step later). State starts at 0 (but the bias).
//
// Inputs are sanitised in place (NaN -> 0, clamped to +-1e6) and every activation is bounded,
// so NaN or infinity never reaches an output. Sums and activations are computed in float by
// network_kernel.cpp, the same bits at every SIMD level, within a few float ulps of
// activate_scalar(). Lanes are independent: a lane's results are bit-identical whatever B is
// and whatever the other lanes hold.
#include <span>
#include <vector>

#include <Eigen/Core>

#include "algorithms/neatfa/neat/activation.hpp"
#include "algorithms/neatfa/neat/genome.hpp"

namespace forage::neat {

enum class NetworkMode { kFeedForward, kRecurrent };

class NetworkState;

class Network {
 public:
  // Lanes are processed in blocks of kBlock (a state's lane count is padded up to a multiple
  // of it); states of at most kSmallBlock lanes (one AVX-512 vector) use blocks of that size
  // instead, so that one-lane use (e.g. a control task) does not pay for 32.
  static constexpr int kBlock = 32;
  static constexpr int kSmallBlock = 16;

  // A UserError if mode is kFeedForward and a cycle can influence an output. `bias` is the bias
  // node's constant value.
  Network(const Genome& genome, Activation activation, NetworkMode mode, double bias = 1.0);

  // Advances every lane of `state` (made for this network) one step.
  void step(NetworkState& state) const;
  // Lane 0 only: copies `in` (inputs() values) in, steps, copies the outputs to `out`.
  void activate(NetworkState& state, std::span<const double> in, std::span<double> out) const;

  int inputs() const { return inputs_; }
  int outputs() const { return outputs_; }
  int columns() const { return columns_; }  // nodes kept, inputs and bias included
  int connections() const { return static_cast<int>(source_.size()); }
  bool has_bias() const { return has_bias_; }
  float bias() const { return bias_; }
  NetworkMode mode() const { return mode_; }
  Activation activation() const { return activation_; }

 private:
  friend class NetworkState;
  int first_output() const { return inputs_ + (has_bias_ ? 1 : 0); }

  Activation activation_;
  NetworkMode mode_;
  int inputs_ = 0;
  int outputs_ = 0;
  bool has_bias_ = false;
  float bias_ = 1.0f;
  int columns_ = 0;
  // Computed nodes in evaluation order: column, and their incoming connections
  // [begin[k], begin[k+1]) as source columns and weights (sorted by source for locality).
  std::vector<int> column_;
  std::vector<int> begin_;
  std::vector<int> source_;
  std::vector<float> weight_;
};

class NetworkState {
 public:
  NetworkState(const Network& net, int lanes);

  int lanes() const { return lanes_; }
  // lanes x inputs, to be written before each step.
  Eigen::Block<Eigen::ArrayXXf> inputs() { return values_.block(0, 0, lanes_, inputs_); }
  // lanes x outputs, as of the last step.
  Eigen::Block<const Eigen::ArrayXXf> outputs() const {
    return values_.block(0, first_output_, lanes_, outputs_);
  }
  // Back to the initial state (all 0, the bias node at its value): every lane, or one.
  void reset();
  void reset_lane(int lane);

 private:
  friend class Network;
  int lanes_;
  int stride_;  // lanes padded to kSmallBlock or a multiple of kBlock
  int inputs_;
  int outputs_;
  int first_output_;
  bool has_bias_;
  float bias_;
  Eigen::ArrayXXf values_;  // stride x columns
  Eigen::ArrayXXf next_;    // stride x computed nodes (recurrent mode's new values)
};

}  // namespace forage::neat
