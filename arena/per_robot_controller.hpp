#pragma once
// For algorithms whose robots each run their own small program (CPFA, DDSA, the random walk):
// wraps a per-robot Brain into a SwarmController. A Brain type provides
//   Brain(const Params&, const TrialContext&, int robot_index);
//   RobotCommand step(const RobotObservation&, const World&);
//   std::string_view state_name() const;
#include <new>
#include <vector>

#include "arena/controller.hpp"

namespace forage {

template <typename Brain, typename Params>
class PerRobotController final : public SwarmController {
 public:
  explicit PerRobotController(const Params& params) : params_(params) {}

  void begin(std::span<const TrialContext> trials) override {
    brains_.clear();
    robots_ = trials.empty() ? 0 : trials[0].robots;
    for (const TrialContext& t : trials) {
      for (int r = 0; r < t.robots; ++r) brains_.emplace_back(params_, t, r);
    }
  }

  void act(std::span<const World* const> worlds, std::span<const uint8_t> active,
           std::span<const RobotObservation> obs, std::span<RobotCommand> commands) override {
    for (std::size_t t = 0; t < worlds.size(); ++t) {
      if (!active[t]) continue;
      for (int r = 0; r < robots_; ++r) {
        const std::size_t k = t * robots_ + r;
        // Built in place: the brain's returned command initialises the slot directly (copy
        // elision). Assigned, it went through the stack, and the copy's one wide load waited
        // for the callee's narrower stores to it (a store-forwarding stall).
        ::new (&commands[k]) RobotCommand(brains_[k].step(obs[k], *worlds[t]));
      }
    }
  }

  std::string_view robot_state(int trial, int robot) const override {
    return brains_[static_cast<std::size_t>(trial) * robots_ + robot].state_name();
  }

 private:
  const Params& params_;
  int robots_ = 0;
  std::vector<Brain> brains_;
};

}  // namespace forage
