#include "algorithms/cpfa/parameters.hpp"

#include <algorithm>
#include <sstream>

#include <fmt/format.h>

#include "arena/geometry.hpp"
#include "common/error.hpp"
#include "common/rng.hpp"
#include "common/toml_reader.hpp"

namespace forage {
namespace {

constexpr CpfaParamInfo kTable[kCpfaParamCount] = {
    {"p_s", "probability of switching to search", 0.0, 1.0, InitialDraw::uniform, 0.0,
     &CpfaParams::p_s},
    {"p_r", "probability of returning to nest", 0.0, 1.0, InitialDraw::uniform, 0.0,
     &CpfaParams::p_r},
    {"omega_rad", "uninformed search variation (rad)", 0.0, 4 * kPi, InitialDraw::uniform, 0.0,
     &CpfaParams::omega_rad},
    {"lambda_id", "rate of informed search decay (per step)", 0.0, 20.0, InitialDraw::exponential,
     5.0, &CpfaParams::lambda_id},
    {"lambda_sf", "rate of site fidelity", 0.0, 20.0, InitialDraw::uniform, 0.0,
     &CpfaParams::lambda_sf},
    {"lambda_lp", "rate of laying pheromone", 0.0, 20.0, InitialDraw::uniform, 0.0,
     &CpfaParams::lambda_lp},
    {"lambda_pd_per_s", "rate of pheromone decay (per second)", 0.0, 20.0, InitialDraw::exponential,
     10.0, &CpfaParams::lambda_pd_per_s},
};

}  // namespace

std::span<const CpfaParamInfo, kCpfaParamCount> cpfa_param_table() {
  return kTable;
}

CpfaGenes to_genes(const CpfaParams& params) {
  CpfaGenes g;
  for (int i = 0; i < kCpfaParamCount; ++i) g[i] = params.*kTable[i].field;
  return g;
}

CpfaParams from_genes(const CpfaGenes& genes) {
  CpfaParams p;
  for (int i = 0; i < kCpfaParamCount; ++i) p.*kTable[i].field = genes[i];
  return p;
}

CpfaGenes clamp_to_bounds(CpfaGenes genes) {
  for (int i = 0; i < kCpfaParamCount; ++i)
    genes[i] = std::clamp(genes[i], kTable[i].lo, kTable[i].hi);
  return genes;
}

CpfaGenes draw_initial_genes(Rng& rng) {
  CpfaGenes g;
  for (int i = 0; i < kCpfaParamCount; ++i) {
    const CpfaParamInfo& p = kTable[i];
    g[i] = p.draw == InitialDraw::uniform ? rng.uniform(p.lo, p.hi) : rng.exponential(p.draw_rate);
  }
  return clamp_to_bounds(g);
}

CpfaParams read_cpfa_params(TomlReader& table) {
  CpfaParams params;
  for (const CpfaParamInfo& p : kTable) {
    if (!table.get(p.key, params.*p.field, p.lo, p.hi)) {
      table.error(p.key, fmt::format("missing ({}, in [{}, {}])", p.description, p.lo, p.hi));
    }
  }
  table.finish();
  return params;
}

CpfaParams load_cpfa_params(const std::filesystem::path& path) {
  TomlReader reader = TomlReader::from_file(path);
  return read_cpfa_params(reader);
}

std::string format_cpfa_params(const CpfaParams& params, std::string_view comment) {
  std::string out;
  std::istringstream lines{std::string(comment)};
  for (std::string line; std::getline(lines, line);)
    out += line.empty() ? "#\n" : "# " + line + "\n";
  for (const CpfaParamInfo& p : kTable) {
    // {} is the shortest text that reads back as the same double.
    out += fmt::format("{} = {}  # {}\n", p.key, params.*p.field, p.description);
  }
  return out;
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
  CpfaParams params =
      load_cpfa_params(resolve_cpfa_params_file(settings.take_string("params", "published")));
  for (const CpfaParamInfo& p : kTable) {
    params.*p.field = settings.take_number(p.key, params.*p.field, p.lo, p.hi);
  }
  return params;
}

}  // namespace forage
