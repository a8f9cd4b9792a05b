// Golden hashes of whole trials (like Box2D's determinism test): a fixed-seed trial of every
// algorithm in each engine must end in exactly this state. A change to any of them means the
// simulation changed: if that was intended, update the hash and say why in the commit.
// Last updated for the corrected SPEC (faithful rules: motor-held contacts, pickup as the
// controller's rule, return to the nest centre, 24-ray avoidance, pheromone reinforcement) and
// trials lengthened to 300 s, past a pheromone's lifetime.
// docs/reproducibility.md lists what may change them (compiler, flags, CPU, engine).
#include <gtest/gtest.h>

#include <cstring>

#include "algorithms/neatfa/neatfa.hpp"
#include "algorithms/neatfa/synthetic_genome.hpp"
#include "algorithms/registry.hpp"
#include "arena/trial.hpp"
#include "tests/simd_levels.hpp"

namespace forage {
namespace {

class StateHash : public TrialObserver {
 public:
  void on_end(int, const World& w, const TrialResult& r) override {
    for (const RobotPose& p : w.poses()) {
      mix(p.position.x);
      mix(p.position.y);
      mix(p.heading_rad);
    }
    for (int s = 0; s < w.seed_count(); ++s) mix(static_cast<uint64_t>(w.seed_state(s)));
    for (std::size_t k = 0; k < w.pheromones().size(); ++k) {
      mix(w.pheromones().position(k).x);
      mix(static_cast<uint64_t>(w.pheromones().birth_tick(k)));
    }
    mix(static_cast<uint64_t>(r.pickups));
    mix(static_cast<uint64_t>(r.deliveries));
    mix(static_cast<uint64_t>(r.ticks));
  }
  uint64_t value() const { return h_; }

 private:
  void mix(double d) {
    uint64_t bits;
    std::memcpy(&bits, &d, sizeof bits);
    mix(bits);
  }
  void mix(uint64_t v) {
    for (int i = 0; i < 8; ++i) h_ = (h_ ^ ((v >> (8 * i)) & 0xff)) * 0x100000001b3ULL;
  }
  uint64_t h_ = 0xcbf29ce484222325ULL;
};

// 300 s: longer than a NeatFA pheromone's 181 s lifetime, so expiry (and reinforcement) happen.
uint64_t trial_hash(const std::string& algorithm, PhysicsKind physics, PickupRules rules,
                    int robots) {
  WorldConfig world;
  world.duration_s = 300;
  world.rules = rules;
  Settings s;
  if (algorithm == "neatfa") s.set("synthetic_nodes", "50");
  auto a = make_algorithm(algorithm, s, world);
  const TrialSpec spec{trial_seed(7, 0), &world.distribution("clustered")};
  StateHash hash;
  run_batch(*a, {&world, robots, physics, 0}, std::span(&spec, 1), &hash);
  return hash.value();
}

struct Golden {
  const char* algorithm;
  PhysicsKind physics;
  PickupRules rules;
  int robots;
  uint64_t hash;
};

// Last changed by issue 19: the portable exp, log, sin, cos and atan2 replaced libm's, and the
// network's float kernel (the same bits at every SIMD level) replaced Eigen's FMA tanh. The
// 6-robot CPFA, DDSA and random trials kept their hashes: libm and the portable functions
// agreed on every value those trials computed. Then by issue 18's cost target: motor-held
// contacts negotiate for 4 passes, not 12, before a crowd keeps its start positions (the
// 6-robot NeatFA and 30-robot CPFA and DDSA trials have wedges that took 5-12).
// Then issue 19's sensor lanes: the light eyes in float32 lanes (a float32 step or two from the
// double readings they replace) and the range sectors' walls in double lanes without a cosine
// (a rounding apart) change the NeatFA trials alone; no other algorithm reads those sensors,
// and every other hash is unchanged.
// The Levy walk's hashes came last (it had none): they pin the order of a step's two draws, the
// direction before the length, which a clang build had reversed (the operands of one
// expression) until the draws got statements of their own.
constexpr Golden kGolden[] = {
    {"random", PhysicsKind::kinematic, PickupRules::equal, 6, 0x2405f0aa0165546aULL},
    {"random", PhysicsKind::box2d, PickupRules::equal, 6, 0xbc7eaa26e24bba34ULL},
    {"ddsa", PhysicsKind::kinematic, PickupRules::equal, 6, 0x26e8a59633d1b437ULL},
    {"ddsa", PhysicsKind::box2d, PickupRules::equal, 6, 0xa5f4946e8d2351fbULL},
    {"cpfa", PhysicsKind::kinematic, PickupRules::equal, 6, 0x7aab5cb139c97751ULL},
    {"cpfa", PhysicsKind::box2d, PickupRules::equal, 6, 0x2c597ab2c3f5e75cULL},
    {"neatfa", PhysicsKind::kinematic, PickupRules::equal, 6, 0xed412676f08b5e8fULL},
    {"neatfa", PhysicsKind::box2d, PickupRules::equal, 6, 0x6558d83d8a5a24faULL},
    {"ddsa", PhysicsKind::kinematic, PickupRules::originals, 6, 0x45bcd1d65562e794ULL},
    {"cpfa", PhysicsKind::kinematic, PickupRules::originals, 6, 0x4d8a8b6f3cec1f96ULL},
    {"levy", PhysicsKind::kinematic, PickupRules::equal, 6, 0xd5feb0d1ccc61842ULL},
    {"levy", PhysicsKind::box2d, PickupRules::equal, 6, 0x70ee2264fc5379e2ULL},
    // Crowds: jams, where motor-held contacts take their fallback and cuts cascade.
    {"random", PhysicsKind::kinematic, PickupRules::equal, 30, 0x4a2a07b565a72f5bULL},
    {"ddsa", PhysicsKind::kinematic, PickupRules::equal, 30, 0x1ee52678f8bacac5ULL},
    {"cpfa", PhysicsKind::kinematic, PickupRules::equal, 30, 0x9b27da3e9dc2ce66ULL},
    {"levy", PhysicsKind::kinematic, PickupRules::equal, 30, 0x74198b79695667a0ULL},
};

void expect_golden(const Golden& g) {
  const uint64_t h = trial_hash(g.algorithm, g.physics, g.rules, g.robots);
  EXPECT_EQ(h, g.hash) << g.algorithm << " / " << physics_name(g.physics) << " / "
                       << pickup_rules_name(g.rules) << " / " << g.robots << " robots: 0x"
                       << std::hex << h;
}

TEST(Determinism, GoldenTrialHashes) {
  for (const Golden& g : kGolden) {
    EXPECT_EQ(trial_hash(g.algorithm, g.physics, g.rules, g.robots),
              trial_hash(g.algorithm, g.physics, g.rules, g.robots))
        << g.algorithm << " is not repeatable";
    expect_golden(g);
  }
}

// The Highway kernels (the network's, the sensors') at every SIMD level this CPU runs
// (AVX-512 down to plain C++) give the NeatFA trials' golden hashes: one binary, the same bits
// on every x86-64 CPU.
TEST(Determinism, NeatfaHashesAreTheSameAtEverySimdLevel) {
  at_every_simd_level([] {
    for (const Golden& g : kGolden) {
      if (std::string(g.algorithm) == "neatfa") expect_golden(g);
    }
  });
}

}  // namespace
}  // namespace forage
