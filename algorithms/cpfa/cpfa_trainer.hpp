#pragma once
// CPFA's trainer: the GA of SPEC 3 (or an NLopt optimiser) over its seven parameters
// (algorithms/training/tuning/tuning_trainer.hpp).
#include "algorithms/training/trainer.hpp"

namespace forage {

const Trainer* cpfa_trainer();

}  // namespace forage
