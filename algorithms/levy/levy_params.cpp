#include "algorithms/levy/levy_params.hpp"

#include <algorithm>
#include <cmath>

#include "common/portable_math.hpp"
#include "common/toml_reader.hpp"

namespace forage {
namespace {

// mu stays above 1, where the power law stops being normalisable (steps without a bound).
const ParameterSpace kSpace{"levy",
                            "Levy walk",
                            {
                                {"mu", "exponent of the step-length power law", 1.1, 3.0},
                                {"step_scale_m", "shortest step (m)", 0.02, 5.0},
                            }};

}  // namespace

const ParameterSpace& levy_parameter_space() {
  return kSpace;
}

LevyParams take_levy_params(Settings& settings) {
  const LevyParams defaults;
  Genes genes{defaults.mu, defaults.step_scale_m};
  if (const auto file = settings.take("params")) {
    TomlReader t = TomlReader::from_file(*file);
    genes = read_parameters(kSpace, t);
  }
  genes = take_parameters(kSpace, settings, std::move(genes));
  return {genes[0], genes[1]};
}

double levy_step_length(const LevyParams& p, double u, double longest_m) {
  return std::min(p.step_scale_m * pmath::pow(u, -1.0 / (p.mu - 1.0)), longest_m);
}

}  // namespace forage
