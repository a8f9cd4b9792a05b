// The CPFA controller: its formulas, and each state transition of one robot in a small
// scripted world (a single robot, a chosen seed layout, parameters that force each choice).
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <memory>

#include "algorithms/cpfa/brain.hpp"
#include "algorithms/cpfa/pheromone_choice.hpp"
#include "algorithms/cpfa/poisson.hpp"

namespace forage {
namespace {

TEST(CpfaPoisson, MatchesTheClosedForm) {
  EXPECT_DOUBLE_EQ(poisson_cdf(0, 2.0), std::exp(-2.0));
  EXPECT_NEAR(poisson_cdf(3, 2.0), std::exp(-2.0) * (1 + 2 + 2 + 8.0 / 6), 1e-15);
  EXPECT_NEAR(poisson_cdf(4, 4.27), 0.576243, 1e-6);  // P(X <= 4), mean 4.27
  EXPECT_EQ(poisson_cdf(-1, 3.0), 0.0);
  // lambda = 0: every count certainly at least the mean; a huge lambda: never.
  EXPECT_DOUBLE_EQ(poisson_cdf(0, 0.0), 1.0);
  EXPECT_LT(poisson_cdf(1, 20.0), 1e-7);
  EXPECT_NEAR(poisson_cdf(100, 20.0), 1.0, 1e-12);
  for (int k = 0; k < 30; ++k) EXPECT_LE(poisson_cdf(k, 3.75), poisson_cdf(k + 1, 3.75));
}

TEST(CpfaInformedSearch, TurnWidthDecaysFrom4PiTowardOmega) {
  const double omega = 0.1222, lambda = 0.28;
  EXPECT_DOUBLE_EQ(informed_turn_stddev_rad(omega, lambda, 0), 4 * kPi);
  double previous = 4 * kPi;
  for (int t = 1; t < 100; ++t) {
    const double s = informed_turn_stddev_rad(omega, lambda, t);
    EXPECT_LT(s, previous);
    EXPECT_GT(s, omega);
    previous = s;
  }
  EXPECT_NEAR(informed_turn_stddev_rad(omega, lambda, 200), omega, 1e-12);
  EXPECT_NEAR(informed_turn_stddev_rad(omega, lambda, 5),
              omega + (4 * kPi - omega) * std::exp(-lambda * 5), 1e-12);
  // No decay: the informed walk stays as wide as it starts.
  EXPECT_DOUBLE_EQ(informed_turn_stddev_rad(omega, 0.0, 50), 4 * kPi);
}

TEST(CpfaPheromoneChoice, ProportionalToWeight) {
  const int tps = 16;
  const double decay = 0.05;
  PheromoneField field(5.0, decay, 0.001, tps);
  const Vec2 a{1, 0}, b{2, 0}, c{3, 0}, own{4, 0};
  field.lay(a, 0);
  field.lay(b, 10 * tps);
  field.lay(c, 20 * tps);
  const int64_t now = 30 * tps;
  const double w[4] = {std::exp(-decay * 30), std::exp(-decay * 20), std::exp(-decay * 10), 1.0};
  const double total = w[0] + w[1] + w[2] + w[3];
  Rng rng(12345);
  const int draws = 200000;
  int counts[4] = {0, 0, 0, 0};
  for (int i = 0; i < draws; ++i) {
    const Vec2 p = *choose_pheromone(field, now, own, rng);
    ++counts[static_cast<int>(p.x) - 1];
  }
  for (int k = 0; k < 4; ++k) {
    const double expected = w[k] / total;
    EXPECT_NEAR(counts[k] / double(draws), expected, 4 * std::sqrt(expected / draws)) << k;
  }
  // Without the robot's own new marker only the field's markers are chosen.
  for (int i = 0; i < 1000; ++i) EXPECT_LT(choose_pheromone(field, now, std::nullopt, rng)->x, 3.5);
  // An empty field and no new marker: nothing to follow.
  PheromoneField empty(5.0, decay, 0.001, tps);
  EXPECT_FALSE(choose_pheromone(empty, 0, std::nullopt, rng).has_value());
  EXPECT_EQ(*choose_pheromone(empty, 0, own, rng), own);
}

// One robot and one brain, stepped together.
class ScriptedTrial {
 public:
  ScriptedTrial(const CpfaParams& params, Distribution layout, uint64_t seed = 7,
                CpfaConstants constants = {}) {
    config_.distributions = {std::move(layout)};
    model_ = make_cpfa_model(params, constants, config_);
    WorldSetup ws;
    ws.config = &config_;
    ws.distribution = &config_.distributions[0];
    ws.robots = 1;
    ws.trial_seed = seed;
    ws.pheromone_decay_per_s = params.lambda_pd_per_s;
    world_ = std::make_unique<World>(ws);
    context_ = std::make_unique<StepContext>(*world_);
    brain_ = std::make_unique<CpfaBrain>(model_, TrialContext{seed, 1, world_.get()}, 0);
  }

