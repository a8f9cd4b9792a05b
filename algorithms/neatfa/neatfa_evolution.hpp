#pragma once
// The evolution of NeatFA controllers (`forage evolve neatfa`): NEAT over genomes whose fitness
// is foraging fitness (1 per pick-up + 2 per delivery) of a swarm all running the genome.
//
// Fitness modes (`environments`):
//  - fresh: the mean over `trials` trials per distribution, each on an environment drawn from
//    the genome's own seed (experiments 1 and 2, the paper-era code);
//  - fixed: the sum over `trials` environments per distribution drawn once from the master
//    seed, the same for every genome of every generation (experiment 3);
//  - common: the mean over `trials` environments per distribution drawn afresh each
//    generation, the same for every genome of that generation (common random numbers:
//    selection compares genomes, not their luck with layouts).
//
// The champion. The best `champion_candidates` genomes (k, 3 by default) of each generation
// (by training fitness) are re-evaluated on `held_out_trials` environments per distribution
// that training never sees, the same all run; the champion is the best held-out score of the
// run (SPEC 2: the best training fitness of a run is mostly a lucky draw; the method study,
// results/neatfa/method, measured it). With k = 0, the champion is the best training fitness,
// as the first runs chose it.
//
// Files in the output folder, each replaced atomically:
//   config.toml         the configuration the run was started with
//   generations.csv     one row per evaluated generation (deterministic: byte-identical for
//                       any number of threads or processes); with held-out selection also
//                       the generation's best held-out score and the champion's
//   timing.csv          wall-clock seconds per generation (the only non-reproducible output)
//   champion.json/.dot  the best genome so far
//   checkpoint.json     everything needed to resume exactly (written after each evaluation,
//                       last, so that it never refers to outputs that are not on disk)
//   champion-eval.csv   the champion re-evaluated on fresh environments, once the run is done
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "algorithms/neatfa/neat/config.hpp"
#include "algorithms/neatfa/neat/genome.hpp"
#include "algorithms/neatfa/neatfa.hpp"
#include "arena/config.hpp"
#include "arena/physics.hpp"
#include "arena/trial.hpp"
#include "common/evaluation.hpp"

namespace forage {

struct NeatfaEvolutionConfig {
  std::string text;    // the TOML text it was read from: the evaluation context
  std::string source;  // its file name, for messages
  WorldConfig world;
  neat::Config neat;
  uint64_t seed = 1;
  int generations = 300;
  int robots = 6;
  std::vector<std::string> distributions{"semi-clustered"};
  int trials = 10;
  enum class Environments { fresh, fixed, common } environments = Environments::fresh;
  int champion_candidates = 3;  // 0: the champion is the best training fitness
  int held_out_trials = 10;     // per distribution
  int final_trials = 10;        // per distribution
  PhysicsKind physics = PhysicsKind::kinematic;
  NeatfaOptions controller;
};

// Reads the [evolution], [neat] and [world] tables; every key is validated.
NeatfaEvolutionConfig read_neatfa_evolution_config(const std::string& text,
                                                   const std::string& source);

// The trials a genome's fitness is measured on in `generation`.
std::vector<TrialSpec> neatfa_fitness_trials(const NeatfaEvolutionConfig& c, uint64_t genome_seed,
                                             int generation);

// The held-out environments champion candidates are scored on.
std::vector<TrialSpec> neatfa_held_out_trials(const NeatfaEvolutionConfig& c);

// The fresh environments the champion is re-evaluated on at the end.
std::vector<TrialSpec> neatfa_final_trials(const NeatfaEvolutionConfig& c);

enum class RunOutcome { finished, interrupted };

// Runs (or with `resume`, continues) an evolution into `out`. A folder already holding a run is
// refused without `resume`; a checkpoint whose configuration differs from `c` is refused.
RunOutcome run_neatfa_evolution(const NeatfaEvolutionConfig& c, const std::filesystem::path& out,
                                EvaluationBackend& backend, bool resume);

}  // namespace forage
