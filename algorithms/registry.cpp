#include "algorithms/registry.hpp"

#include "algorithms/cpfa/cpfa.hpp"
#include "algorithms/cpfa/fitness.hpp"
#include "algorithms/ddsa/ddsa.hpp"
#include "algorithms/neatfa/neatfa.hpp"
#include "algorithms/neatfa/neatfa_evolution.hpp"
#include "algorithms/random/random_walk.hpp"
#include "common/error.hpp"

namespace forage {

namespace {
// One line per algorithm.
const AlgorithmEntry kAlgorithms[] = {
    {"random", "correlated random walk that homes when holding a seed (the baseline)",
     make_random_walk},
    {"cpfa", "Central Place Foraging Algorithm (Hecker & Moses 2015), 7 parameters (--params)",
     make_cpfa, register_cpfa_trial_job},
    {"ddsa", "deterministic interleaved square spirals around the nest (Fricke et al. 2016)",
     make_ddsa},
    {"neatfa", "recurrent neural controller evolved by NEAT (--genome FILE)",
     make_neatfa_from_settings, register_neatfa_jobs},
};
}  // namespace

std::span<const AlgorithmEntry> algorithm_entries() {
  return kAlgorithms;
}

std::vector<std::string> algorithm_names() {
  std::vector<std::string> names;
  for (const auto& e : kAlgorithms) names.emplace_back(e.name);
  return names;
}

void register_algorithm_jobs() {
  for (const auto& e : kAlgorithms) {
    if (e.register_jobs) e.register_jobs();
  }
}

std::shared_ptr<const Algorithm> make_algorithm(const std::string& name, Settings settings,
                                                const WorldConfig& world) {
  for (const auto& e : kAlgorithms) {
    if (name == e.name) {
      auto algorithm = e.make(settings, world);
      settings.finish(name);
      return algorithm;
    }
  }
  fail("unknown algorithm '{}' (expected one of: {})", name, fmt::join(algorithm_names(), ", "));
}

}  // namespace forage
