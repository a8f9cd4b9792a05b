// The DDSA controller in whole trials: a lone robot finds a seed on its spiral, takes it home
// and resumes at the same path point; finished robots stop; trials repeat exactly; settings.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <string>
#include <vector>

#include "algorithms/ddsa/ddsa_brain.hpp"
#include "algorithms/ddsa/spiral_plan.hpp"
#include "algorithms/registry.hpp"
#include "arena/trial.hpp"
#include "arena/world.hpp"
#include "common/error.hpp"

namespace forage {
namespace {

// Every robot's position and state after every tick of one trial.
struct Recorder final : TrialObserver {
  struct Tick {
    std::vector<Vec2> positions;
    std::vector<double> headings;
    std::vector<std::string> states;
    int pickups = 0;
    int deliveries = 0;
  };
  std::vector<Tick> ticks;
  std::vector<RobotPose> final_poses;

  void on_tick(int, const World& w, const SwarmController& c) override {
    Tick t;
    for (int r = 0; r < w.robot_count(); ++r) {
      t.positions.push_back(w.poses()[r].position);
      t.headings.push_back(w.poses()[r].heading_rad);
      t.states.emplace_back(c.robot_state(0, r));
    }
    t.pickups = w.pickups();
    t.deliveries = w.deliveries();
    ticks.push_back(std::move(t));
  }
  void on_end(int, const World& w, const TrialResult&) override { final_poses = w.poses(); }
};

std::shared_ptr<const Algorithm> ddsa(const WorldConfig& world, Settings s = {}) {
  return make_algorithm("ddsa", s, world);
}

Recorder run_one(const Algorithm& a, const WorldConfig& world, const Distribution& d, int robots,
                 uint64_t seed, int64_t ticks) {
  Recorder rec;
  BatchSetup setup{&world, robots, PhysicsKind::kinematic, ticks};
  const TrialSpec spec{seed, &d};
  run_batch(a, setup, std::span(&spec, 1), &rec);
  return rec;
}

double distance_to_line(Vec2 p, Vec2 a, Vec2 b) {
  const Vec2 d = b - a, q = p - a;
  return std::abs(d.x * q.y - d.y * q.x) / d.norm();
}

// Chebyshev distance from the nest: which ring of the spiral a point lies on.
double ring_of(Vec2 p) {
  return std::max(std::abs(p.x), std::abs(p.y));
}

// A lone robot whose one seed lies a few rings out: where it picked it up and delivered it, and
// the waypoint it was heading for.
struct LoneTrip {
  WorldConfig world;
  std::vector<Vec2> plan;
  Recorder rec;
  std::size_t picked = 0, delivered = 0, target = 0;
  Vec2 pos(std::size_t t) const { return rec.ticks[t].positions[0]; }
};

void lone_trip(LoneTrip& trip, Settings settings) {
  WorldConfig& world = trip.world;
  world.end_when_all_delivered = false;
  const Distribution one{"one", {{1, 1}}, {}};
  // A trial whose seed lies a few rings out, beyond the start square (not found on the way in).
  uint64_t seed = 0;
  for (;; ++seed) {
    WorldSetup ws{&world, &one, 1, seed, PhysicsKind::kinematic, 0.0382, {}};
    const double r = ring_of(World(ws).seed_positions()[0]);
    if (r > 1.2 && r < 1.6) break;
  }
  trip.plan = plan_spiral({1, 1, 0.16, 4.9, 0});
  trip.rec = run_one(*ddsa(world, settings), world, one, 1, seed, 14000);
  const auto& ticks = trip.rec.ticks;
  while (trip.picked < ticks.size() && ticks[trip.picked].pickups == 0) ++trip.picked;
  ASSERT_LT(trip.picked, ticks.size()) << "the seed was never found";
  trip.delivered = trip.picked;
  while (trip.delivered < ticks.size() && ticks[trip.delivered].deliveries == 0) ++trip.delivered;
  ASSERT_LT(trip.delivered, ticks.size()) << "the seed was never delivered";
  EXPECT_LE(trip.pos(trip.delivered).norm(), world.nest_radius_m);
  // The waypoint it was heading for: the first one it had not yet come within 0.05 m of.
  for (std::size_t t = 0; t < trip.picked; ++t) {
    while (trip.target < trip.plan.size() &&
           distance(trip.pos(t), trip.plan[trip.target]) <= 0.05) {
      ++trip.target;
    }
  }
  ASSERT_LT(trip.target + 1, trip.plan.size());
  EXPECT_LE(distance(trip.pos(trip.picked), trip.plan[trip.target]), 0.16 + 0.05 + 1e-9);
  // Straight home: on the line from the pickup point to the nest centre (give or take the
  // 0.1 rad the heading may be off the bearing).
  for (std::size_t t = trip.picked; t <= trip.delivered; ++t) {
    EXPECT_LT(distance_to_line(trip.pos(t), trip.pos(trip.picked), {0, 0}), 0.05) << "tick " << t;
  }
  EXPECT_EQ(ticks[trip.picked + 1].states[0], "returning");
}

// The rule of the originals (SPEC 4): on to the nest centre, straight back to the pickup point,
// and the spiral from there.
TEST(DdsaController, LoneRobotDrivesOnToTheCentreThenBackToThePickupPoint) {
  LoneTrip trip;
  ASSERT_NO_FATAL_FAILURE(lone_trip(trip, {}));
  const auto& ticks = trip.rec.ticks;
  std::size_t centre = trip.delivered;
  while (centre < ticks.size() && ticks[centre].states[0] == "returning") ++centre;
  ASSERT_LT(centre, ticks.size());
  EXPECT_LE(trip.pos(centre).norm(), 0.05 + 1e-9) << "turned back before the centre";
  EXPECT_EQ(ticks[centre].states[0], "to pickup");
  std::size_t back = centre;
  while (back < ticks.size() && ticks[back].states[0] == "to pickup") ++back;
  ASSERT_LT(back, ticks.size());
  EXPECT_LE(distance(trip.pos(back), trip.pos(trip.picked)), 0.05 + 1e-9);
  for (std::size_t t = centre; t < back; ++t) {
    EXPECT_LT(distance_to_line(trip.pos(t), {0, 0}, trip.pos(trip.picked)), 0.05) << "tick " << t;
  }
  EXPECT_EQ(ticks[back].states[0], "spiral");
  std::size_t reached = back;
  while (reached < ticks.size() && distance(trip.pos(reached), trip.plan[trip.target]) > 0.05) {
    ++reached;
  }
  EXPECT_LT(reached, back + 16 * 4) << "did not go on to the waypoint it was heading for";
}

// The first SPEC's rule (return_to = rim): back at the remembered waypoint from the rim.
TEST(DdsaController, AtTheRimItTurnsBackAndResumesNearTheWaypoint) {
  Settings s;
  s.set("return_to", "rim");
  LoneTrip trip;
  ASSERT_NO_FATAL_FAILURE(lone_trip(trip, s));
  const auto& ticks = trip.rec.ticks;
  const auto& plan = trip.plan;
  EXPECT_EQ(ticks[trip.delivered + 1].states[0], "resuming");
  // Back on the spiral once within 0.25 m of that waypoint, then on to the next one.
  std::size_t resumed = trip.delivered;
  while (resumed < ticks.size() && ticks[resumed].states[0] != "spiral") ++resumed;
  ASSERT_LT(resumed, ticks.size()) << "never resumed the spiral";
  const double back = distance(trip.pos(resumed - 1), plan[trip.target]);
  EXPECT_LE(back, 0.25);
  EXPECT_GT(back, 0.24);  // it drove straight at it, so it crossed 0.25 m within one tick
  for (std::size_t t = trip.delivered; t < resumed; ++t) {
    EXPECT_LT(distance_to_line(trip.pos(t), trip.pos(trip.delivered), plan[trip.target]), 0.05)
        << "tick " << t;
  }
  std::size_t reached = resumed;
  while (reached < ticks.size() && distance(trip.pos(reached), plan[trip.target + 1]) > 0.05) {
    ++reached;
  }
  EXPECT_LT(reached, resumed + 16 * 4) << "did not go on to the next waypoint";
  EXPECT_EQ(ticks[reached].states[0], "spiral");
}

// SPEC 1: DDSA looks for seeds only on its spiral (not on its first trip to the nest centre,
// not while taking a seed home or driving back to the pickup point); look = always restores the
// first SPEC's rule.
TEST(DdsaController, LooksForSeedsOnlyOnItsSpiral) {
  WorldConfig world;
  static std::vector<Vec2> no_seeds;
  static std::vector<RobotPose> poses{RobotPose::at({0.3, 0.0}, kPi)};
  WorldSetup ws;
  ws.config = &world;
  ws.seeds = &no_seeds;
  ws.poses = &poses;
  const World w(ws);
  for (const bool always : {false, true}) {
    DdsaParams p;
    p.navigation = navigation_params_for(world);
    p.look_always = always;
    DdsaBrain brain(p, TrialContext{1, 1, &w}, 0);
    RobotObservation o;
    o.position = {0.3, 0.0};
    o.heading_rad = kPi;
    o.facing = unit(kPi);
    EXPECT_EQ(brain.step(o, w).looking, always) << "on the way to the nest centre";
    o.position = {0.0, 0.0};
    EXPECT_TRUE(brain.step(o, w).looking) << "on the spiral";
    EXPECT_EQ(brain.state_name(), "spiral");
    o.position = {0.0, 0.1};
    o.holding = true;
    EXPECT_EQ(brain.step(o, w).looking, always) << "taking a seed home";
    EXPECT_EQ(brain.state_name(), "returning");
    o.holding = false;
    o.position = {0.0, 0.01};
    brain.step(o, w);  // arrives at the centre
    EXPECT_EQ(brain.step(o, w).looking, always) << "back to the pickup point";
    EXPECT_EQ(brain.state_name(), "to pickup");
  }
}

TEST(DdsaController, FollowsItsLegsAtFullSpeed) {
  // With no seeds, a lone robot's whole path is its plan. Its g-spaced waypoints must cost no
  // halted tick; turning in place (about 20 ticks a corner, and small corrections of the
  // heading held within 0.1 rad) keeps it below 0.16 m/s.
  WorldConfig world;
  world.end_when_all_delivered = false;
  const Distribution none{"none", {}, {}};
  const auto plan = plan_spiral({1, 1, 0.16, 4.9, 0});
  const Recorder rec = run_one(*ddsa(world), world, none, 1, 3, 6000);
  std::size_t start = 0;
  while (rec.ticks[start].positions[0].norm() > 0.05) ++start;
  // Waypoints 1..k of the plan reached by the end, path length k g.
  std::size_t k = 1;
  for (std::size_t t = start; t < rec.ticks.size(); ++t) {
    while (k < plan.size() && distance(rec.ticks[t].positions[0], plan[k]) <= 0.05) ++k;
  }
  const double seconds = (rec.ticks.size() - start) / 16.0;
  const double speed = (k - 1) * 0.16 / seconds;
  EXPECT_GT(speed, 0.85 * 0.16);
  for (std::size_t t = start + 1; t < rec.ticks.size(); ++t) {
    const auto& now = rec.ticks[t];
    const auto& before = rec.ticks[t - 1];
    ASSERT_FALSE(now.positions[0] == before.positions[0] && now.headings[0] == before.headings[0])
        << "halted at tick " << t;
  }
  // And it stays on its lines: never more than a few centimetres from the lattice.
  for (std::size_t t = start; t < rec.ticks.size(); ++t) {
    const Vec2 p = rec.ticks[t].positions[0];
    const double off_x = std::abs(p.x / 0.16 - std::round(p.x / 0.16)) * 0.16;
    const double off_y = std::abs(p.y / 0.16 - std::round(p.y / 0.16)) * 0.16;
    ASSERT_LT(std::min(off_x, off_y), 0.04) << "tick " << t;
  }
}

TEST(DdsaController, FinishedRobotStopsWhereItIs) {
  WorldConfig world;
  world.end_when_all_delivered = false;
  const Distribution none{"none", {}, {}};
  Settings s;
  s.set("area_half_m", "0.5");  // three rings: a plan of 49 waypoints
  const auto plan = plan_spiral({1, 1, 0.16, 0.5, 0});
  const Recorder rec = run_one(*ddsa(world, s), world, none, 1, 5, 3000);
  std::size_t done = 0;
  while (done < rec.ticks.size() && rec.ticks[done].states[0] != "done") ++done;
  ASSERT_LT(done, rec.ticks.size());
  const Vec2 stop = rec.ticks[done].positions[0];
  EXPECT_LE(distance(stop, plan.back()), 0.05);
  for (std::size_t t = done; t < rec.ticks.size(); ++t) {
    ASSERT_EQ(rec.ticks[t].positions[0], stop);
    ASSERT_EQ(rec.ticks[t].states[0], "done");
  }
}

TEST(DdsaController, TrialsAreDeterministic) {
  WorldConfig world;
  const auto a = ddsa(world);
  std::vector<TrialSpec> specs;
  for (uint64_t k = 0; k < 4; ++k)
    specs.push_back({trial_seed(11, k), &world.distribution("clustered")});
  BatchSetup setup{&world, 8, PhysicsKind::kinematic, 6000};
  const auto once = run_trials(*a, setup, specs, 1, 1);
  const auto again = run_trials(*a, setup, specs, 2, 4);
  ASSERT_EQ(once.size(), again.size());
  for (std::size_t k = 0; k < once.size(); ++k) {
    EXPECT_EQ(once[k].pickups, again[k].pickups);
    EXPECT_EQ(once[k].deliveries, again[k].deliveries);
    EXPECT_EQ(once[k].last_delivery_tick, again[k].last_delivery_tick);
  }
  EXPECT_GT(once[0].deliveries, 0);
  const Recorder r1 = run_one(*a, world, world.distribution("random"), 6, 21, 3000);
  const Recorder r2 = run_one(*a, world, world.distribution("random"), 6, 21, 3000);
  for (std::size_t i = 0; i < r1.final_poses.size(); ++i) {
    EXPECT_EQ(r1.final_poses[i].position, r2.final_poses[i].position);
    EXPECT_EQ(r1.final_poses[i].heading_rad, r2.final_poses[i].heading_rad);
  }
}

TEST(DdsaController, SettingsAreCheckedAndUsed) {
  WorldConfig world;
  Settings good;
  good.set("gap_m", "0.2");
  good.set("circuits", "4");
  good.set("area_half_m", "4.5");
  good.set("resume_radius_m", "0.3");
  EXPECT_NO_THROW(ddsa(world, good));
  for (const char* bad :
       {"gap_m=0", "gap_m=x", "circuits=-1", "area_half_m=6", "resume_radius_m=0.01", "spiral=1"}) {
    Settings s;
    s.set_assignment(bad);
    EXPECT_THROW(ddsa(world, s), UserError) << bad;
  }
}

TEST(DdsaController, CommandLineRunsAndRejectsBadSettings) {
  const std::string forage = FORAGE_BINARY;
  const std::string base = forage + " run --algorithm ddsa --robots 3 --trials 1 --duration 60";
  EXPECT_EQ(std::system((base + " --set gap_m=0.2 --set circuits=2 > /dev/null").c_str()), 0);
  const int status = std::system((base + " --set gap_m=-1 > /dev/null 2>&1").c_str());
  EXPECT_EQ(WEXITSTATUS(status), 2);
}

}  // namespace
}  // namespace forage
