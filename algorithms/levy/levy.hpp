#pragma once
// The Levy-walk forager, a standard baseline of the swarm-foraging literature (Viswanathan et
// al. 1999; Fricke et al. 2016 compare DDSA against it): each robot searches by straight steps
// in uniformly random directions whose lengths follow a power law, P(l) ~ l^-mu for l >= l0 (the
// step scale), looking for seeds as it goes; holding one, it drives home, delivers on entering
// the nest, drives on to its centre (as CPFA and DDSA do) and walks again from there. mu near 1
// gives ballistic motion, mu = 3 Brownian motion; mu = 2 is the optimum for sparse, revisitable
// targets.
// Its two parameters are tuned by the shared GA (levy_params.hpp).
#include <memory>

#include "algorithms/training/trainer.hpp"
#include "arena/config.hpp"
#include "arena/controller.hpp"
#include "common/settings.hpp"

namespace forage {

// The registry's factory. Settings: params (a tuned file; default: mu 2, step scale 0.2 m),
// then mu and step_scale_m by name over it, avoidance ("rays" | "nearest") and return_to
// ("centre" | "rim").
std::shared_ptr<const Algorithm> make_levy(Settings& settings, const WorldConfig& world);

// Its trainer: the GA (or NLopt) over mu and step_scale_m.
const Trainer* levy_trainer();

}  // namespace forage
