#pragma once
// The seven CPFA parameters (SPEC 3), their bounds and the GA's initial draws, and the small
// TOML files that hold a parameter set. Units are part of the names: omega is in radians (the
// CPFA-ARGoS XML files give degrees), lambda_pd is per simulated second, lambda_id per
// informed search step; the other two rates are the Poisson means of the nest decisions.
#include <array>
#include <filesystem>
#include <span>
#include <string>
#include <string_view>

#include "common/settings.hpp"

namespace forage {

class Rng;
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

inline constexpr int kCpfaParamCount = 7;
using CpfaGenes = std::array<double, kCpfaParamCount>;

// How the GA draws a parameter for its initial population.
enum class InitialDraw { uniform, exponential };

struct CpfaParamInfo {
  const char* key;  // the name in parameter files
  const char* description;
  double lo, hi;
  InitialDraw draw;
  double draw_rate;  // for exponential draws (clamped to the bounds)
  double CpfaParams::*field;
};

// The SPEC 3 table, in its order (the order of the genes).
std::span<const CpfaParamInfo, kCpfaParamCount> cpfa_param_table();

CpfaGenes to_genes(const CpfaParams& params);
CpfaParams from_genes(const CpfaGenes& genes);
// Each gene clamped to its parameter's bounds.
CpfaGenes clamp_to_bounds(CpfaGenes genes);
// A draw from the GA's initial distribution (SPEC 3 table).
CpfaGenes draw_initial_genes(Rng& rng);

// Reads the seven keys of a parameter table; a missing key, a key out of bounds or an unknown
// key is a UserError naming the parameter and the file.
CpfaParams read_cpfa_params(TomlReader& table);
CpfaParams load_cpfa_params(const std::filesystem::path& path);
// A parameter file: `comment` (each line prefixed with "# "), then the seven keys, written so
// that reading them back gives the same doubles.
std::string format_cpfa_params(const CpfaParams& params, std::string_view comment);

// The directory of the shipped parameter sets (algorithms/cpfa/presets).
std::filesystem::path cpfa_preset_dir();
// `name_or_path` is a file, or the name of a shipped preset ("published", "iant-9").
std::filesystem::path resolve_cpfa_params_file(const std::string& name_or_path);

// The `params` setting (a file or preset name, default "published"), then any of the seven
// keys given as settings (`--set p_s=0.3`) over it.
CpfaParams take_cpfa_params(Settings& settings);

}  // namespace forage
