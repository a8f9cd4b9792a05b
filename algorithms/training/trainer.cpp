#include "algorithms/training/trainer.hpp"

#include <sstream>

namespace forage {

std::string toml_text(const toml::table& table) {
  std::ostringstream ss;
  ss << toml::toml_formatter(table);
  return ss.str() + "\n";
}

}  // namespace forage
