#include "algorithms/training/parameter_space.hpp"

#include <algorithm>
#include <sstream>

#include <fmt/format.h>

#include "common/rng.hpp"
#include "common/settings.hpp"
#include "common/toml_reader.hpp"

namespace forage {

Genes clamp_to_bounds(const ParameterSpace& space, Genes genes) {
  for (std::size_t i = 0; i < genes.size(); ++i) {
    genes[i] = std::clamp(genes[i], space.parameters[i].lo, space.parameters[i].hi);
  }
  return genes;
}

Genes draw_initial_genes(const ParameterSpace& space, Rng& rng) {
  Genes g;
  for (const ParameterInfo& p : space.parameters) {
    g.push_back(p.draw == InitialDraw::uniform ? rng.uniform(p.lo, p.hi)
                                               : rng.exponential(p.draw_rate));
  }
  return clamp_to_bounds(space, std::move(g));
}

std::map<std::string, std::string> genes_to_settings(const ParameterSpace& space,
                                                     const Genes& genes) {
  std::map<std::string, std::string> settings;
  // {} is the shortest text that reads back as the same double.
  for (std::size_t i = 0; i < genes.size(); ++i) {
    settings[space.parameters[i].key] = fmt::format("{}", genes[i]);
  }
  return settings;
}

std::string format_parameter_file(const ParameterSpace& space, const Genes& genes,
                                  std::string_view comment) {
  std::string out;
  std::istringstream lines{std::string(comment)};
  for (std::string line; std::getline(lines, line);) {
    out += line.empty() ? "#\n" : "# " + line + "\n";
  }
  for (std::size_t i = 0; i < genes.size(); ++i) {
    const ParameterInfo& p = space.parameters[i];
    out += fmt::format("{} = {}  # {}\n", p.key, genes[i], p.description);
  }
  return out;
}

Genes read_parameters(const ParameterSpace& space, TomlReader& table) {
  Genes genes;
  for (const ParameterInfo& p : space.parameters) {
    double value = 0.0;
    if (!table.get(p.key, value, p.lo, p.hi)) {
      table.error(p.key, fmt::format("missing ({}, in [{}, {}])", p.description, p.lo, p.hi));
    }
    genes.push_back(value);
  }
  table.finish();
  return genes;
}

Genes take_parameters(const ParameterSpace& space, Settings& settings, Genes genes) {
  for (std::size_t i = 0; i < genes.size(); ++i) {
    const ParameterInfo& p = space.parameters[i];
    genes[i] = settings.take_number(p.key, genes[i], p.lo, p.hi);
  }
  return genes;
}

}  // namespace forage
