// Genome JSON (champion.json, --genome FILE): parsed and validated, then, when accepted,
// decoded into a recurrent network and stepped, since the network builder relies on
// everything the validation promises (sorted unique ids, no dangling connection).
#include "algorithms/neatfa/neat/genome_io.hpp"
#include "algorithms/neatfa/neat/network.hpp"
#include "fuzz/fuzz_target.hpp"

using namespace forage;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  fuzz::expect_loaded_or_refused([&] {
    const neat::Genome g =
        neat::genome_from_json(parse_json(fuzz::text_of(data, size), "genome.json"), "genome.json");
    const neat::Network net(g, neat::Activation::kBipolarSigmoid, neat::NetworkMode::kRecurrent);
    neat::NetworkState state(net, 3);
    state.inputs().setConstant(0.5f);
    net.step(state);
    net.step(state);
  });
  return 0;
}
