#pragma once
// NeatFA's trainer (algorithms/training/trainer.hpp): NEAT evolution (neatfa_evolution.hpp).
//   budget keys (experiment scales): neatfa_population, neatfa_generations, neatfa_trials
//   artifact: champion.json, loaded by the setting `genome`
//   forage evolve neatfa --config FILE: an evolution configuration
#include "algorithms/training/trainer.hpp"

namespace forage {

const Trainer* neatfa_trainer();

}  // namespace forage
