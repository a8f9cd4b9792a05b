// NEAT checkpoints (the "neat" member of a NeatFA run's checkpoint.json): parsed and
// validated, then, when accepted and small, resumed for one generation, since reproduction
// relies on everything the loader promises (counters beyond every id, species covering
// every genome once).
#include <span>

#include "algorithms/neatfa/neat/checkpoint.hpp"
#include "algorithms/neatfa/neat/evolution.hpp"
#include "algorithms/neatfa/neat/genome_io.hpp"
#include "fuzz/fuzz_target.hpp"

using namespace forage;

namespace {

// Fitness from the structure alone: deterministic, cheap, and different between genomes.
class SizeEvaluator final : public neat::Evaluator {
 public:
  void evaluate(std::span<const neat::Genome> genomes, std::span<const uint64_t>,
                std::span<double> fitness) override {
    for (std::size_t i = 0; i < genomes.size(); ++i) {
      fitness[i] = static_cast<double>(genomes[i].enabled_connections() % 7);
    }
  }
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  fuzz::expect_loaded_or_refused([&] {
    const nlohmann::json j = parse_json(fuzz::text_of(data, size), "checkpoint.json");
    neat::EvolutionState state = neat::checkpoint_from_json(j, "checkpoint.json");
    if (state.genomes.size() > 32) return;  // keep each input fast
    neat::Evolution evo(std::move(state));
    SizeEvaluator evaluator;
    evo.advance(evaluator);
    neat::checkpoint_from_json(evo.checkpoint(), "round trip");
  });
  return 0;
}
