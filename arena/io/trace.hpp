#pragma once
// Traces: one trial recorded as JSON lines (docs/trace-format.md), for the replay viewer and
// the overhead pictures. The writer is a TrialObserver and knows only the arena's interfaces,
// so it records any algorithm. The reader validates everything it reads.
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "arena/trial.hpp"
#include "common/line_file.hpp"

namespace forage {

inline constexpr int kTraceVersion = 1;

// What a trace records that the World does not know.
struct TraceInfo {
  std::string algorithm;
  std::string physics;
  uint64_t trial_seed = 0;
  double pheromone_decay_per_s = 0.0;
  int sample_every = 1;  // robot poses every k ticks (events are recorded every tick)
};

// Records trial `trial` of the batch it observes into `path` (gzip if it ends in .gz). The file
// appears under its name only when the trial ends.
class TraceWriter final : public TrialObserver {
 public:
  TraceWriter(std::filesystem::path path, TraceInfo info, int trial = 0);

  void on_start(int trial, const World& world, const SwarmController& controller) override;
  void on_tick(int trial, const World& world, const SwarmController& controller) override;
  void on_end(int trial, const World& world, const TrialResult& result) override;

 private:
  void write_sample(const World& world, const SwarmController& controller);
  void write_seed_events(const World& world);
  void write_pheromones(const World& world);
  void write_second(const World& world);
  // The index of a state label, announcing a new one with a "state" record.
  int state_index(const std::string& label);

  LineWriter out_;
  TraceInfo info_;
  int trial_;
  const SwarmController* controller_ = nullptr;  // for the last sample, written by on_end
  std::vector<std::string> state_names_;         // index -> label, in order of first appearance
  std::vector<std::string> last_labels_;         // the state labels of the last sample
  std::vector<int> last_carrying_;
  int64_t last_sample_tick_ = -1;
  int64_t laid_end_ = 0;     // serials below this have been recorded as laid
  int64_t expired_end_ = 0;  // serials below this have been recorded as expired
};

// A trace read back. Positions are millimetres and headings milliradians, as in the file.
struct TraceHeader {
  std::string algorithm;
  std::string distribution;
  std::string physics;
  int robots = 0;
  uint64_t trial_seed = 0;
  int ticks_per_second = 0;
  int sample_every = 1;
  double duration_s = 0.0;  // the configured trial length (a trial may end earlier)
  double arena_half_m = 0.0;
  double nest_radius_m = 0.0;
  double light_height_m = 0.0;
  double robot_radius_m = 0.0;
  double seed_radius_m = 0.0;
  double pickup_radius_m = 0.0;
  double pheromone_decay_per_s = 0.0;
  double pheromone_min_weight = 0.0;
  std::vector<int32_t> seeds_mm;  // x0, y0, x1, y1, ...
};

struct TraceSample {
  int64_t tick = 0;
  std::vector<int32_t> pose;      // x_mm, y_mm, heading_mrad per robot
  std::vector<uint8_t> carrying;  // per robot (carried forward from earlier samples)
  std::vector<int> state;         // per robot, an index into Trace::states; empty if none
};

struct TraceSeedEvent {
  int64_t tick = 0;
  int robot = 0;
  int seed = 0;
  bool delivery = false;
};

struct TracePheromone {
  int64_t serial = 0;
  int64_t birth_tick = 0;
  int32_t x_mm = 0;
  int32_t y_mm = 0;
  int64_t expired_tick = -1;  // -1: still present at the end
};

struct TraceSecond {
  int64_t tick = 0;
  int pickups = 0;
  int deliveries = 0;
  int carried = 0;
  int64_t pheromones = 0;
  double fitness = 0.0;
};

struct Trace {
  TraceHeader header;
  std::vector<std::string> states;
  std::vector<TraceSample> samples;
  std::vector<TraceSeedEvent> seed_events;
  std::vector<TracePheromone> pheromones;
  std::vector<TraceSecond> seconds;
  TrialResult result;
};

// Reads and validates a trace; anything malformed is a UserError "FILE: line N: ...".
Trace read_trace(const std::filesystem::path& path);

}  // namespace forage
