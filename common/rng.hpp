#pragma once
// Random streams. One master seed determines a run; every consumer (a trial, a robot, a genome,
// a purpose) gets its own stream derived by hashing the master seed with a path of tags, so
// results never depend on the order in which work is scheduled or on the number of threads.
// Distributions are implemented here (not std::*_distribution) so that a seed gives the same
// numbers with every standard library.
#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <numbers>
#include "common/portable_math.hpp"

namespace forage {

// SplitMix64 finaliser: a bijective mix of 64 bits.
constexpr uint64_t mix64(uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

// Seed of the sub-stream `tags` below `seed`: derive_seed(master, {TRIAL, 3, ROBOT, 5}).
constexpr uint64_t derive_seed(uint64_t seed, std::initializer_list<uint64_t> tags) {
  uint64_t h = mix64(seed ^ 0x6a09e667f3bcc909ULL);
  for (uint64_t t : tags) h = mix64(h ^ mix64(t + 0x3c6ef372fe94f82bULL));
  return h;
}

// Purposes, so that two consumers with the same indices never share a stream.
enum StreamTag : uint64_t {
  kTagTrial = 1,
  kTagLayout = 2,
  kTagStart = 3,
  kTagRobot = 4,
  kTagController = 5,
  kTagGenome = 6,
  kTagEvolution = 7,
  kTagEnvironment = 8,
  kTagGeneration = 9,
  kTagErrors = 10,
};

// xoshiro256** 1.0 (Blackman & Vigna): small state, fast, statistically strong.
class Rng {
 public:
  explicit Rng(uint64_t seed = 0) { reseed(seed); }

  void reseed(uint64_t seed) {
    uint64_t x = seed;
    for (auto& w : s_) {
      x += 0x9e3779b97f4a7c15ULL;
      w = mix64(x);
    }
  }

  uint64_t next_u64() {
    const uint64_t result = rotl(s_[1] * 5, 7) * 9;
    const uint64_t t = s_[1] << 17;
    s_[2] ^= s_[0];
    s_[3] ^= s_[1];
    s_[1] ^= s_[2];
    s_[0] ^= s_[3];
    s_[2] ^= t;
    s_[3] = rotl(s_[3], 45);
    return result;
  }

  // Uniform in [0, 1) with 53 random bits.
  double uniform() { return static_cast<double>(next_u64() >> 11) * 0x1.0p-53; }
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  // Uniform integer in [0, n), n > 0 (Lemire's multiply-shift, bias < 2^-64 * n).
  uint64_t below(uint64_t n) {
    return static_cast<uint64_t>((static_cast<unsigned __int128>(next_u64()) * n) >> 64);
  }
  bool bernoulli(double p) { return uniform() < p; }
  // Standard normal by Box-Muller (no cached second value: keeps the state a plain 4 words).
  double normal() {
    const double u1 = 1.0 - uniform();  // (0, 1]
    const double u2 = uniform();
    return std::sqrt(-2.0 * pmath::log(u1)) * pmath::cos(2.0 * std::numbers::pi * u2);
  }
  double normal(double mean, double stddev) { return mean + stddev * normal(); }
  double exponential(double rate) { return -pmath::log(1.0 - uniform()) / rate; }

  // The whole state, for checkpoints.
  struct State {
    uint64_t s[4];
  };
  State state() const { return {{s_[0], s_[1], s_[2], s_[3]}}; }
  void set_state(const State& st) {
    for (int i = 0; i < 4; ++i) s_[i] = st.s[i];
  }

 private:
  static constexpr uint64_t rotl(uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  uint64_t s_[4];
};

}  // namespace forage
