// A cost model of issue 19's remaining redesign, not the arena: what a NeatFA lockstep batch's
// tick would cost with every robot's state in structure-of-arrays lanes, robot-major with the
// batch's trials in the lanes (lane r * kTrialLanes + t is robot r of trial t), so that robot
// r's partner q in every trial is one vector load away and no neighbour list is needed.
// It runs the committed light-eye and wall kernels (arena/sensor_lanes.cpp) and the real network
// (the reference genome grown to 50 nodes / 251 connections) on what it senses, and models in
// double lanes the range sectors' robots, the differential drive with its sine and cosine, the
// walls, and motor-held contacts as Jacobi passes with the revert-to-start fallback. Not
// modelled: pick-ups and deliveries, pheromones, error models (scalar look-ups whose costs
// docs/profile.md takes from `perf` of `forage bench`). Its robots behave plausibly, not as the
// arena's do bit for bit; docs/profile.md ("A cost model of the lanes design") has the figures.
#include "common/hwy_targets.hpp"
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "bench/bench_lanes_design.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep
#include <hwy/highway.h>

#include <cstddef>

#ifndef FORAGE_BENCH_LANES_DESIGN_TYPES
#define FORAGE_BENCH_LANES_DESIGN_TYPES
namespace forage::lanes_design {
inline constexpr std::size_t kTrials = 10;      // a training batch (the paper's trials)
inline constexpr std::size_t kTrialLanes = 16;  // the batch's trials, padded to whole vectors

// The world's constants the kernels use (their arrays: robots x kTrialLanes, robot-major).
struct Geometry {
  double radius, reach, sight, arena_half, wall, separation, dt;
};
}  // namespace forage::lanes_design
#endif

HWY_BEFORE_NAMESPACE();
namespace forage::lanes_design::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;
using D = hn::ScalableTag<double>;
using V = hn::Vec<D>;

// The range sectors' robots: into each sector's gap (the walls' already there), the least gap
// to a partner of the same trial whose centre lies in the sector.
void SenseRobots(int robots, const Geometry& g, const double* x, const double* y, const double* fx,
                 const double* fy, double* gap) {
  const D d;
  const V zero = hn::Zero(d), reach = hn::Set(d, g.reach), body = hn::Set(d, 2 * g.radius);
  const V sight2 = hn::Set(d, g.sight * g.sight);
  for (int r = 0; r < robots; ++r) {
    const std::size_t row = static_cast<std::size_t>(r) * kTrialLanes;
    for (std::size_t t = 0; t < kTrialLanes; t += hn::Lanes(d)) {
      const V px = hn::LoadU(d, x + row + t), py = hn::LoadU(d, y + row + t);
      const V ux = hn::LoadU(d, fx + row + t), uy = hn::LoadU(d, fy + row + t);
      V gs[4];
      for (int s = 0; s < 4; ++s) gs[s] = hn::LoadU(d, gap + (4 * row) + s * kTrialLanes + t);
      for (int q = 0; q < robots; ++q) {
        if (q == r) continue;
        const std::size_t other = static_cast<std::size_t>(q) * kTrialLanes + t;
        const V dx = hn::LoadU(d, x + other) - px, dy = hn::LoadU(d, y + other) - py;
        const V d2 = dx * dx + dy * dy;
        const V near =
            hn::IfThenElse(hn::Lt(d2, sight2), hn::Max(zero, hn::Sqrt(d2) - body), reach);
        const V ahead = dx * ux + dy * uy, left = ux * dy - uy * dx;
        const auto front = hn::Ge(ahead, hn::Abs(left));
        const auto back = hn::Gt(hn::Neg(ahead), hn::Abs(left));
        const auto side = hn::Not(hn::Or(front, back));
        const auto to_left = hn::And(side, hn::Gt(left, zero));
        const auto to_right = hn::AndNot(hn::Gt(left, zero), side);
        gs[0] = hn::IfThenElse(front, hn::Min(gs[0], near), gs[0]);
        gs[1] = hn::IfThenElse(to_left, hn::Min(gs[1], near), gs[1]);
        gs[2] = hn::IfThenElse(back, hn::Min(gs[2], near), gs[2]);
        gs[3] = hn::IfThenElse(to_right, hn::Min(gs[3], near), gs[3]);
      }
      for (int s = 0; s < 4; ++s) hn::StoreU(gs[s], d, gap + (4 * row) + s * kTrialLanes + t);
    }
  }
}

