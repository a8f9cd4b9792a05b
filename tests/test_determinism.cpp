// Golden hashes of whole trials (like Box2D's determinism test): a fixed-seed trial of every
// algorithm in each engine must end in exactly this state. A change to any of them means the
// simulation changed: if that was intended, update the hash and say why in the commit.
// docs/reproducibility.md lists what may change them (compiler, flags, CPU, engine).
#include <gtest/gtest.h>

#include <cstring>

#include "algorithms/neatfa/neatfa.hpp"
#include "algorithms/neatfa/synthetic_genome.hpp"
#include "algorithms/registry.hpp"
#include "arena/trial.hpp"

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

uint64_t trial_hash(const std::string& algorithm, PhysicsKind physics) {
  WorldConfig world;
  world.duration_s = 120;
  Settings s;
  if (algorithm == "neatfa") s.set("synthetic_nodes", "50");
  auto a = make_algorithm(algorithm, s, world);
  const TrialSpec spec{trial_seed(7, 0), &world.distribution("clustered")};
  StateHash hash;
  run_batch(*a, {&world, 6, physics, 0}, std::span(&spec, 1), &hash);
  return hash.value();
}

struct Golden {
  const char* algorithm;
  PhysicsKind physics;
  uint64_t hash;
};

TEST(Determinism, GoldenTrialHashes) {
  const Golden golden[] = {
      {"random", PhysicsKind::kinematic, 0x7da3d63be78b0100ULL},
      {"random", PhysicsKind::box2d, 0x147f6a29b3a5dccbULL},
      {"ddsa", PhysicsKind::kinematic, 0x5ed816e7dfcce6bdULL},
      {"ddsa", PhysicsKind::box2d, 0xf601beb31a9f8e32ULL},
      {"cpfa", PhysicsKind::kinematic, 0x19375d80063cb5e4ULL},
      {"cpfa", PhysicsKind::box2d, 0x29b05ab7c00fa33cULL},
      {"neatfa", PhysicsKind::kinematic, 0x2732430c8c963ba2ULL},
      {"neatfa", PhysicsKind::box2d, 0x96293cff507e7d8dULL},
  };
  for (const Golden& g : golden) {
    const uint64_t h = trial_hash(g.algorithm, g.physics);
    EXPECT_EQ(h, trial_hash(g.algorithm, g.physics)) << g.algorithm << " is not repeatable";
    EXPECT_EQ(h, g.hash) << g.algorithm << " / " << physics_name(g.physics) << ": 0x" << std::hex << h;
  }
}

}  // namespace
}  // namespace forage
