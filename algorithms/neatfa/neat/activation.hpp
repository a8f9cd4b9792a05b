#pragma once
// The activation functions a network may use (one per network, on every hidden and output
// node). All are bounded, so a node's value can never become infinite or NaN.
#include <string>
#include <string_view>
#include <vector>

namespace forage::neat {

enum class Activation {
  kSteepenedSigmoid,  // 1 / (1 + exp(-4.9 x)): the NEAT paper's
  kSigmoid,           // 1 / (1 + exp(-x))
  kBipolarSigmoid,    // 2 / (1 + exp(-x)) - 1, in (-1, 1): NeatFA's (SPEC 2)
  kTanh,              // tanh(x)
};

// Names as written in configs: "steepened_sigmoid", "sigmoid", "bipolar_sigmoid", "tanh".
std::string_view activation_name(Activation a);
const std::vector<std::string>& activation_names();
// Precondition: `name` is one of activation_names() (configs are validated before this).
Activation activation_from_name(std::string_view name);

// Scalar reference of each function, used by tests and for documentation; the network applies
// vectorised versions of the same formulas.
double activate_scalar(Activation a, double x);

}  // namespace forage::neat
