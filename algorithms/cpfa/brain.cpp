#include "algorithms/cpfa/brain.hpp"

#include <algorithm>
#include <cmath>

#include "algorithms/cpfa/pheromone_choice.hpp"
#include "algorithms/cpfa/poisson.hpp"
#include "common/portable_math.hpp"

namespace forage {

CpfaModel make_cpfa_model(const CpfaParams& params, const CpfaConstants& constants,
                          const WorldConfig& world) {
  CpfaModel m;
  m.params = params;
  m.constants = constants;
  m.navigation = navigation_params_for(world);
  m.navigation.avoidance = constants.avoidance;
  m.decision_period_ticks = std::max(
      1, static_cast<int>(std::lround(world.ticks_per_second / constants.decisions_per_second)));
  m.nest_radius_m = world.nest_radius_m;
  return m;
}

std::string_view cpfa_state_name(CpfaState state) {
  switch (state) {
    case CpfaState::departing_uninformed:
      return "departing";
    case CpfaState::departing_to_site:
      return "departing to site";
    case CpfaState::departing_to_pheromone:
      return "departing to pheromone";
    case CpfaState::searching_uninformed:
      return "searching";
    case CpfaState::searching_informed:
      return "searching informed";
    case CpfaState::surveying:
      return "surveying";
    case CpfaState::returning:
      return "returning";
  }
  return "";
}

double informed_turn_stddev_rad(double omega_rad, double lambda_id, int informed_steps) {
  return omega_rad + (4 * kPi - omega_rad) * pmath::exp(-lambda_id * informed_steps);
}

CpfaBrain::CpfaBrain(const CpfaModel& model, const TrialContext& trial, int robot)
    : m_(&model),
      nav_(model.navigation),
      rng_(derive_seed(trial.trial_seed, {kTagController, static_cast<uint64_t>(robot)})),
      robot_(robot) {}

RobotCommand CpfaBrain::step(const RobotObservation& o, const World& world) {
  lay_this_tick_ = false;
  if (!started_) {
    started_ = true;
    depart_uninformed(o);
  }
  // The arena picks up and delivers by itself; the brain reacts to what happened last tick.
  if (o.picked_up) start_survey(o, world);
  advance(o, world);
  RobotCommand c = nav_.step(o);
  if (lay_this_tick_) {
    c.lay = LayPheromone::at_point;
    c.pheromone_point = site_;
  }
  c.looking = m_->constants.look_always || state_ == CpfaState::searching_uninformed ||
              state_ == CpfaState::searching_informed;
  return c;
}

void CpfaBrain::advance(const RobotObservation& o, const World& world) {
  switch (state_) {
    case CpfaState::departing_uninformed: {
      const bool decision = world.tick() % m_->decision_period_ticks == 0;
      if (decision && rng_.bernoulli(m_->params.p_s)) {
        search_heading_rad_ = o.heading_rad;
        start_search(CpfaState::searching_uninformed, o);
      } else if (nav_.arrived()) {
        nav_.go_to(random_edge_point(), o);
      }
      break;
    }
    case CpfaState::departing_to_site:
    case CpfaState::departing_to_pheromone:
      if (nav_.arrived()) {
        search_heading_rad_ = o.heading_rad;
        start_search(CpfaState::searching_informed, o);
      }
      break;
    case CpfaState::searching_uninformed:
    case CpfaState::searching_informed:
      if (!nav_.arrived()) break;
      if (rng_.bernoulli(m_->params.p_r)) {
        has_site_ = false;  // giving up: nothing to lay a pheromone for or come back to
        return_home(o);
      } else {
        take_search_step(o);
      }
      break;
    case CpfaState::surveying:
      if (!nav_.arrived()) break;
      if (++survey_turns_ < 4) {
        nav_.turn_to(wrap_angle(survey_turns_ * 0.5 * kPi));
      } else {
        return_home(o);
      }
      break;
    case CpfaState::returning:
      // Once the seed is home (it is delivered on entering the nest), or with nothing to bring:
      // on at the centre, or at the rim (return_to).
      if (o.holding) break;
      if (m_->constants.return_to == ReturnTo::centre ? nav_.arrived()
                                                      : o.position.norm() <= m_->nest_radius_m) {
        decide_in_nest(o, world);
      }
      break;
  }
}

void CpfaBrain::depart_uninformed(const RobotObservation& o) {
  state_ = CpfaState::departing_uninformed;
  nav_.go_to(random_edge_point(), o);
}

void CpfaBrain::depart_to(Vec2 point, CpfaState state, const RobotObservation& o) {
  state_ = state;
  nav_.go_to(point, o);
}

void CpfaBrain::start_search(CpfaState state, const RobotObservation& o) {
  state_ = state;
  informed_steps_ = 0;
  take_search_step(o);
}

void CpfaBrain::take_search_step(const RobotObservation& o) {
  const CpfaParams& p = m_->params;
  const double sigma = state_ == CpfaState::searching_informed
                           ? informed_turn_stddev_rad(p.omega_rad, p.lambda_id, informed_steps_++)
                           : p.omega_rad;
  const double heading = search_heading_rad_ + wrap_angle(rng_.normal(0.0, sigma));
  // The waypoint lies the arrival tolerance beyond the step, so that the robot drives the whole
  // step before the navigator counts it reached.
  const double reach = m_->constants.search_step_m + m_->navigation.arrival_tolerance_m;
  nav_.go_to(o.position + reach * unit(heading), o);
  // The walk continues from the direction actually taken (go_to deflects steps off the area).
  search_heading_rad_ = bearing(o.position, nav_.target());
}

void CpfaBrain::start_survey(const RobotObservation& o, const World& world) {
  state_ = CpfaState::surveying;
  has_site_ = true;
  site_ = o.position;  // where it believes it is (ErrorModels): what it will come back to
  // Counted by its own sensor, around where it really is.
  site_count_ = 1 + world.count_seeds_on_ground_around(robot_, m_->constants.site_radius_m);
  survey_turns_ = 0;
  nav_.turn_to(0.0);
}

void CpfaBrain::return_home(const RobotObservation& o) {
  state_ = CpfaState::returning;
  nav_.go_to({0.0, 0.0}, o);
}

void CpfaBrain::decide_in_nest(const RobotObservation& o, const World& world) {
  const CpfaParams& p = m_->params;
  if (has_site_) {
    lay_this_tick_ = poisson_cdf(site_count_, p.lambda_lp) > rng_.uniform();
    if (poisson_cdf(site_count_, p.lambda_sf) > rng_.uniform()) {
      depart_to(site_, CpfaState::departing_to_site, o);
      return;
    }
  }
  const std::optional<Vec2> own = lay_this_tick_ ? std::optional(site_) : std::nullopt;
  if (const auto marker = choose_pheromone(world.pheromones(), world.tick(), own, rng_)) {
    depart_to(*marker, CpfaState::departing_to_pheromone, o);
  } else {
    depart_uninformed(o);
  }
}

Vec2 CpfaBrain::random_edge_point() {
  const double h = m_->navigation.area_half_m;
  const double along = rng_.uniform(-h, h);
  switch (rng_.below(4)) {
    case 0:
      return {h, along};
    case 1:
      return {-h, along};
    case 2:
      return {along, h};
    default:
      return {along, -h};
  }
}

}  // namespace forage
