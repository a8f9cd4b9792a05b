#include "algorithms/cpfa/parameters.hpp"

#include <algorithm>

#include <fmt/format.h>

#include "arena/geometry.hpp"
#include "common/error.hpp"
#include "common/toml_reader.hpp"

namespace forage {
namespace {

// The SPEC 3 table, in gene order, and the field each parameter fills.
const ParameterSpace kSpace{"cpfa",
                            "CPFA",
                            {
                                {"p_s", "probability of switching to search", 0.0, 1.0},
                                {"p_r", "probability of returning to nest", 0.0, 1.0},
                                {"omega_rad", "uninformed search variation (rad)", 0.0, 4 * kPi},
                                {"lambda_id", "rate of informed search decay (per step)", 0.0, 20.0,
                                 InitialDraw::exponential, 5.0},
                                {"lambda_sf", "rate of site fidelity", 0.0, 20.0},
                                {"lambda_lp", "rate of laying pheromone", 0.0, 20.0},
                                {"lambda_pd_per_s", "rate of pheromone decay (per second)", 0.0,
                                 20.0, InitialDraw::exponential, 10.0},
                            }};

constexpr double CpfaParams::*kFields[] = {&CpfaParams::p_s,
                                           &CpfaParams::p_r,
                                           &CpfaParams::omega_rad,
                                           &CpfaParams::lambda_id,
                                           &CpfaParams::lambda_sf,
                                           &CpfaParams::lambda_lp,
                                           &CpfaParams::lambda_pd_per_s};

}  // namespace

const ParameterSpace& cpfa_parameter_space() {
  return kSpace;
}

namespace {

CpfaParams params_of(const Genes& genes) {
  CpfaParams params;
  for (std::size_t i = 0; i < std::size(kFields); ++i) params.*kFields[i] = genes[i];
  return params;
}

Genes genes_of(const CpfaParams& params) {
  Genes genes;
  for (const auto field : kFields) genes.push_back(params.*field);
  return genes;
}

}  // namespace

CpfaParams read_cpfa_params(TomlReader& table) {
  return params_of(read_parameters(kSpace, table));
}

CpfaParams load_cpfa_params(const std::filesystem::path& path) {
  TomlReader reader = TomlReader::from_file(path);
  return read_cpfa_params(reader);
}

std::filesystem::path cpfa_preset_dir() {
  return FORAGE_CPFA_PRESET_DIR;
}

std::filesystem::path resolve_cpfa_params_file(const std::string& name_or_path) {
  // An existing file wins; otherwise a bare word names a preset.
  const bool is_name =
      name_or_path.find('/') == std::string::npos && name_or_path.find('.') == std::string::npos;
  if (!is_name || std::filesystem::exists(name_or_path)) return name_or_path;
  const std::filesystem::path preset = cpfa_preset_dir() / (name_or_path + ".toml");
  if (!std::filesystem::exists(preset)) {
    fail("no CPFA preset '{}' in {} (pass a parameter file: --params FILE)", name_or_path,
         cpfa_preset_dir().string());
  }
  return preset;
}

CpfaParams take_cpfa_params(Settings& settings) {
  const CpfaParams file =
      load_cpfa_params(resolve_cpfa_params_file(settings.take_string("params", "published")));
  return params_of(take_parameters(kSpace, settings, genes_of(file)));
}

}  // namespace forage
