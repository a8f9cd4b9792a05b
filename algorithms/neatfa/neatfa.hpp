#pragma once
// NeatFA (SPEC 2): every robot runs the same recurrent NEAT network. Sixteen inputs (light
// eyes, range detectors, compass, holding, seed here, pheromone here, bias), three outputs
// (left wheel, right wheel, lay pheromone), the bipolar sigmoid, one synchronous step per tick.
// Pick-up and delivery are the only pre-programmed acts.
//
// One decoded network serves the whole batch: the robots of every trial in the batch are the
// lanes of one NetworkState, so each tick is a single vectorised step.
#include <memory>
#include <string>
#include <vector>

#include "algorithms/neatfa/neat/genome.hpp"
#include "arena/config.hpp"
#include "arena/controller.hpp"
#include "common/settings.hpp"

namespace forage {

struct NeatfaOptions {
  bool lay_pheromones = true;  // false: the pheromone ablation of experiment 2
  unsigned zeroed_inputs = 0;  // SensorGroup flags whose inputs are held at 0 (ablations)
};

// "light,range,compass,holding,seed,pheromone" -> SensorGroup flags; unknown names are errors.
unsigned parse_input_groups(const std::string& names);

// A genome that is not 16 inputs / 3 outputs is a UserError naming `where`.
std::shared_ptr<const Algorithm> make_neatfa(const neat::Genome& genome,
                                             const NeatfaOptions& options, const WorldConfig& world,
                                             const std::string& where = "genome");

// Registry entry. Settings: genome (a genome JSON file; default the committed general
// controller, results/neatfa/general/champion.json), lay_pheromones, zero_inputs, and for
// benchmarks synthetic_nodes / synthetic_connections (a random network of that size).
std::shared_ptr<const Algorithm> make_neatfa_from_settings(Settings& settings,
                                                           const WorldConfig& world);

// The committed general controller's path (the default genome).
std::string default_neatfa_genome_path();

}  // namespace forage
