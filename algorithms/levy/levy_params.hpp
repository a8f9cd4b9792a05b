#pragma once
// The Levy walk's two parameters: their bounds (the tuners' parameter space) and the files that
// hold a tuned set (best.toml of `forage evolve levy`).
#include <filesystem>

#include "algorithms/training/parameter_space.hpp"
#include "common/settings.hpp"

namespace forage {

struct LevyParams {
  double mu = 2.0;            // exponent of the step-length power law, in (1, 3]
  double step_scale_m = 0.2;  // the shortest step, l0
};

const ParameterSpace& levy_parameter_space();

// The `params` setting (a tuned file; absent: the defaults above), then mu and step_scale_m by
// name over it. A missing, unknown or out-of-bounds key is a UserError naming the file.
LevyParams take_levy_params(Settings& settings);

// One step length drawn from the power law P(l) ~ l^-mu for l >= l0, by inversion of its tail
// P(L > l) = (l / l0)^-(mu - 1): l0 u^(-1/(mu-1)) for u uniform in (0, 1], capped at longest_m
// (a longer step would only end at the wall).
double levy_step_length(const LevyParams& params, double u, double longest_m);

}  // namespace forage
