// The NEAT phenome's hot path: one synchronous step of a NeatFA-sized recurrent network
// (16 inputs, 3 outputs, 31 hidden = 50 nodes, 251 connections) over B lanes.
// items/s = lane-steps/s. Target: >= 30 M at B = 60 on one core.
#include <benchmark/benchmark.h>

#include "algorithms/neatfa/neat/network.hpp"
#include "common/rng.hpp"

namespace {

using forage::neat::Genome;
using forage::neat::NodeType;

Genome neatfa_sized_genome() {
  constexpr int kInputs = 16, kOutputs = 3, kHidden = 31, kLinks = 251;
  forage::Rng rng(1);
  Genome g;
  for (int i = 0; i < kInputs; ++i) g.nodes.push_back({i, NodeType::kInput});
  for (int i = 0; i < kOutputs; ++i) g.nodes.push_back({kInputs + i, NodeType::kOutput});
  for (int i = 0; i < kHidden; ++i) g.nodes.push_back({kInputs + kOutputs + i, NodeType::kHidden});
  // Every hidden node feeds an output so that pruning keeps all 50 nodes.
  int64_t innovation = 0;
  for (int i = 0; i < kHidden; ++i) {
    g.connections.push_back(
        {innovation++, kInputs + kOutputs + i, kInputs + i % kOutputs, rng.uniform(-2, 2), true});
  }
  const int n = kInputs + kOutputs + kHidden;
  while (static_cast<int>(g.connections.size()) < kLinks) {
    const int from = static_cast<int>(rng.below(n));
    const int to = kInputs + static_cast<int>(rng.below(n - kInputs));
    if (g.has_connection(from, to)) continue;
    g.connections.push_back({innovation++, from, to, rng.uniform(-2, 2), true});
  }
  g.validate("bench genome");
  return g;
}

void BM_RecurrentStep(benchmark::State& st) {
  const forage::neat::Network net(neatfa_sized_genome(), forage::neat::Activation::kBipolarSigmoid,
                                  forage::neat::NetworkMode::kRecurrent);
  const int lanes = static_cast<int>(st.range(0));
  forage::neat::NetworkState state(net, lanes);
  forage::Rng rng(2);
  for (int l = 0; l < lanes; ++l) {
    for (int i = 0; i < 16; ++i) state.inputs()(l, i) = static_cast<float>(rng.uniform(-1, 1));
  }
  for (auto _ : st) {
    net.step(state);
    benchmark::DoNotOptimize(state.outputs()(0, 0));
  }
  st.SetItemsProcessed(st.iterations() * lanes);
  st.counters["connections"] = net.connections();
}
BENCHMARK(BM_RecurrentStep)->Arg(1)->Arg(16)->Arg(60)->Arg(64)->Arg(240);

void BM_Decode(benchmark::State& st) {
  const Genome g = neatfa_sized_genome();
  for (auto _ : st) {
    forage::neat::Network net(g, forage::neat::Activation::kBipolarSigmoid,
                              forage::neat::NetworkMode::kRecurrent);
    benchmark::DoNotOptimize(net.connections());
  }
}
BENCHMARK(BM_Decode);

}  // namespace
