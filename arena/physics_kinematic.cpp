// The kinematic engine: exact differential-drive integration, then contacts resolved as
// positional corrections, walls clamping. Under the `motor` rule (SPEC 1) robots are held by
// their motors: a move into contact is cut back along the line of centres by the robot(s) that
// moved toward the other this tick, in proportion to how far each did, and the tangential part
// of a move (sliding past) is kept; nobody is ever displaced. Under `shove` every overlap is
// split equally (the first SPEC's rule). Cost is linear in the number of robots: neighbours
// come from a uniform grid.
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "arena/contact_lanes.hpp"
#include "arena/physics.hpp"
#include "arena/spatial_grid.hpp"
#include "common/multiversion.hpp"

namespace forage {
namespace {

class KinematicEngine final : public PhysicsEngine {
 public:
  explicit KinematicEngine(const WorldConfig& c)
      : radius_(c.robot_radius_m),
        wall_(c.arena_half_m - c.robot_radius_m),
        separation_(c.wheel_separation_m),
        dt_(c.dt_s()),
        reach_(contact_reach_m(c)),
        passes_(c.contact_passes),
        rule_(c.contacts) {}

  void step(std::vector<RobotPose>& poses, std::span<const WheelSpeeds> wheels,
            const NeighbourLists& near) override {
    advance(poses, wheels, near);
  }
  bool drives_then_settles() const override { return true; }
  void remember_starts(const std::vector<RobotPose>& poses) override {
    start_.resize(poses.size());
    for (std::size_t i = 0; i < poses.size(); ++i) start_[i] = poses[i].position;
  }
  void settle(std::vector<RobotPose>& poses, const NeighbourLists& near) override {
    settle_contacts(poses, near);
  }
  bool settles_in_lanes() const override { return rule_ == ContactRule::motor; }
  friend void forage::settle_batch(std::span<const SettleJob> jobs, SettleBatchScratch& scratch);

 private:
  // A whole step (the starts, the arcs and the walls in one pass), and the part of it after
  // the arcs, each compiled for every x86-64 level (a virtual function cannot be); both end in
  // hold_or_relax (inlined into each), the contacts' cuts or pushes.
  void advance(std::vector<RobotPose>& poses, std::span<const WheelSpeeds> wheels,
               const NeighbourLists& near);
  void settle_contacts(std::vector<RobotPose>& poses, const NeighbourLists& near);
  void hold_or_relax(std::vector<RobotPose>& poses, const NeighbourLists& near);
  // The part after the arcs before the cuts: the walls and this tick's contacts. settle_contacts
  // goes on to hold_or_relax; settle_batch cuts in lanes and then takes the positions they cut,
  // with the fallback where they cut any.
  void find_contacts_after_arcs(std::vector<RobotPose>& poses, const NeighbourLists& near);
  void take_cut_positions(std::vector<RobotPose>& poses, const NeighbourLists& near,
                          const ContactLanes& lanes, std::size_t first, std::size_t lane);
  ContactRules contact_rules() const { return {2 * radius_, kSlop, wall_, passes_}; }
  void clamp_to_walls(Vec2& p) const {
    p.x = std::clamp(p.x, -wall_, wall_);
    p.y = std::clamp(p.y, -wall_, wall_);
  }

  // Every pair of robots closer than two radii, each pair once (i < j). The lists hold the
  // neighbours before this tick's motion, in which each robot moved at most one step, so every
  // contact is among them (within contact_reach_m).
  void find_contacts(const std::vector<RobotPose>& poses, const NeighbourLists& before) {
    if (before.half_width() < reach_) {
      throw std::logic_error("neighbour lists too short for contacts");
    }
    const double contact2 = 4 * radius_ * radius_;
    contacts_.clear();
    for (std::size_t i = 0; i < poses.size(); ++i) {
      for (const int j : before.of(i)) {
        if (static_cast<std::size_t>(j) > i &&
            distance2(poses[i].position, poses[j].position) < contact2) {
          contacts_.push_back({static_cast<int>(i), j});
        }
      }
    }
  }