// The arcs (the turn's sine and cosine as polynomials, every lane), then the walls; the start
// positions kept for the contacts.
void Drive(std::size_t lanes, const Geometry& g, const double* left, const double* right, double* x,
           double* y, double* fx, double* fy, double* start_x, double* start_y) {
  const D d;
  const V half = hn::Set(d, 0.5), inv_sep = hn::Set(d, 1.0 / g.separation), dt = hn::Set(d, g.dt);
  const V wall = hn::Set(d, g.wall), one = hn::Set(d, 1.0), tiny = hn::Set(d, 1e-9);
  for (std::size_t l = 0; l < lanes; l += hn::Lanes(d)) {
    const V lw = hn::LoadU(d, left + l), rw = hn::LoadU(d, right + l);
    const V px = hn::LoadU(d, x + l), py = hn::LoadU(d, y + l);
    hn::StoreU(px, d, start_x + l);
    hn::StoreU(py, d, start_y + l);
    const V v = half * (lw + rw), omega = (rw - lw) * inv_sep;
    const V a = omega * dt, a2 = a * a;
    const V s =
        a * (one + a2 * (hn::Set(d, -1.0 / 6) +
                         a2 * (hn::Set(d, 1.0 / 120) +
                               a2 * (hn::Set(d, -1.0 / 5040) + a2 * hn::Set(d, 1.0 / 362880)))));
    const V c = one + a2 * (hn::Set(d, -0.5) +
                            a2 * (hn::Set(d, 1.0 / 24) +
                                  a2 * (hn::Set(d, -1.0 / 720) + a2 * hn::Set(d, 1.0 / 40320))));
    const V ux = hn::LoadU(d, fx + l), uy = hn::LoadU(d, fy + l);
    const V gx = ux * c - uy * s, gy = ux * s + uy * c;
    const auto straight = hn::Lt(hn::Abs(a), tiny);
    const V radius = v / hn::IfThenElse(straight, one, omega);
    const V nx = hn::IfThenElse(straight, px + v * dt * ux, px + radius * (gy - uy));
    const V ny = hn::IfThenElse(straight, py + v * dt * uy, py - radius * (gx - ux));
    hn::StoreU(hn::Min(hn::Max(nx, hn::Neg(wall)), wall), d, x + l);
    hn::StoreU(hn::Min(hn::Max(ny, hn::Neg(wall)), wall), d, y + l);
    hn::StoreU(gx, d, fx + l);
    hn::StoreU(gy, d, fy + l);
  }
}

// Robots i and j of the trials from lane t on: their lanes, positions and separation.
struct PairLanes {
  std::size_t li, lj;
  V xi, yi, xj, yj, dx, dy, d2;
};
HWY_INLINE PairLanes LoadPair(D d, const double* x, const double* y, int i, int j, std::size_t t) {
  PairLanes p;
  p.li = static_cast<std::size_t>(i) * kTrialLanes + t;
  p.lj = static_cast<std::size_t>(j) * kTrialLanes + t;
  p.xi = hn::LoadU(d, x + p.li);
  p.yi = hn::LoadU(d, y + p.li);
  p.xj = hn::LoadU(d, x + p.lj);
  p.yj = hn::LoadU(d, y + p.lj);
  p.dx = p.xj - p.xi;
  p.dy = p.yj - p.yi;
  p.d2 = p.dx * p.dx + p.dy * p.dy;
  return p;
}

