#pragma once
// The seven CPFA parameters (SPEC 3), their bounds and the GA's initial draws, and the small
// TOML files that hold a parameter set (written by the tuners: parameter_space.hpp). Units are part
// of the names: omega is in radians (the CPFA-ARGoS XML files give degrees), lambda_pd is per
// simulated second, lambda_id per informed search step; the other two rates are the Poisson means
// of the nest decisions.
#include <filesystem>
#include <string>
#include <string_view>

#include "algorithms/training/parameter_space.hpp"
#include "common/settings.hpp"

namespace forage {

class TomlReader;

struct CpfaParams {
  double p_s = 0.504;             // probability of switching from travelling to searching
  double p_r = 0.001;             // probability of giving up the search, per step
  double omega_rad = 0.1222;      // uninformed search variation (stddev of the turn per step)
  double lambda_id = 0.28;        // rate of informed search decay, per informed step
  double lambda_sf = 4.27;        // rate of site fidelity (Poisson mean)
  double lambda_lp = 3.75;        // rate of laying pheromone (Poisson mean)
  double lambda_pd_per_s = 0.03;  // rate of pheromone decay
};

// The SPEC 3 table as the tuners' parameter space, in its order (the order of the genes): the
// bounds, the GA's initial draws, and the keys of parameter files and settings.
const ParameterSpace& cpfa_parameter_space();

// Reads the seven keys of a parameter table; a missing key, a key out of bounds or an unknown
// key is a UserError naming the parameter and the file.
CpfaParams read_cpfa_params(TomlReader& table);
CpfaParams load_cpfa_params(const std::filesystem::path& path);

// The directory of the shipped parameter sets (algorithms/cpfa/presets).
std::filesystem::path cpfa_preset_dir();
// `name_or_path` is a file, or the name of a shipped preset ("published", "iant-9").
std::filesystem::path resolve_cpfa_params_file(const std::string& name_or_path);

// The `params` setting (a file or preset name, default "published"), then any of the seven
// keys given as settings (`--set p_s=0.3`) over it.
CpfaParams take_cpfa_params(Settings& settings);

}  // namespace forage
