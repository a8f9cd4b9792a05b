// Every TOML loader on the same bytes: world configs, CPFA parameter files, CPFA tuning
// configs, NeatFA evolution configs and experiment definitions. One input reaches them all, so
// a corpus of any of these files exercises the others' error paths too.
#include "algorithms/cpfa/parameters.hpp"
#include "algorithms/neatfa/neatfa_evolution.hpp"
#include "algorithms/training/tuning/tuning_config.hpp"
#include "arena/config.hpp"
#include "arena/io/world_config.hpp"
#include "common/toml_reader.hpp"
#include "experiments/runner/experiment_spec.hpp"
#include "fuzz/fuzz_target.hpp"

using namespace forage;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  const std::string text = fuzz::text_of(data, size);
  fuzz::expect_loaded_or_refused([&] {
    TomlReader root = TomlReader::from_string(text, "world.toml");
    WorldConfig config;
    TomlReader world = root.table("world");
    read_world_config(world, config);
    root.finish();
  });
  fuzz::expect_loaded_or_refused([&] {
    TomlReader reader = TomlReader::from_string(text, "params.toml");
    read_cpfa_params(reader);
  });
  fuzz::expect_loaded_or_refused([&] { parse_tuning_config(text, "tuning.toml"); });
  fuzz::expect_loaded_or_refused([&] { read_neatfa_evolution_config(text, "evolution.toml"); });
  fuzz::expect_loaded_or_refused([&] { parse_experiment(text, "experiment.toml"); });
  return 0;
}