  // One pass pushing each overlapping pair apart equally; returns whether it moved any robot
  // (bit for bit: even the sign of a zero counts, since later arithmetic could see it).
  bool relax_contacts(std::vector<RobotPose>& poses) {
    const double contact = 2 * radius_;
    bool moved = false;
    for (const auto& [i, j] : contacts_) {
      Vec2 d = poses[j].position - poses[i].position;
      const double d2 = d.norm2();
      if (d2 >= contact * contact) continue;
      const Vec2 before_i = poses[i].position, before_j = poses[j].position;
      double dist = std::sqrt(d2);
      const double depth = contact - dist;
      if (dist < 1e-12) {  // coincident centres: separate along x, deterministically
        d = {1.0, 0.0};
        dist = 1.0;
      }
      const double push = 0.5 * depth / dist;
      poses[i].position = poses[i].position - push * d;
      poses[j].position = poses[j].position + push * d;
      clamp_to_walls(poses[i].position);
      clamp_to_walls(poses[j].position);
      moved = moved || !same_bits(before_i, poses[i].position) ||
              !same_bits(before_j, poses[j].position);
    }
    return moved;
  }

  // Motor-held contacts. Each pass cuts every overlapping pair back to touching, shared by how
  // far each robot has moved toward the other this tick (its displacement from the start of
  // the tick, along the current line of centres); a robot that did not move toward the other
  // takes none of it. Where a crowd's cuts disagree and overlaps remain after the passes, the
  // robots involved keep their start positions (which did not overlap): nothing ever overlaps
  // by more than kSlop after a tick. (The contacts left with neither robot moving toward the
  // other are caught there too.) The number of passes is the world's contact_passes (4): a
  // robot wedged between two others is cut back by each in turn, and the overlaps shrink by a
  // constant factor a pass (about 0.7), so a wedge ends in the fallback whatever the count.
  // Counted over 30-robot trials, the ticks needing more than 4 passes: CPFA 2 %, DDSA 3 %,
  // NeatFA 18 %, a random walk 92 %, almost all of them wedges that 12 passes did not settle
  // either. The random walk at 30 robots costs +39 % over `shove` with 4 passes (+96 % with 12,
  // measured on a loaded machine; docs/arena.md).
  void hold_contacts(std::vector<RobotPose>& poses, const NeighbourLists& near) {
    // A cut can push a robot into a third one, so the fallback checks more pairs than contacts_.
    if (cut_contacts(poses) > 0) keep_start_where_overlapping(poses, near);
  }

  // The passes of hold_contacts (ContactLanes runs the same in lanes); returns the cuts made.
  int cut_contacts(std::vector<RobotPose>& poses) {
    const double contact = 2 * radius_;
    // A pair's check depends on its two positions alone (and the fixed starts), so a pair that
    // needed no cut needs none again until one of its robots is cut: cuts are numbered, each
    // robot keeps the number of its last, each pair the number current at its last idle check.
    moved_at_.assign(poses.size(), 0);
    idle_since_.assign(contacts_.size(), -1);
    int cuts = 0;
    for (int pass = 0; pass < passes_; ++pass) {
      bool cut = false;
      for (std::size_t c = 0; c < contacts_.size(); ++c) {
        const auto [i, j] = contacts_[c];
        if (std::max(moved_at_[i], moved_at_[j]) <= idle_since_[c]) continue;
        idle_since_[c] = cuts;  // undone below if the pair is cut
        Vec2& pi = poses[i].position;
        Vec2& pj = poses[j].position;
        const Vec2 d = pj - pi;
        const double dist = std::sqrt(d.norm2());
        if (dist >= contact - kSlop) continue;
        // Coincident centres: cut back along the line the two started on.
        const Vec2 n = dist > 1e-12 ? (1.0 / dist) * d : unit_or_x(start_[j] - start_[i]);
        const double toward_i = std::max(0.0, (pi - start_[i]).dot(n));
        const double toward_j = std::max(0.0, -(pj - start_[j]).dot(n));
        const double toward = toward_i + toward_j;
        if (!(toward > 0.0)) continue;  // neither moved toward the other: left to the fallback
        const double depth = contact - dist;
        const double cut_i = depth * (toward_i / toward);
        pi = pi - cut_i * n;
        pj = pj + (depth - cut_i) * n;
        clamp_to_walls(pi);
        clamp_to_walls(pj);
        moved_at_[i] = moved_at_[j] = ++cuts;
        idle_since_[c] = -1;
        cut = true;
      }
      if (!cut) break;
    }
    return cuts;
  }

