#include "algorithms/training/tuning/tuner.hpp"

namespace forage {

TuningResult run_tuner(const ParameterSpace& space, const TuningConfig& config,
                       EvaluationBackend& backend, TuningObserver* observer,
                       const TuningProgress* resume) {
  return config.kind == "ga" ? run_ga(space, config, backend, observer, resume)
                             : run_nlopt(space, config, backend, observer, resume);
}

}  // namespace forage
