#pragma once
// Double pole balancing without velocities (Gruau et al. 1996; Stanley & Miikkulainen 2002,
// section 4.3): the cart of pole.hpp, but the network sees only the cart position and the two
// pole angles, so it must estimate the velocities itself (recurrence). The long pole starts at
// settings.initial_angle_degrees (4.5 in Gruau's protocol).
//
// Fitness is Gruau's damping fitness over a 1,000-decision trial, which rewards a calm cart
// rather than mere survival. A genome solves the task when it (the generation's champion)
// balances for settings.max_steps decisions (100,000) and then generalises: from at least 200 of
// the 625 start states of generalisation_starts() it balances for 1,000 decisions.
#include <vector>

#include "algorithms/neatfa/neat/config.hpp"
#include "algorithms/neatfa/neat/tasks/pole.hpp"
#include "algorithms/neatfa/neat/tasks/task.hpp"

namespace forage::neat::tasks {

// The fitness trial's length, the generalisation trials' length, and the generalisation
// score a solution needs.
constexpr int kGruauSteps = 1000;
constexpr int kGeneralisationSteps = 1000;
constexpr int kGeneralisationNeeded = 200;

// The NEAT paper's settings for this task (3 inputs + bias, 1 output, recurrent links and
// self-loops allowed, population 1,000, c3 = 3.0, threshold 4.0) with the rest of the original
// code's parameter file for it (p2nv.ne): the best 40% of a species breed, weights are
// perturbed by up to +-1.8, add-node 0.01, add-link 0.3, enable toggling 0.1, and the bias
// node holds 0.5, as that code feeds it. Measured in docs/neat.md: the bias of 0.5 alone
// took the mean from about 40,000 to 29,000 evaluations (a bias weight's perturbation then
// moves the output half as far).
Config pole_nv_config();

// Gruau's fitness of a trial that survived t of kGruauSteps decisions: 0.1 t / 1000, plus,
// when t >= 100, 0.9 x 0.75 / (sum over the last 100 decisions of |x| + |x'| + |theta1| +
// |theta1'|). `jiggle` holds that sum's terms, one per survived decision.
double gruau_fitness(const std::vector<double>& jiggle);
// A genome's fitness (never solved on its own: see champion_test_nv).
Outcome evaluate_pole_nv(const Genome& g, const Config& c, const PoleSettings& settings);

// The 625 start states: x, x', theta1 and theta1' each at 0.05, 0.25, 0.5, 0.75 and 0.95 of
// their ranges (+-2.16 m, +-1.35 m/s, +-3.6 degrees, +-8.6 degrees/s); the short pole at rest.
std::vector<CartPole::State> generalisation_starts();
// From each of those start states (and a fresh network state), the decisions the network
// survives, at most kGeneralisationSteps.
std::vector<int> generalisation_steps(const Genome& g, const Config& c, int integration_steps);
// How many of the start states the network balances for kGeneralisationSteps decisions.
int generalisation_score(const Genome& g, const Config& c, int integration_steps);
// The solution test: settings.max_steps decisions from the standard start, then the
// generalisation score.
ChampionVerdict champion_test_nv(const Genome& g, const Config& c, const PoleSettings& settings);
// evaluate_pole_nv and champion_test_nv as a benchmark task.
Task pole_nv_task(const Config& c, const PoleSettings& settings);

}  // namespace forage::neat::tasks
