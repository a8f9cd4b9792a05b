#include "algorithms/registry.hpp"

#include "algorithms/cpfa/cpfa.hpp"
#include "algorithms/cpfa/cpfa_trainer.hpp"
#include "algorithms/ddsa/ddsa.hpp"
#include "algorithms/levy/levy.hpp"
#include "algorithms/neatfa/neatfa.hpp"
#include "algorithms/neatfa/neatfa_trainer.hpp"
#include "algorithms/random/random_walk.hpp"
#include "algorithms/training/trials_job.hpp"
#include "common/error.hpp"

namespace forage {

namespace {
// One line per algorithm.
const AlgorithmEntry kAlgorithms[] = {
    {"random", "correlated random walk that homes when holding a seed (the baseline)",
     make_random_walk},
    {"cpfa", "Central Place Foraging Algorithm (Hecker & Moses 2015), 7 parameters (--params)",
     make_cpfa, cpfa_trainer},
    {"ddsa", "deterministic interleaved square spirals around the nest (Fricke et al. 2016)",
     make_ddsa},
    {"neatfa", "recurrent neural controller evolved by NEAT (--genome FILE)",
     make_neatfa_from_settings, neatfa_trainer},
    {"levy", "Levy walk: power-law steps, homing with a seed (mu, step_scale_m; GA-tuned)",
     make_levy, levy_trainer},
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

std::vector<std::string> trainable_algorithm_names() {
  std::vector<std::string> names;
  for (const auto& e : kAlgorithms) {
    if (e.trainer) names.emplace_back(e.name);
  }
  return names;
}

const Trainer* find_trainer(const std::string& name) {
  for (const auto& e : kAlgorithms) {
    if (name == e.name) return e.trainer ? e.trainer() : nullptr;
  }
  return nullptr;
}

void register_algorithm_jobs() {
  register_trials_job(make_algorithm_from_map);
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

std::shared_ptr<const Algorithm> make_algorithm_from_map(
    const std::string& name, const std::map<std::string, std::string>& settings,
    const WorldConfig& world) {
  Settings s;
  for (const auto& [k, v] : settings) s.set(k, v);
  return make_algorithm(name, std::move(s), world);
}

}  // namespace forage