  void step() {
    RobotObservation o;
    world_->observe(navigation_sensors(model_.navigation), {&o, 1}, *context_);
    last_ = o;
    const RobotCommand c = brain_->step(o, *world_);
    world_->step({&c, 1}, *context_);
  }
  // Steps until `done` holds (checked after each tick); false if it never did.
  bool run_until(const std::function<bool()>& done, int max_ticks = 16 * 600) {
    for (int t = 0; t < max_ticks; ++t) {
      step();
      if (done()) return true;
    }
    return false;
  }
  bool run_until_state(CpfaState s, int max_ticks = 16 * 600) {
    return run_until([&] { return brain_->state() == s; }, max_ticks);
  }
  // Runs until the robot delivers, then on until it decides (at the nest centre, SPEC 1).
  bool run_until_decided_after_delivery(int max_ticks = 16 * 240) {
    if (!run_until([&] { return last_.delivered; }, max_ticks)) return false;
    if (brain_->state() != CpfaState::returning) return false;  // decided at the rim
    return run_until([&] { return brain_->state() != CpfaState::returning; }, 16 * 30);
  }

  const World& world() const { return *world_; }
  const CpfaBrain& brain() const { return *brain_; }
  const RobotObservation& last_observation() const { return last_; }
  double heading() const { return world_->poses()[0].heading_rad; }
  Vec2 position() const { return world_->poses()[0].position; }

