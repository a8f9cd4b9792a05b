#include "algorithms/neatfa/neat/activation.hpp"

#include <cmath>
#include <stdexcept>
#include "common/portable_math.hpp"

namespace forage::neat {

std::string_view activation_name(Activation a) {
  return activation_names()[static_cast<int>(a)];
}

const std::vector<std::string>& activation_names() {
  // Order matches the enum.
  static const std::vector<std::string> names = {"steepened_sigmoid", "sigmoid", "bipolar_sigmoid",
                                                 "tanh"};
  return names;
}

Activation activation_from_name(std::string_view name) {
  const auto& names = activation_names();
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (names[i] == name) return static_cast<Activation>(i);
  }
  throw std::invalid_argument("unknown activation function: " + std::string(name));
}

double activate_scalar(Activation a, double x) {
  switch (a) {
    case Activation::kSteepenedSigmoid:
      return 1.0 / (1.0 + pmath::exp(-4.9 * x));
    case Activation::kSigmoid:
      return 1.0 / (1.0 + pmath::exp(-x));
    case Activation::kBipolarSigmoid:
      return 2.0 / (1.0 + pmath::exp(-x)) - 1.0;
    case Activation::kTanh:
      return 2.0 / (1.0 + pmath::exp(-2.0 * x)) - 1.0;
  }
  throw std::logic_error("activate_scalar: bad activation");
}

}  // namespace forage::neat