  // Reverting robots to their start positions, pair by pair in a fixed order, until no pair
  // overlaps. Every position in the rounds is either a robot's position now or its start, so a
  // pair can overlap only if it is closer now than the limit plus twice the largest distance
  // any robot is from its start: those pairs are listed once, in the order of a full scan, and
  // the rounds go over the list alone (the same checks in the same order as over every pair).
  void keep_start_where_overlapping(std::vector<RobotPose>& poses, const NeighbourLists& near) {
    const double limit = 2 * radius_ - kSlop;
    double away = 0.0;
    for (std::size_t k = 0; k < poses.size(); ++k) {
      away = std::max(away, distance2(poses[k].position, start_[k]));
    }
    const double reach = limit + 2 * std::sqrt(away) + 1e-12;  // 1e-12: rounding of the bound
    candidates_.clear();
    for (std::size_t i = 0; i < poses.size(); ++i) {
      for (const int j : near.of(i)) {
        if (static_cast<std::size_t>(j) > i &&
            distance2(poses[i].position, poses[j].position) < reach * reach) {
          candidates_.push_back({static_cast<int>(i), j});
        }
      }
    }
    for (bool reverted = true; reverted;) {
      reverted = false;
      for (const auto& [i, j] : candidates_) {
        if (distance2(poses[i].position, poses[j].position) >= limit * limit) continue;
        for (const int k : {i, j}) {
          if (!same_bits(poses[k].position, start_[k])) {
            poses[k].position = start_[k];  // the heading keeps its turn: no centre moves
            reverted = true;
          }
        }
      }
    }
  }

  static Vec2 unit_or_x(Vec2 d) {
    const double n = std::sqrt(d.norm2());
    return n > 1e-12 ? (1.0 / n) * d : Vec2{1.0, 0.0};
  }

  static constexpr double kSlop = 1e-9;  // an overlap below this is touching (rounding)