// Motor-held contacts as Jacobi passes: every pair's cut from the same positions, summed per
// robot; where overlaps remain after the passes, both robots back to their starts, round after
// round, until none reverts. Returns the cuts made (for the model's report).
int HoldContacts(int robots, int passes, const Geometry& g, double* x, double* y, const double* sx,
                 const double* sy, double* cx, double* cy) {
  const D d;
  const V zero = hn::Zero(d), contact = hn::Set(d, 2 * g.radius);
  const V limit2 = hn::Set(d, (2 * g.radius - 1e-9) * (2 * g.radius - 1e-9));
  const V wall = hn::Set(d, g.wall), tiny = hn::Set(d, 1e-24), tiny_toward = hn::Set(d, 1e-300);
  const std::size_t lanes = static_cast<std::size_t>(robots) * kTrialLanes;
  int cuts = 0;
  for (int pass = 0; pass < passes; ++pass) {
    for (std::size_t l = 0; l < lanes; l += hn::Lanes(d)) {
      hn::StoreU(zero, d, cx + l);
      hn::StoreU(zero, d, cy + l);
    }
    int pass_cuts = 0;
    for (int i = 0; i < robots; ++i) {
      for (int j = i + 1; j < robots; ++j) {
        for (std::size_t t = 0; t < kTrialLanes; t += hn::Lanes(d)) {
          const auto [li, lj, xi, yi, xj, yj, dx, dy, d2] = LoadPair(d, x, y, i, j, t);
          const auto over = hn::Lt(d2, limit2);
          if (hn::AllFalse(d, over)) continue;  // most pairs of most ticks
          const V dist = hn::Sqrt(hn::Max(d2, tiny));
          const V nx = dx / dist, ny = dy / dist;
          const V ti =
              hn::Max(zero, (xi - hn::LoadU(d, sx + li)) * nx + (yi - hn::LoadU(d, sy + li)) * ny);
          const V tj = hn::Max(
              zero, hn::Neg((xj - hn::LoadU(d, sx + lj)) * nx + (yj - hn::LoadU(d, sy + lj)) * ny));
          const V toward = ti + tj;
          const auto cut = hn::And(over, hn::Gt(toward, zero));
          const V depth = contact - dist;
          const V ci = hn::IfThenElseZero(cut, depth * (ti / hn::Max(toward, tiny_toward)));
          const V cj = hn::IfThenElseZero(cut, depth - ci);
          hn::StoreU(hn::LoadU(d, cx + li) - ci * nx, d, cx + li);
          hn::StoreU(hn::LoadU(d, cy + li) - ci * ny, d, cy + li);
          hn::StoreU(hn::LoadU(d, cx + lj) + cj * nx, d, cx + lj);
          hn::StoreU(hn::LoadU(d, cy + lj) + cj * ny, d, cy + lj);
          pass_cuts += static_cast<int>(hn::CountTrue(d, cut));
        }
      }
    }
    cuts += pass_cuts;
    if (pass_cuts == 0) return cuts;
    for (std::size_t l = 0; l < lanes; l += hn::Lanes(d)) {
      const V nx = hn::LoadU(d, x + l) + hn::LoadU(d, cx + l);
      const V ny = hn::LoadU(d, y + l) + hn::LoadU(d, cy + l);
      hn::StoreU(hn::Min(hn::Max(nx, hn::Neg(wall)), wall), d, x + l);
      hn::StoreU(hn::Min(hn::Max(ny, hn::Neg(wall)), wall), d, y + l);
    }
  }
  for (bool reverted = true; reverted;) {
    reverted = false;
    for (int i = 0; i < robots; ++i) {
      for (int j = i + 1; j < robots; ++j) {
        for (std::size_t t = 0; t < kTrialLanes; t += hn::Lanes(d)) {
          const PairLanes p = LoadPair(d, x, y, i, j, t);
          const auto over = hn::Lt(p.d2, limit2);
          if (hn::AllFalse(d, over)) continue;
          const std::size_t li = p.li, lj = p.lj;
          const V xi = p.xi, yi = p.yi, xj = p.xj, yj = p.yj;
          const V s_xi = hn::LoadU(d, sx + li), s_yi = hn::LoadU(d, sy + li);
          const V s_xj = hn::LoadU(d, sx + lj), s_yj = hn::LoadU(d, sy + lj);
          const auto away = hn::Or(hn::Or(hn::Ne(xi, s_xi), hn::Ne(yi, s_yi)),
                                   hn::Or(hn::Ne(xj, s_xj), hn::Ne(yj, s_yj)));
          reverted = reverted || !hn::AllFalse(d, hn::And(over, away));
          hn::StoreU(hn::IfThenElse(over, s_xi, xi), d, x + li);
          hn::StoreU(hn::IfThenElse(over, s_yi, yi), d, y + li);
          hn::StoreU(hn::IfThenElse(over, s_xj, xj), d, x + lj);
          hn::StoreU(hn::IfThenElse(over, s_yj, yj), d, y + lj);
        }
      }
    }
  }
  return cuts;
}

}  // namespace forage::lanes_design::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "algorithms/neatfa/neat/genome_io.hpp"
#include "algorithms/neatfa/neat/network.hpp"
#include "algorithms/neatfa/synthetic_genome.hpp"
#include "arena/config.hpp"
#include "arena/geometry.hpp"
#include "arena/observation.hpp"
#include "arena/sensor_lanes.hpp"
#include "common/rng.hpp"

