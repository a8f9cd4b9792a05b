#pragma once
// One CPFA robot (SPEC 3): a state machine over the shared Navigator. The brain runs every tick;
// the probabilistic choice of departing robots (p_s) is taken at the decision ticks (twice per
// simulated second), and the walk takes its next step whenever the previous one is complete
// (a straight step is one decision period of driving). It looks for seeds only while
// searching, and a returning robot drives on to the nest centre before it decides.
#include <cstdint>
#include <string_view>

#include "algorithms/cpfa/parameters.hpp"
#include "algorithms/navigation/navigation.hpp"
#include "arena/controller.hpp"
#include "common/rng.hpp"

namespace forage {

// The numbers of SPEC 3 that the GA does not evolve.
struct CpfaConstants {
  double search_step_m = 0.08;
  double site_radius_m = 0.283;  // the seeds counted around a pickup
  double decisions_per_second = 2.0;
  double original_pickup_radius_m =
      0.13;  // CPFA-ARGoS's, checked at each decision (rules = originals)
  ReturnTo return_to = ReturnTo::centre;
  bool look_always = false;  // look for seeds in every state (the first SPEC's rule)
  Avoidance avoidance = Avoidance::rays;
};

// Everything a brain reads; one per configured algorithm, shared by all its robots.
struct CpfaModel {
  CpfaParams params;
  CpfaConstants constants;
  NavigationParams navigation;
  int decision_period_ticks = 8;
  double nest_radius_m = 0.25;
};

CpfaModel make_cpfa_model(const CpfaParams& params, const CpfaConstants& constants,
                          const WorldConfig& world);

enum class CpfaState : uint8_t {
  departing_uninformed,
  departing_to_site,       // site fidelity
  departing_to_pheromone,  // recruited by a pheromone
  searching_uninformed,
  searching_informed,
  surveying,
  returning,
};
std::string_view cpfa_state_name(CpfaState state);

// The informed walk's turn stddev after t informed steps: omega + (4 pi - omega) exp(-lambda t).
double informed_turn_stddev_rad(double omega_rad, double lambda_id, int informed_steps);

class CpfaBrain {
 public:
  CpfaBrain(const CpfaModel& model, const TrialContext& trial, int robot);

  RobotCommand step(const RobotObservation& o, const World& world);

  CpfaState state() const { return state_; }
  std::string_view state_name() const { return cpfa_state_name(state_); }
  // The remembered site: where the last seed was picked up and its count c (none after giving
  // up).
  bool has_site() const { return has_site_; }
  Vec2 site() const { return site_; }
  int site_count() const { return site_count_; }
  Vec2 target() const { return nav_.target(); }

 private:
  void advance(const RobotObservation& o, const World& world);
  void depart_uninformed(const RobotObservation& o);
  void depart_to(Vec2 point, CpfaState state, const RobotObservation& o);
  void start_search(CpfaState state, const RobotObservation& o);
  void take_search_step(const RobotObservation& o);
  void start_survey(const RobotObservation& o, const World& world);
  void return_home(const RobotObservation& o);
  void decide_in_nest(const RobotObservation& o, const World& world);
  Vec2 random_edge_point();

  const CpfaModel* m_;
  Navigator nav_;
  Rng rng_;
  int robot_;  // its index in the world, for its own seed sensor
  CpfaState state_ = CpfaState::departing_uninformed;
  bool started_ = false;
  bool lay_this_tick_ = false;
  double search_heading_rad_ = 0.0;  // direction of the walk's last step
  int informed_steps_ = 0;
  int survey_turns_ = 0;
  bool has_site_ = false;
  Vec2 site_;
  int site_count_ = 0;
};

}  // namespace forage
