#pragma once
// The algorithm registry: a name -> a factory. Adding an algorithm is one folder under
// algorithms/ and one line in registry.cpp (docs/adding-an-algorithm.md).
#include <memory>
#include <span>
#include <string>
#include <vector>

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
  // Registers the evaluation job kinds of the algorithm's trainer (nullptr: none), so that any
  // process, e.g. an MPI worker rank, can run them.
  void (*register_jobs)() = nullptr;
};

std::span<const AlgorithmEntry> algorithm_entries();
std::vector<std::string> algorithm_names();
void register_algorithm_jobs();

// Unknown names and unknown or invalid settings are UserErrors.
std::shared_ptr<const Algorithm> make_algorithm(const std::string& name, Settings settings,
                                                const WorldConfig& world);

}  // namespace forage
