#include "algorithms/cpfa/cpfa_trainer.hpp"

#include "algorithms/cpfa/parameters.hpp"
#include "algorithms/training/tuning/tuning_trainer.hpp"

namespace forage {

const Trainer* cpfa_trainer() {
  static const ParameterTrainer trainer(
      cpfa_parameter_space(),
      "Tune CPFA's seven parameters (GA or NLopt, per the config's [tuner] kind)");
  return &trainer;
}

}  // namespace forage
