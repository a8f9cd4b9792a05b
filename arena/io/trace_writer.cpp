// Writes the trace format of docs/trace-format.md.
#include <cmath>
#include <string>

#include <nlohmann/json.hpp>

#include "arena/io/rules_json.hpp"
#include "arena/io/trace.hpp"
#include "common/error.hpp"

namespace forage {
namespace {

using Json = nlohmann::ordered_json;

// Millimetres and milliradians: a pose in three small integers keeps a 30-robot, 30-minute
// trace of every tick near 15 MB before compression.
int32_t to_mm(double metres) {
  return static_cast<int32_t>(std::lround(metres * 1000.0));
}
int32_t to_mrad(double radians) {
  return static_cast<int32_t>(std::lround(wrap_angle(radians) * 1000.0));
}

Json result_json(const TrialResult& r) {
  // Seeds are 64-bit: strings, because JavaScript numbers keep only 53 bits.
  return {{"seed", std::to_string(r.seed)},
          {"robots", r.robots},
          {"seeds_total", r.seeds_total},
          {"pickups", r.pickups},
          {"deliveries", r.deliveries},
          {"carried_at_end", r.carried_at_end},
          {"fitness", r.fitness},
          {"percent_collected", r.percent_collected},
          {"fitness_percent", r.fitness_percent},
          {"ticks", r.ticks},
          {"last_delivery_tick", r.last_delivery_tick}};
}

Json header_json(const World& w, const TraceInfo& info) {
  const WorldConfig& c = w.config();
  Json seeds = Json::array();
  for (const Vec2& s : w.seed_positions()) {
    seeds.push_back(to_mm(s.x));
    seeds.push_back(to_mm(s.y));
  }
  return {{"format", "forage-trace"},
          {"version", kTraceVersion},
          {"algorithm", info.algorithm},
          {"distribution", w.distribution().name},
          {"physics", info.physics},
          {"robots", w.robot_count()},
          {"trial_seed", std::to_string(info.trial_seed)},
          {"ticks_per_second", c.ticks_per_second},
          {"sample_every", info.sample_every},
          {"duration_s", c.duration_s},
          {"units", {{"position", "mm"}, {"heading", "mrad"}}},
          {"arena_half_m", c.arena_half_m},
          {"nest", {{"x_m", 0.0}, {"y_m", 0.0}, {"radius_m", c.nest_radius_m}}},
          {"light_height_m", c.light_height_m},
          {"robot_radius_m", c.robot_radius_m},
          {"seed_radius_m", c.seed_radius_m},
          {"pickup_radius_m", w.seed_sensing().radius_m},
          {"world_rules", world_rules_json(c)},
          {"pheromone_decay_per_s", info.pheromone_decay_per_s},
          {"pheromone_min_weight", c.pheromone_min_weight},
          {"seeds", seeds}};
}

}  // namespace

TraceWriter::TraceWriter(std::filesystem::path path, TraceInfo info, int trial)
    : out_(std::move(path)), info_(std::move(info)), trial_(trial) {
  if (info_.sample_every < 1) fail("trace: sample_every must be at least 1");
}

void TraceWriter::on_start(int trial, const World& world, const SwarmController& controller) {
  if (trial != trial_) return;
  out_.write_line(header_json(world, info_).dump());
  controller_ = &controller;
  // "No label" is the state before the first sample, so that an algorithm that reports none
  // writes no state arrays at all.
  last_labels_.assign(world.robot_count(), "");
  last_carrying_.assign(world.robot_count(), -1);
  write_sample(world, controller);
}

void TraceWriter::on_tick(int trial, const World& world, const SwarmController& controller) {
  if (trial != trial_) return;
  // Events first: a sample then agrees with every event up to its tick.
  write_seed_events(world);
  write_pheromones(world);
  if (world.tick() % info_.sample_every == 0) write_sample(world, controller);
  if (world.tick() % world.config().ticks_per_second == 0) write_second(world);
}

void TraceWriter::on_end(int trial, const World& world, const TrialResult& result) {
  if (trial != trial_) return;
  // The last pose of a trial that ends between samples.
  if (last_sample_tick_ != world.tick()) write_sample(world, *controller_);
  out_.write_line(
      Json{{"type", "end"}, {"tick", world.tick()}, {"result", result_json(result)}}.dump());
  out_.commit();
}

void TraceWriter::write_sample(const World& world, const SwarmController& controller) {
  const int n = world.robot_count();
  Json pose = Json::array();
  for (const RobotPose& p : world.poses()) {
    pose.push_back(to_mm(p.position.x));
    pose.push_back(to_mm(p.position.y));
    pose.push_back(to_mrad(p.heading_rad));
  }
  Json sample{{"type", "sample"}, {"tick", world.tick()}, {"pose", std::move(pose)}};
  // Carrying flags and states change rarely: written only when they differ from the last
  // sample's.
  std::vector<int> carrying(n);
  for (int r = 0; r < n; ++r) carrying[r] = world.carried_seed(r) >= 0 ? 1 : 0;
  if (carrying != last_carrying_) {
    sample["carrying"] = carrying;
    last_carrying_ = std::move(carrying);
  }
  bool labels_changed = false;
  for (int r = 0; r < n; ++r) {
    const std::string_view label = controller.robot_state(trial_, r);
    if (label != last_labels_[r]) {
      last_labels_[r] = label;
      labels_changed = true;
    }
  }
  if (labels_changed) {
    Json state = Json::array();
    for (const std::string& label : last_labels_) state.push_back(state_index(label));
    sample["state"] = std::move(state);
  }
  out_.write_line(sample.dump());
  last_sample_tick_ = world.tick();
}

int TraceWriter::state_index(const std::string& label) {
  for (std::size_t k = 0; k < state_names_.size(); ++k) {
    if (state_names_[k] == label) return static_cast<int>(k);
  }
  state_names_.push_back(label);
  const int index = static_cast<int>(state_names_.size()) - 1;
  // Precedes the sample that first uses it.
  out_.write_line(Json{{"type", "state"}, {"index", index}, {"name", label}}.dump());
  return index;
}

void TraceWriter::write_seed_events(const World& world) {
  for (const SeedEvent& e : world.events_this_tick()) {
    out_.write_line(Json{
        {"type", e.delivery ? "delivery" : "pickup"},
        {"tick", world.tick()},
        {"robot", e.robot},
        {"seed",
         e.seed}}.dump());
  }
}

void TraceWriter::write_pheromones(const World& world) {
  const PheromoneField& field = world.pheromones();
  const int64_t oldest_live = field.size() > 0 ? field.serial(0) : field.laid_total();
  // A marker laid and expired within one step (a lifetime under a tick) is never seen alive:
  // its serial is skipped by "laid" and covered by "expired".
  const int64_t first_new = std::max(laid_end_, oldest_live);
  for (int64_t s = first_new; s < field.laid_total();) {
    const std::size_t k0 = static_cast<std::size_t>(s - oldest_live);
    const int64_t birth = field.birth_tick(k0);
    Json xy = Json::array();
    for (; s < field.laid_total() &&
           field.birth_tick(static_cast<std::size_t>(s - oldest_live)) == birth;
         ++s) {
      const Vec2 p = field.position(static_cast<std::size_t>(s - oldest_live));
      xy.push_back(to_mm(p.x));
      xy.push_back(to_mm(p.y));
    }
    out_.write_line(Json{
        {"type", "laid"},
        {"tick", world.tick()},
        {"first_serial", field.serial(k0)},
        {"birth_tick", birth},
        {"xy",
         std::move(xy)}}.dump());
  }
  laid_end_ = field.laid_total();
  if (oldest_live > expired_end_) {
    out_.write_line(Json{{"type", "expired"},
                         {"tick", world.tick()},
                         {"first_serial", expired_end_},
                         {"count", oldest_live - expired_end_}}
                        .dump());
    expired_end_ = oldest_live;
  }
}

void TraceWriter::write_second(const World& world) {
  out_.write_line(Json{{"type", "second"},
                       {"tick", world.tick()},
                       {"second", world.tick() / world.config().ticks_per_second},
                       {"pickups", world.pickups()},
                       {"deliveries", world.deliveries()},
                       {"carried", world.carried_count()},
                       {"pheromones", static_cast<int64_t>(world.pheromones().size())},
                       {"fitness", world.fitness()}}
                      .dump());
}

}  // namespace forage