namespace forage::lanes_design {
HWY_EXPORT(SenseRobots);
HWY_EXPORT(Drive);
HWY_EXPORT(HoldContacts);

namespace {

struct Batch {
  int robots = 0;
  std::vector<double> x, y, fx, fy, start_x, start_y, corr_x, corr_y, left, right;
  std::vector<double>
      gap;            // the range sectors' gaps: robot r's sector s at (4 r + s) * kTrialLanes
  SensorLanes lanes;  // the committed kernels' inputs and outputs, lane for lane

  // Robots uniform in the start square (SPEC 1), not overlapping, random headings.
  Batch(int n, Rng& rng) : robots(n) {
    const std::size_t size = static_cast<std::size_t>(n) * kTrialLanes;
    for (auto* v : {&x, &y, &fx, &fy, &start_x, &start_y, &corr_x, &corr_y, &left, &right}) {
      v->assign(size, 0.0);
    }
    gap.assign(size * 4, 0.0);
    lanes.resize(size);
    for (std::size_t t = 0; t < kTrialLanes; ++t) {
      for (int r = 0; r < n; ++r) {
        const std::size_t l = static_cast<std::size_t>(r) * kTrialLanes + t;
        for (bool clear = false; !clear;) {
          x[l] = rng.uniform(-1.0, 1.0);
          y[l] = rng.uniform(-1.0, 1.0);
          clear = true;
          for (int q = 0; q < r; ++q) {
            const std::size_t m = static_cast<std::size_t>(q) * kTrialLanes + t;
            const double dx = x[l] - x[m], dy = y[l] - y[m];
            clear = clear && dx * dx + dy * dy > 0.04;
          }
        }
        const double h = rng.uniform(0, 2 * kPi);
        fx[l] = std::cos(h);
        fy[l] = std::sin(h);
      }
    }
  }
};

// Every input of every robot into the network's input columns, whose lanes hold only the real
// trials (robot r of trial t at r * kTrials + t): the network's cost is per lane.
void sense(Batch& b, const Geometry& g, const WorldConfig& c, float* in, std::size_t stride) {
  const std::size_t size = b.x.size();
  SensorLanes& s = b.lanes;
  // The committed kernels' staging, from the lanes (a loop the compiler vectorises).
  for (std::size_t l = 0; l < size; ++l) {
    s.nest_ahead[l] = static_cast<float>(-(b.x[l] * b.fx[l] + b.y[l] * b.fy[l]));
    s.nest_left[l] = static_cast<float>(b.fy[l] * b.x[l] - b.fx[l] * b.y[l]);
    s.diagonal_x[l] = (b.fx[l] - b.fy[l]) * 0.70710678118654752;
    s.diagonal_y[l] = (b.fx[l] + b.fy[l]) * 0.70710678118654752;
    s.wall_distance[0 * s.padded + l] = c.arena_half_m - b.x[l];
    s.wall_distance[1 * s.padded + l] = c.arena_half_m - b.y[l];
    s.wall_distance[2 * s.padded + l] = c.arena_half_m + b.x[l];
    s.wall_distance[3 * s.padded + l] = c.arena_half_m + b.y[l];
  }
  s.sense_light(c.light_height_m);
  s.sense_walls(c.robot_radius_m, c.range_reach_m);
  for (int r = 0; r < b.robots; ++r) {
    for (std::size_t sector = 0; sector < 4; ++sector) {
      const std::size_t row = static_cast<std::size_t>(r) * kTrialLanes;
      std::copy_n(&s.wall_gap[sector * s.padded + row], kTrialLanes,
                  &b.gap[4 * row + sector * kTrialLanes]);
    }
  }
  HWY_DYNAMIC_DISPATCH(SenseRobots)
  (b.robots, g, b.x.data(), b.y.data(), b.fx.data(), b.fy.data(), b.gap.data());
  for (int r = 0; r < b.robots; ++r) {
    const std::size_t row = static_cast<std::size_t>(r) * kTrialLanes;
    for (std::size_t t = 0; t < kTrials; ++t) {
      const std::size_t l = row + t, n = static_cast<std::size_t>(r) * kTrials + t;
      for (int e = 0; e < 4; ++e) in[(kInLightFront + e) * stride + n] = s.light[e * s.padded + l];
      for (int sector = 0; sector < 4; ++sector) {
        const double gs = b.gap[4 * row + sector * kTrialLanes + t];
        const double reading = 1.0 - gs / c.range_reach_m;
        in[(kInRangeFront + sector) * stride + n] =
            static_cast<float>(gs < c.range_reach_m ? reading : 0.0);
      }
      const float ux = static_cast<float>(b.fx[l]), uy = static_cast<float>(b.fy[l]);
      in[kInCompassNorth * stride + n] = std::max(0.0f, uy);
      in[kInCompassSouth * stride + n] = std::max(0.0f, -uy);
      in[kInCompassEast * stride + n] = std::max(0.0f, ux);
      in[kInCompassWest * stride + n] = std::max(0.0f, -ux);
    }
  }
}

// One NeatFA tick of the whole batch: sense, the network, wheel speeds, motion, contacts.
void BM_LanesDesignTick(benchmark::State& st) {
  const int robots = static_cast<int>(st.range(0));
  const WorldConfig config;
  const Geometry g{config.robot_radius_m,
                   config.range_reach_m,
                   config.range_sight_m(),
                   config.arena_half_m,
                   config.arena_half_m - config.robot_radius_m,
                   config.wheel_separation_m,
                   config.dt_s()};
  const neat::Genome genome = grow_genome(
      neat::load_genome(std::string(FORAGE_SOURCE_DIR) + "/bench/reference-genome.json"), 50, 251,
      1);
  const neat::Network net(genome, neat::Activation::kBipolarSigmoid, neat::NetworkMode::kRecurrent);
  neat::NetworkState state(net, robots * static_cast<int>(kTrials));
  Rng rng(1);
  auto in = state.inputs();
  in.setZero();
  in.col(kInBias).setOnes();
  // Not holding, no seed here, no pheromone here: -1 (SPEC 2); pick-ups are not modelled.
  for (const int i : {kInHolding, kInSeedHere, kInPheromoneHere}) in.col(i).setConstant(-1.0f);
  const double vmax = config.max_wheel_speed_mps;
  const std::size_t lanes = static_cast<std::size_t>(robots) * kTrialLanes;
  int64_t ticks = 0, cuts = 0;
  for (auto _ : st) {  // one whole batch of trials an iteration, from the start
    Batch b(robots, rng);
    for (int64_t tick = 0; tick < config.max_ticks(); ++tick) {
      auto inputs = state.inputs();
      sense(b, g, config, &inputs(0, 0), static_cast<std::size_t>(inputs.outerStride()));
      net.step(state);
      const auto out = state.outputs();
      for (std::size_t l = 0; l < lanes; ++l) {  // the padding's robots stand still
        const std::size_t t = l % kTrialLanes;
        const int n = static_cast<int>(l / kTrialLanes * kTrials + t);
        b.left[l] = t < kTrials ? std::clamp(double{out(n, 0)} * vmax, -vmax, vmax) : 0.0;
        b.right[l] = t < kTrials ? std::clamp(double{out(n, 1)} * vmax, -vmax, vmax) : 0.0;
      }
      HWY_DYNAMIC_DISPATCH(Drive)
      (lanes, g, b.left.data(), b.right.data(), b.x.data(), b.y.data(), b.fx.data(), b.fy.data(),
       b.start_x.data(), b.start_y.data());
      cuts += HWY_DYNAMIC_DISPATCH(HoldContacts)(robots, config.contact_passes, g, b.x.data(),
                                                 b.y.data(), b.start_x.data(), b.start_y.data(),
                                                 b.corr_x.data(), b.corr_y.data());
      ++ticks;
    }
  }
  // Per robot-tick of the 10 trials a training batch holds (the padding's lanes are waste).
  st.SetItemsProcessed(ticks * robots * static_cast<int64_t>(kTrials));
  st.counters["cuts_per_trial_tick"] =
      static_cast<double>(cuts) / static_cast<double>(std::max<int64_t>(ticks, 1) * kTrials);
}
BENCHMARK(BM_LanesDesignTick)->Arg(6)->Arg(15)->Arg(30)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace forage::lanes_design
#endif  // HWY_ONCE