 private:
  WorldConfig config_;
  CpfaModel model_;
  std::unique_ptr<World> world_;
  std::unique_ptr<StepContext> context_;
  std::unique_ptr<CpfaBrain> brain_;
  RobotObservation last_;
};

// Dense single seeds: a searching robot picks one up within seconds.
Distribution dense_seeds() {
  return {"dense", {{1, 1500}}, {}};
}
Distribution one_seed() {
  return {"one", {{1, 1}}, {}};
}

bool on_edge(Vec2 t) {
  const double h = 5.0 - 0.085;
  return std::abs(std::abs(t.x) - h) < 1e-9 || std::abs(std::abs(t.y) - h) < 1e-9;
}

CpfaParams forcing(double p_s, double p_r, double lambda_sf, double lambda_lp) {
  CpfaParams p;
  p.p_s = p_s;
  p.p_r = p_r;
  p.lambda_sf = lambda_sf;
  p.lambda_lp = lambda_lp;
  return p;
}

TEST(CpfaStates, DepartsUninformedTowardAnEdgeAndKeepsTravellingWithoutPs) {
  ScriptedTrial t(forcing(0.0, 0.0, 20, 20), one_seed());
  t.step();
  EXPECT_EQ(t.brain().state(), CpfaState::departing_uninformed);
  EXPECT_TRUE(on_edge(t.brain().target()));
  // p_s = 0: it reaches the edge and draws another edge point, never searching.
  const Vec2 first = t.brain().target();
  EXPECT_TRUE(t.run_until([&] { return !(t.brain().target() == first); }, 16 * 200));
  EXPECT_EQ(t.brain().state(), CpfaState::departing_uninformed);
  EXPECT_TRUE(on_edge(t.brain().target()));
}

TEST(CpfaStates, SwitchesToSearchingAtADecisionTickWithProbabilityPs) {
  ScriptedTrial t(forcing(1.0, 0.0, 20, 20), one_seed());
  t.step();  // tick 0 is a decision tick
  EXPECT_EQ(t.brain().state(), CpfaState::searching_uninformed);
  // The walk's steps are 0.08 m long (the waypoint lies the arrival tolerance beyond).
  EXPECT_NEAR(distance(t.brain().target(), t.last_observation().position), 0.08 + 0.05, 1e-9);
}

TEST(CpfaStates, GivesUpWithPrAndComesHomeWithNothingRemembered) {
  ScriptedTrial t(forcing(1.0, 1.0, 0, 0), one_seed());
  ASSERT_TRUE(t.run_until_state(CpfaState::returning, 16 * 10));
  EXPECT_FALSE(t.brain().has_site());
  EXPECT_EQ(t.brain().target(), (Vec2{0, 0}));
  // In the nest: no pheromone, no site to return to, none to follow: uninformed departure.
  ASSERT_TRUE(t.run_until_state(CpfaState::departing_uninformed, 16 * 60));
  EXPECT_LE(t.last_observation().position.norm(), 0.25);
  EXPECT_EQ(t.world().pheromones().laid_total(), 0);
}

TEST(CpfaStates, PickupStartsASurveyOfFourHeadingsThenReturns) {
  ScriptedTrial t(forcing(1.0, 0.0, 20, 20), dense_seeds());
  ASSERT_TRUE(t.run_until_state(CpfaState::surveying, 16 * 120));
  EXPECT_TRUE(t.last_observation().picked_up);
  EXPECT_TRUE(t.brain().has_site());
  EXPECT_EQ(t.brain().site(), t.last_observation().position);
  EXPECT_EQ(t.brain().site_count(),
            1 + t.world().count_seeds_on_ground_within(t.brain().site(), 0.283));
  // The survey visits the headings 0, pi/2, pi, -pi/2 in that order, each within 0.1 rad,
  // turning in place.
  const Vec2 where = t.position();
  const double headings[4] = {0.0, kPi / 2, kPi, -kPi / 2};
  int reached = 0;
  while (t.brain().state() == CpfaState::surveying && reached < 4) {
    if (std::abs(wrap_angle(t.heading() - headings[reached])) <= 0.1 + 1e-9) ++reached;
    t.step();
  }
  EXPECT_EQ(reached, 4) << cpfa_state_name(t.brain().state()) << " at " << t.position().x << ", "
                        << t.position().y;
  EXPECT_LT(distance(t.position(), where), 1e-6);
  ASSERT_TRUE(t.run_until_state(CpfaState::returning, 16 * 10));
  EXPECT_EQ(t.brain().target(), (Vec2{0, 0}));
}

TEST(CpfaStates, SiteFidelityTakesTheRobotBackToSearchInformed) {
  // lambda_sf = 0: P(c; 0) = 1, so a robot that brings a seed home always returns to its site.
  ScriptedTrial t(forcing(1.0, 0.0, 0.0, 20), dense_seeds());
  ASSERT_TRUE(t.run_until_state(CpfaState::surveying, 16 * 120));
  const Vec2 site = t.brain().site();
  ASSERT_TRUE(t.run_until_decided_after_delivery());
  EXPECT_LE(t.position().norm(), 0.05 + 0.011) << "decided before reaching the nest centre";
  EXPECT_EQ(t.brain().state(), CpfaState::departing_to_site);
  EXPECT_EQ(t.brain().target(), site);
  EXPECT_EQ(t.world().pheromones().laid_total(), 0);  // lambda_lp = 20: P(c; 20) ~ 0
  // On the way back it may pick up another seed; otherwise it searches informed at the site.
  ASSERT_TRUE(t.run_until([&] { return t.brain().state() != CpfaState::departing_to_site; }));
  if (t.brain().state() == CpfaState::searching_informed) {
    EXPECT_LE(distance(t.last_observation().position, site), 0.05);
  } else {
    EXPECT_EQ(t.brain().state(), CpfaState::surveying);
  }
}

TEST(CpfaStates, LaysAPheromoneAtTheSiteAndFollowsOne) {
  // lambda_lp = 0: always lay; lambda_sf = 20: never return by fidelity; the only marker is the
  // robot's own, so it follows it to the site.
  ScriptedTrial t(forcing(1.0, 0.0, 20, 0.0), dense_seeds());
  ASSERT_TRUE(t.run_until_state(CpfaState::surveying, 16 * 120));
  const Vec2 site = t.brain().site();
  ASSERT_TRUE(t.run_until_decided_after_delivery());
  EXPECT_EQ(t.brain().state(), CpfaState::departing_to_pheromone);
  EXPECT_EQ(t.brain().target(), site);
  ASSERT_EQ(t.world().pheromones().size(), 1u);  // laid by this tick's command
  EXPECT_EQ(t.world().pheromones().position(0), site);
}

TEST(CpfaStates, WithoutFidelityOrPheromoneADeliveryLeadsToAnUninformedDeparture) {
  ScriptedTrial t(forcing(1.0, 0.0, 20, 20), dense_seeds());
  ASSERT_TRUE(t.run_until_decided_after_delivery());
  EXPECT_EQ(t.brain().state(), CpfaState::departing_uninformed);
  EXPECT_TRUE(on_edge(t.brain().target()));
}

// The first SPEC's rule (return_to = rim): the decision the moment the seed is delivered.
TEST(CpfaStates, AtTheRimTheRobotDecidesAsItDelivers) {
  CpfaConstants rim;
  rim.return_to = ReturnTo::rim;
  ScriptedTrial t(forcing(1.0, 0.0, 0.0, 20), dense_seeds(), 7, rim);
  ASSERT_TRUE(t.run_until([&] { return t.last_observation().delivered; }, 16 * 240));
  EXPECT_EQ(t.brain().state(), CpfaState::departing_to_site);
  EXPECT_GT(t.position().norm(), 0.2);
}

// SPEC 1: CPFA looks for seeds only while searching. With p_s = 0 a robot never searches: it
// drives edge to edge over a dense field of seeds and picks up none (with look = always, many).
TEST(CpfaStates, PicksUpOnlyWhileSearching) {
  ScriptedTrial never(forcing(0.0, 0.0, 20, 20), dense_seeds());
  for (int k = 0; k < 16 * 120; ++k) never.step();
  EXPECT_EQ(never.world().pickups(), 0);
  CpfaConstants always;
  always.look_always = true;
  ScriptedTrial looking(forcing(0.0, 0.0, 20, 20), dense_seeds(), 7, always);
  for (int k = 0; k < 16 * 120; ++k) looking.step();
  EXPECT_GT(looking.world().pickups(), 0);
}

// The decisions in the nest against the Poisson CDFs of SPEC 3, at intermediate probabilities:
// over many robots, the fraction that lays a pheromone (returns to its site) matches the mean
// of P(c; lambda_lp) (P(c; lambda_sf)) over their counts c, within four binomial deviations. A
// decision fed the wrong count, or the wrong rate, moves a fraction by more.
TEST(CpfaStates, NestDecisionsFollowThePoissonCdfs) {
  const double lambda_sf = 5.0, lambda_lp = 6.0;
  const int robots = 600;
  double expect_lay = 0, expect_site = 0, var_lay = 0, var_site = 0;
  int laid = 0, to_site = 0, n = 0;
  for (int k = 0; k < robots; ++k) {
    ScriptedTrial t(forcing(1.0, 0.0, lambda_sf, lambda_lp), dense_seeds(), 1000 + k);
    if (!t.run_until_state(CpfaState::surveying, 16 * 120)) continue;
    const int c = t.brain().site_count();
    if (!t.run_until_decided_after_delivery()) continue;
    const double p_lay = poisson_cdf(c, lambda_lp), p_site = poisson_cdf(c, lambda_sf);
    expect_lay += p_lay;
    expect_site += p_site;
    var_lay += p_lay * (1 - p_lay);
    var_site += p_site * (1 - p_site);
    laid += t.world().pheromones().laid_total() > 0;
    to_site += t.brain().state() == CpfaState::departing_to_site;
    ++n;
  }
  ASSERT_GT(n, robots * 9 / 10);
  EXPECT_NEAR(laid, expect_lay, 4 * std::sqrt(var_lay));
  EXPECT_NEAR(to_site, expect_site, 4 * std::sqrt(var_site));
  // The test has power: the decisions are neither certain nor impossible here.
  EXPECT_GT(expect_site, 0.2 * n);
  EXPECT_LT(expect_site, 0.9 * n);
}

}  // namespace
}  // namespace forage