  double radius_, wall_, separation_, dt_, reach_;
  int passes_;
  ContactRule rule_;
  std::vector<Vec2> start_;
  std::vector<std::pair<int, int>> contacts_;
  std::vector<std::pair<int, int>> candidates_;  // pairs that can overlap in the fallback
  std::vector<int> moved_at_, idle_since_;       // cut numbers (hold_contacts)
};

// Inlined into both callers, so that each of their x86-64 levels compiles it as its own.
[[gnu::always_inline]] inline void KinematicEngine::hold_or_relax(std::vector<RobotPose>& poses,
                                                                  const NeighbourLists& near) {
  if (rule_ == ContactRule::motor) {
    hold_contacts(poses, near);
    return;
  }
  // A robot moves at most a few millimetres a tick, so contacts are shallow: a few relaxation
  // passes over this tick's contacts settle even a crowd at the nest. A contact that a push
  // creates is found next tick. A pair pushed exactly apart is often left a rounding error
  // inside contact distance, and the pushes that follow are too small to move a coordinate:
  // a pass that moves nothing is a fixed point (the next would compute the same), so the
  // passes stop there, with the result the full count would give.
  constexpr int kPasses = 12;
  for (int pass = 0; pass < kPasses && relax_contacts(poses); ++pass) {
  }
}

FORAGE_MULTIVERSION void KinematicEngine::advance(std::vector<RobotPose>& poses,
                                                  std::span<const WheelSpeeds> wheels,
                                                  const NeighbourLists& near) {
  start_.resize(poses.size());
  for (std::size_t i = 0; i < poses.size(); ++i) {
    start_[i] = poses[i].position;
    poses[i] = drive(poses[i], wheels[i], separation_, dt_);
    clamp_to_walls(poses[i].position);
  }
  find_contacts(poses, near);
  hold_or_relax(poses, near);
}

FORAGE_MULTIVERSION void KinematicEngine::settle_contacts(std::vector<RobotPose>& poses,
                                                          const NeighbourLists& near) {
  find_contacts_after_arcs(poses, near);
  hold_or_relax(poses, near);
}

FORAGE_MULTIVERSION void KinematicEngine::find_contacts_after_arcs(std::vector<RobotPose>& poses,
                                                                   const NeighbourLists& near) {
  for (RobotPose& p : poses) clamp_to_walls(p.position);
  find_contacts(poses, near);
}

FORAGE_MULTIVERSION void KinematicEngine::take_cut_positions(std::vector<RobotPose>& poses,
                                                             const NeighbourLists& near,
                                                             const ContactLanes& lanes,
                                                             std::size_t first, std::size_t lane) {
  for (std::size_t i = 0; i < poses.size(); ++i) poses[i].position = lanes.position(first + i);
  if (lanes.cuts(lane) > 0) keep_start_where_overlapping(poses, near);
}

}  // namespace

void settle_batch(std::span<const SettleJob> jobs, SettleBatchScratch& scratch) {
  auto kinematic = [](const SettleJob& job) { return static_cast<KinematicEngine*>(job.engine); };
  // Jobs are checked in turn, so jobs[0] is known to be a kinematic engine before it is compared.
  const bool in_lanes = std::all_of(jobs.begin(), jobs.end(), [&](const SettleJob& job) {
    if (!job.engine->settles_in_lanes()) return false;
    const KinematicEngine &k = *kinematic(job), &k0 = *kinematic(jobs[0]);
    return k.radius_ == k0.radius_ && k.wall_ == k0.wall_ && k.passes_ == k0.passes_;
  });
  if (jobs.empty() || !in_lanes) {
    for (const SettleJob& job : jobs) job.engine->settle(*job.poses, *job.near);
    return;
  }
  // Lanes for the worlds with the most contacts, in whole vectors: a vector's unused lanes cost
  // what used ones do, and a world left over is cut sooner by its own engine (forage bench, NeatFA
  // x30 in batches of 10 at AVX-512: 163.8 ns a robot-tick with scalar passes, 149.5 with all 10
  // worlds in two vectors, 140.5 with 8 in one and the other 2 scalar).
  std::vector<std::size_t>& with_contacts = scratch.order;
  with_contacts.clear();
  for (std::size_t w = 0; w < jobs.size(); ++w) {
    KinematicEngine& k = *kinematic(jobs[w]);
    k.find_contacts_after_arcs(*jobs[w].poses, *jobs[w].near);
    if (!k.contacts_.empty()) with_contacts.push_back(w);
  }
  const std::size_t width = ContactLanes::width();
  const std::size_t in_lanes_count = with_contacts.size() / width * width;
  if (in_lanes_count > 0 && in_lanes_count < with_contacts.size()) {
    std::sort(with_contacts.begin(), with_contacts.end(), [&](std::size_t a, std::size_t b) {
      const std::size_t ca = kinematic(jobs[a])->contacts_.size();
      const std::size_t cb = kinematic(jobs[b])->contacts_.size();
      return ca != cb ? ca > cb : a < b;
    });
  }
  for (std::size_t n = in_lanes_count; n < with_contacts.size(); ++n) {
    const SettleJob& job = jobs[with_contacts[n]];
    kinematic(job)->hold_contacts(*job.poses, *job.near);
  }
  if (in_lanes_count == 0) return;
  ContactLanes& lanes = scratch.lanes;
  std::size_t robots = 0;
  for (std::size_t n = 0; n < in_lanes_count; ++n) robots += jobs[with_contacts[n]].poses->size();
  lanes.reset(in_lanes_count, robots);
  std::size_t first = 0;
  for (std::size_t n = 0; n < in_lanes_count; ++n) {
    const SettleJob& job = jobs[with_contacts[n]];
    const KinematicEngine& k = *kinematic(job);
    const std::vector<RobotPose>& poses = *job.poses;
    for (std::size_t i = 0; i < poses.size(); ++i) lanes.set_robot(first + i, poses[i].position);
    lanes.set_contacts(n, k.contacts_, k.start_, first);
    first += poses.size();
  }
  lanes.hold(kinematic(jobs[0])->contact_rules());
  first = 0;
  for (std::size_t n = 0; n < in_lanes_count; ++n) {
    const SettleJob& job = jobs[with_contacts[n]];
    kinematic(job)->take_cut_positions(*job.poses, *job.near, lanes, first, n);
    first += job.poses->size();
  }
}

std::unique_ptr<PhysicsEngine> make_kinematic_engine(const WorldConfig& config) {
  return std::make_unique<KinematicEngine>(config);
}

}  // namespace forage
