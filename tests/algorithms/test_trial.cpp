#include <gtest/gtest.h>

#include "algorithms/registry.hpp"
#include "arena/trial.hpp"

namespace forage {
namespace {

struct Fixture {
  WorldConfig world;
  std::shared_ptr<const Algorithm> algorithm;
  BatchSetup setup;
  std::vector<TrialSpec> specs;

  explicit Fixture(PhysicsKind physics = PhysicsKind::kinematic, int trials = 4) {
    world.duration_s = 120;
    algorithm = make_algorithm("random", {}, world);
    setup = {&world, 6, physics, 0};
    for (int k = 0; k < trials; ++k)
      specs.push_back({trial_seed(99, k), &world.distribution("clustered")});
  }
};

bool same(const TrialResult& a, const TrialResult& b) {
  return a.seed == b.seed && a.pickups == b.pickups && a.deliveries == b.deliveries &&
         a.ticks == b.ticks && a.last_delivery_tick == b.last_delivery_tick &&
         a.fitness == b.fitness;
}

TEST(Trial, ResultsDoNotDependOnThreadsOrBatching) {
  Fixture f;
  const auto serial = run_trials(*f.algorithm, f.setup, f.specs, 1, 1);
  const auto lockstep = run_trials(*f.algorithm, f.setup, f.specs, 1, 4);
  const auto threaded = run_trials(*f.algorithm, f.setup, f.specs, 2);
  ASSERT_EQ(serial.size(), 4u);
  for (int k = 0; k < 4; ++k) {
    EXPECT_TRUE(same(serial[k], lockstep[k])) << k;
    EXPECT_TRUE(same(serial[k], threaded[k])) << k;
  }
  EXPECT_FALSE(same(serial[0], serial[1]));
}

// Every error model on: the noise comes from per-robot streams of (trial, kind, robot, tick), so
// threads and lockstep batches give the same trials; and the errors do change them.
TEST(Trial, ErrorModelsDoNotDependOnThreadsOrBatching) {
  for (const char* name : {"cpfa", "neatfa", "ddsa"}) {
    Fixture clean;
    WorldConfig& world = clean.world;
    world.errors = {0.05, 0.05, 0.2, 0.1, 0.1, 600.0};
    const auto algorithm = make_algorithm(name, {}, world);
    const auto serial = run_trials(*algorithm, clean.setup, clean.specs, 1, 1);
    const auto lockstep = run_trials(*algorithm, clean.setup, clean.specs, 1, 4);
    const auto threaded = run_trials(*algorithm, clean.setup, clean.specs, 2);
    for (int k = 0; k < 4; ++k) {
      EXPECT_TRUE(same(serial[k], lockstep[k])) << name << " " << k;
      EXPECT_TRUE(same(serial[k], threaded[k])) << name << " " << k;
    }
    world.errors = {};
    const auto without = run_trials(*make_algorithm(name, {}, world), clean.setup, clean.specs, 1);
    int differ = 0;
    for (int k = 0; k < 4; ++k) differ += !same(serial[k], without[k]);
    EXPECT_GT(differ, 0) << name << ": the errors changed nothing";
  }
}

TEST(Trial, ADetectionErrorOfOneCollectsNothing) {
  Fixture f;
  f.world.errors.detection_miss = 1.0;
  for (const char* name : {"cpfa", "ddsa", "neatfa", "levy", "random"}) {
    for (const auto& r : run_trials(*make_algorithm(name, {}, f.world), f.setup, f.specs, 2)) {
      EXPECT_EQ(r.pickups, 0) << name;
    }
  }
}

TEST(Trial, BothEnginesAreDeterministic) {
  for (PhysicsKind p : {PhysicsKind::kinematic, PhysicsKind::box2d}) {
    Fixture f(p, 2);
    const auto a = run_trials(*f.algorithm, f.setup, f.specs, 1);
    const auto b = run_trials(*f.algorithm, f.setup, f.specs, 2);
    for (int k = 0; k < 2; ++k) EXPECT_TRUE(same(a[k], b[k])) << physics_name(p);
    EXPECT_GT(a[0].pickups, 0) << physics_name(p);
  }
}

TEST(Trial, ScoresFollowTheSpec) {
  Fixture f;
  for (const auto& r : run_trials(*f.algorithm, f.setup, f.specs, 2)) {
    EXPECT_EQ(r.seeds_total, 256);
    EXPECT_EQ(r.fitness, r.pickups + 2.0 * r.deliveries);
    EXPECT_EQ(r.carried_at_end, r.pickups - r.deliveries);
    EXPECT_LE(r.carried_at_end, 6);
    EXPECT_DOUBLE_EQ(r.percent_collected, 100.0 * r.deliveries / 256);
    EXPECT_DOUBLE_EQ(r.fitness_percent, 100.0 * r.fitness / 3 / 256);
    EXPECT_EQ(r.ticks, 120 * 16);
  }
}

TEST(Trial, EndsEarlyWhenEverySeedIsDelivered) {
  WorldConfig world;
  world.duration_s = 600;
  world.distributions.push_back({"near", {{1, 1}}, {}});
  world.seed_bound_m = 0.6;  // one seed near the nest
  auto algorithm = make_algorithm("random", {}, world);
  const TrialSpec spec{trial_seed(1, 0), &world.distribution("near")};
  const auto r =
      run_batch(*algorithm, {&world, 6, PhysicsKind::kinematic, 0}, std::span(&spec, 1))[0];
  ASSERT_EQ(r.deliveries, 1);
  EXPECT_EQ(r.ticks, r.last_delivery_tick);
  EXPECT_LT(r.ticks, 600 * 16);
}

class CountingObserver : public TrialObserver {
 public:
  void on_start(int, const World&, const SwarmController&) override { ++starts; }
  void on_tick(int, const World& w, const SwarmController&) override {
    ++ticks;
    for (const SeedEvent& e : w.events_this_tick()) (e.delivery ? deliveries : pickups)++;
  }
  void on_end(int, const World&, const TrialResult& r) override { results.push_back(r); }
  int starts = 0, ticks = 0, pickups = 0, deliveries = 0;
  std::vector<TrialResult> results;
};

TEST(Trial, ObserverSeesEveryTickAndEvent) {
  Fixture f(PhysicsKind::kinematic, 2);
  CountingObserver obs;
  const auto results = run_batch(*f.algorithm, f.setup, f.specs, &obs);
  EXPECT_EQ(obs.starts, 2);
  EXPECT_EQ(obs.ticks, 2 * 120 * 16);
  EXPECT_EQ(obs.pickups, results[0].pickups + results[1].pickups);
  EXPECT_EQ(obs.deliveries, results[0].deliveries + results[1].deliveries);
  ASSERT_EQ(obs.results.size(), 2u);
}

}  // namespace
}  // namespace forage
