#include "algorithms/cpfa/tuner.hpp"

namespace forage {

TuningResult run_cpfa_tuner(const TuningConfig& config, EvaluationBackend& backend,
                            TuningObserver* observer) {
  return config.kind == "ga" ? run_cpfa_ga(config, backend, observer)
                             : run_cpfa_nlopt(config, backend, observer);
}

}  // namespace forage
