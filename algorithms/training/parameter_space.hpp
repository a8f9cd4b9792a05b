#pragma once
// A parameter space: the real-valued, box-bounded parameters of an algorithm that a tuner
// searches (CPFA's seven, the Levy walk's two), how the GA draws its initial population, and
// the small TOML files that hold a set. A tuner sees genes (the values in the space's order);
// evaluations see settings (each parameter by its key), so that any algorithm with such
// parameters is tuned without the tuner knowing it.
#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace forage {

class Rng;
class Settings;
class TomlReader;

// How the GA draws a parameter for its initial population.
enum class InitialDraw { uniform, exponential };

struct ParameterInfo {
  const char* key;  // the setting and the name in parameter files
  const char* description;
  double lo, hi;
  InitialDraw draw = InitialDraw::uniform;
  double draw_rate = 0.0;  // for exponential draws (clamped to the bounds)
};

struct ParameterSpace {
  std::string algorithm;  // the registered algorithm the sets configure, e.g. "cpfa"
  std::string title;      // for the tuned file's comment, e.g. "CPFA"
  std::vector<ParameterInfo> parameters;
};

using Genes = std::vector<double>;

// Each gene clamped to its parameter's bounds.
Genes clamp_to_bounds(const ParameterSpace& space, Genes genes);
// A draw from the GA's initial distribution.
Genes draw_initial_genes(const ParameterSpace& space, Rng& rng);
// The settings that give the algorithm these values: each key with the shortest text that reads
// back as the same double.
std::map<std::string, std::string> genes_to_settings(const ParameterSpace& space,
                                                     const Genes& genes);
// A parameter file: `comment` (each line prefixed with "# "), then one `key = value` line per
// parameter, written so that reading them back gives the same doubles.
std::string format_parameter_file(const ParameterSpace& space, const Genes& genes,
                                  std::string_view comment);

// Reads every parameter of the space from `table` (a parameter file); a missing key, a key out of
// bounds or an unknown key is a UserError naming the parameter and the file.
Genes read_parameters(const ParameterSpace& space, TomlReader& table);
// `genes` with any parameter given as a setting (`--set mu=1.5`) over it.
Genes take_parameters(const ParameterSpace& space, Settings& settings, Genes genes);

}  // namespace forage
