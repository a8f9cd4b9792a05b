#pragma once
// The algorithm registry: a name -> a factory, and for an algorithm that is trained, its
// trainer (training/trainer.hpp). Adding an algorithm is one folder under algorithms/ and its
// line in registry.cpp (docs/adding-an-algorithm.md).
#include <map>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "algorithms/training/trainer.hpp"
#include "arena/config.hpp"
#include "arena/controller.hpp"
#include "common/settings.hpp"

namespace forage {

struct AlgorithmEntry {
  const char* name;
  const char* summary;
  // Builds the algorithm from its settings; takes the keys it knows (Settings::finish is called
  // by make_algorithm afterwards).
  std::shared_ptr<const Algorithm> (*make)(Settings& settings, const WorldConfig& world);
  // The algorithm's trainer (nullptr: it is not trained).
  const Trainer* (*trainer)() = nullptr;
};

std::span<const AlgorithmEntry> algorithm_entries();
std::vector<std::string> algorithm_names();
// The algorithms that have a trainer, in registry order.
std::vector<std::string> trainable_algorithm_names();
// The trainer of `name`; nullptr if it has none (or is unknown).
const Trainer* find_trainer(const std::string& name);

// Registers the evaluation job (training/trials_job.hpp) with this registry's factories: what a
// process, e.g. an MPI worker rank, must do before it evaluates.
void register_algorithm_jobs();

// Unknown names and unknown or invalid settings are UserErrors.
std::shared_ptr<const Algorithm> make_algorithm(const std::string& name, Settings settings,
                                                const WorldConfig& world);
// The same from settings as data (an experiment file's, an evaluation payload's).
std::shared_ptr<const Algorithm> make_algorithm_from_map(
    const std::string& name, const std::map<std::string, std::string>& settings,
    const WorldConfig& world);

}  // namespace forage
