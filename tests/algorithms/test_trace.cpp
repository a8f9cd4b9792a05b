#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "algorithms/registry.hpp"
#include "arena/io/trace.hpp"
#include "common/error.hpp"
#include "tests/test_helpers.hpp"

namespace forage {
namespace {

namespace fs = std::filesystem;

std::string temp_path(const std::string& name) {
  return ::testing::TempDir() + name;
}

// The random walk, with every robot asking to lay a pheromone on every tick: the most markers
// the arena lets a swarm lay (none within 0.05 m of another).
class LayingEverywhere final : public Algorithm {
 public:
  explicit LayingEverywhere(std::shared_ptr<const Algorithm> inner) : inner_(std::move(inner)) {}
  std::string name() const override { return "laying-everywhere"; }
  unsigned sensors() const override { return inner_->sensors(); }
  std::unique_ptr<SwarmController> make_controller() const override {
    return std::make_unique<Controller>(inner_->make_controller());
  }

 private:
  class Controller final : public SwarmController {
   public:
    explicit Controller(std::unique_ptr<SwarmController> inner) : inner_(std::move(inner)) {}
    void begin(std::span<const TrialContext> trials) override { inner_->begin(trials); }
    void act(std::span<const World* const> worlds, std::span<const uint8_t> active,
             std::span<const RobotObservation> observations,
             std::span<RobotCommand> commands) override {
      inner_->act(worlds, active, observations, commands);
      for (RobotCommand& c : commands) c.lay = LayPheromone::here;
    }
    std::string_view robot_state(int trial, int robot) const override {
      return inner_->robot_state(trial, robot);
    }

   private:
    std::unique_ptr<SwarmController> inner_;
  };
  std::shared_ptr<const Algorithm> inner_;
};

// Forwards to a TraceWriter and keeps what the world looked like at the end.
class Recorder final : public TrialObserver {
 public:
  explicit Recorder(TraceWriter& writer) : writer_(writer) {}
  void on_start(int t, const World& w, const SwarmController& c) override {
    writer_.on_start(t, w, c);
    seeds = w.seed_positions();
  }
  void on_tick(int t, const World& w, const SwarmController& c) override {
    writer_.on_tick(t, w, c);
    live_pheromones = static_cast<int64_t>(w.pheromones().size());
    laid_pheromones = w.pheromones().laid_total();
  }
  void on_end(int t, const World& w, const TrialResult& r) override {
    final_poses = w.poses();
    writer_.on_end(t, w, r);
  }
  std::vector<Vec2> seeds;
  std::vector<RobotPose> final_poses;
  int64_t live_pheromones = 0;
  int64_t laid_pheromones = 0;

 private:
  TraceWriter& writer_;
};

struct TraceFixture {
  WorldConfig world;
  std::shared_ptr<const Algorithm> algorithm;
  int robots = 6;
  std::string distribution = "clustered";

  TraceFixture() {
    world.duration_s = 60;
    algorithm = make_algorithm("random", {}, world);
  }

  // Runs trial 0 of seed 7, traced into `path`, and reads the trace back.
  TrialResult run(const std::string& path, int every, std::vector<RobotPose>* final_poses = nullptr,
                  std::vector<Vec2>* seeds = nullptr) const {
    TraceInfo info{algorithm->name(), "kinematic", trial_seed(7, 0),
                   algorithm->pheromone_decay_per_s(world), every};
    TraceWriter writer(path, info);
    Recorder recorder(writer);
    const BatchSetup setup{&world, robots, PhysicsKind::kinematic, 0};
    const TrialSpec spec{trial_seed(7, 0), &world.distribution(distribution)};
    const TrialResult r = run_batch(*algorithm, setup, std::span(&spec, 1), &recorder)[0];
    if (final_poses) *final_poses = recorder.final_poses;
    if (seeds) *seeds = recorder.seeds;
    return r;
  }
};

int32_t mm(double m) {
  return static_cast<int32_t>(std::lround(m * 1000));
}

TEST(Trace, RoundTripsTheRun) {
  TraceFixture f;
  std::vector<RobotPose> poses;
  std::vector<Vec2> seeds;
  const std::string path = temp_path("round_trip.jsonl");
  const TrialResult r = f.run(path, 1, &poses, &seeds);
  const Trace t = read_trace(path);
  const TraceHeader& h = t.header;
  EXPECT_EQ(h.algorithm, "random");
  EXPECT_EQ(h.distribution, "clustered");
  EXPECT_EQ(h.robots, 6);
  EXPECT_EQ(h.trial_seed, trial_seed(7, 0));
  EXPECT_EQ(h.ticks_per_second, 16);
  EXPECT_DOUBLE_EQ(h.nest_radius_m, f.world.nest_radius_m);
  EXPECT_DOUBLE_EQ(h.robot_radius_m, f.world.robot_radius_m);
  ASSERT_EQ(h.seeds_mm.size(), 2 * seeds.size());
  for (std::size_t s = 0; s < seeds.size(); ++s) {
    EXPECT_EQ(h.seeds_mm[2 * s], mm(seeds[s].x));
    EXPECT_EQ(h.seeds_mm[2 * s + 1], mm(seeds[s].y));
  }
  ASSERT_EQ(t.samples.size(), static_cast<std::size_t>(r.ticks + 1));
  for (std::size_t k = 0; k < t.samples.size(); ++k) ASSERT_EQ(t.samples[k].tick, int64_t(k));
  const TraceSample& last = t.samples.back();
  for (int i = 0; i < 6; ++i) {
    EXPECT_EQ(last.pose[3 * i], mm(poses[i].position.x));
    EXPECT_EQ(last.pose[3 * i + 1], mm(poses[i].position.y));
    EXPECT_NEAR(last.pose[3 * i + 2], 1000 * wrap_angle(poses[i].heading_rad), 0.5);
  }
  // The random walk reports "searching" and "returning".
  EXPECT_EQ(t.states, (std::vector<std::string>{"searching", "returning"}));
  ASSERT_EQ(last.state.size(), 6u);
  for (int i = 0; i < 6; ++i)
    EXPECT_EQ(t.states[last.state[i]] == "returning", last.carrying[i] == 1);
}

TEST(Trace, TotalsEqualTheRunsResult) {
  TraceFixture f;
  f.world.duration_s = 300;
  f.robots = 10;
  const std::string path = temp_path("totals.jsonl.gz");
  const TrialResult r = f.run(path, 1);
  const Trace t = read_trace(path);
  ASSERT_GT(r.deliveries, 0);
  EXPECT_EQ(t.result.pickups, r.pickups);
  EXPECT_EQ(t.result.deliveries, r.deliveries);
  EXPECT_EQ(t.result.carried_at_end, r.carried_at_end);
  EXPECT_EQ(t.result.fitness, r.fitness);
  EXPECT_EQ(t.result.percent_collected, r.percent_collected);
  EXPECT_EQ(t.result.ticks, r.ticks);
  EXPECT_EQ(t.result.last_delivery_tick, r.last_delivery_tick);
  EXPECT_EQ(t.result.seed, r.seed);
  int pickups = 0, deliveries = 0;
  int64_t last_delivery = -1;
  for (const TraceSeedEvent& e : t.seed_events) {
    (e.delivery ? deliveries : pickups)++;
    if (e.delivery) last_delivery = e.tick;
  }
  EXPECT_EQ(pickups, r.pickups);
  EXPECT_EQ(deliveries, r.deliveries);
  EXPECT_EQ(last_delivery, r.last_delivery_tick);
  ASSERT_EQ(t.seconds.size(), 300u);
  EXPECT_EQ(t.seconds.back().pickups, r.pickups);
  EXPECT_EQ(t.seconds.back().deliveries, r.deliveries);
  EXPECT_EQ(t.seconds.back().fitness, r.fitness);
}

TEST(Trace, GzipAndPlainHoldTheSameRecords) {
  TraceFixture f;
  const std::string plain = temp_path("same.jsonl"), gz = temp_path("same.jsonl.gz");
  f.run(plain, 3);
  f.run(gz, 3);
  std::ifstream in(gz, std::ios::binary);
  unsigned char magic[2] = {};
  in.read(reinterpret_cast<char*>(magic), 2);
  EXPECT_EQ(magic[0], 0x1f);
  EXPECT_EQ(magic[1], 0x8b);
  EXPECT_LT(fs::file_size(gz), fs::file_size(plain) / 2);
  LineReader a(plain), b(gz);
  std::string la, lb;
  while (a.next(la)) {
    ASSERT_TRUE(b.next(lb));
    ASSERT_EQ(la, lb);
  }
  EXPECT_FALSE(b.next(lb));
}

TEST(Trace, SamplesEveryKTicksAndTheLastTick) {
  TraceFixture f;
  f.world.duration_s = 10.0 + 5.0 / 16;  // 165 ticks: the last is not a multiple of 4
  const std::string path = temp_path("every.jsonl");
  const TrialResult r = f.run(path, 4);
  const Trace t = read_trace(path);
  EXPECT_EQ(t.header.sample_every, 4);
  ASSERT_EQ(r.ticks, 165);
  ASSERT_EQ(t.samples.size(), 165u / 4 + 2);
  for (std::size_t k = 0; k + 1 < t.samples.size(); ++k)
    EXPECT_EQ(t.samples[k].tick, int64_t(4 * k));
  EXPECT_EQ(t.samples.back().tick, 165);
}

// A 30 s trial of six robots laying everywhere, markers living about 7 s (decay 1 / s), traced
// and read back, with the world's pheromone counts at the end.
struct LayingRun {
  Trace trace;
  int64_t live_pheromones = 0;
  int64_t laid_pheromones = 0;
};

LayingRun laying_trace(TraceFixture& f, const std::string& name) {
  f.world.pheromone_decay_per_s = 1.0;
  f.world.duration_s = 30;
  f.algorithm = std::make_shared<LayingEverywhere>(f.algorithm);
  const std::string path = temp_path(name + ".jsonl");
  TraceInfo info{"laying-everywhere", "kinematic", 5, 1.0, 1};
  TraceWriter writer(path, info);
  Recorder recorder(writer);
  const BatchSetup setup{&f.world, 6, PhysicsKind::kinematic, 0};
  const TrialSpec spec{5, &f.world.distribution("random")};
  run_batch(*f.algorithm, setup, std::span(&spec, 1), &recorder);
  return {read_trace(path), recorder.live_pheromones, recorder.laid_pheromones};
}

TEST(Trace, RecordsPheromonesLaidAndExpired) {
  TraceFixture f;
  f.world.pheromone_reinforcement = false;  // every marker lives its whole life
  const LayingRun recorder = laying_trace(f, "pheromones");
  const Trace& t = recorder.trace;
  ASSERT_GT(recorder.live_pheromones, 0);
  EXPECT_EQ(static_cast<int64_t>(t.pheromones.size()), recorder.laid_pheromones);
  int64_t live = 0;
  for (std::size_t k = 0; k < t.pheromones.size(); ++k) {
    const TracePheromone& p = t.pheromones[k];
    EXPECT_EQ(p.serial, int64_t(k));
    if (p.expired_tick < 0) {
      ++live;
    } else {
      // exp(-1 * age) <= 0.001 first at age 6.9 s = 111 ticks.
      EXPECT_EQ(p.expired_tick - p.birth_tick, 111);
    }
  }
  EXPECT_EQ(live, recorder.live_pheromones);
  EXPECT_EQ(t.seconds.back().pheromones, recorder.live_pheromones);
}

// Reinforced markers (SPEC 1): a marker refreshed during its queued life expires under its old
// serial at that life's end and is laid again under a new serial with the birth of its last
// refresh (earlier than the serial before it); none expires early. The reader's markers are
// the world's queue.
TEST(Trace, RecordsReinforcedPheromonesAsRequeued) {
  TraceFixture f;
  const LayingRun recorder = laying_trace(f, "refreshed");
  const Trace& t = recorder.trace;
  int64_t live = 0, requeued = 0;
  for (std::size_t k = 0; k < t.pheromones.size(); ++k) {
    const TracePheromone& p = t.pheromones[k];
    if (p.expired_tick < 0) ++live;
    if (p.expired_tick >= 0) {
      EXPECT_GE(p.expired_tick - p.birth_tick, 111) << "serial " << p.serial;
    }
    if (k > 0 && p.birth_tick < t.pheromones[k - 1].birth_tick) ++requeued;
  }
  EXPECT_GT(requeued, 0) << "nothing was requeued";
  EXPECT_EQ(live, recorder.live_pheromones);
  EXPECT_EQ(t.seconds.back().pheromones, recorder.live_pheromones);
}

// The issue's budget: 30 robots, 30 minutes, every tick, under 20 MB, even for a swarm that
// lays as many pheromones as the arena allows.
TEST(Trace, ALongBusyTraceStaysUnder20MB) {
  TraceFixture f;
  f.world.duration_s = 1800;
  f.robots = 30;
  f.algorithm = std::make_shared<LayingEverywhere>(f.algorithm);
  const std::string path = temp_path("long.jsonl.gz");
  const TrialResult r = f.run(path, 1);
  EXPECT_EQ(r.ticks, 28800);
  const auto bytes = fs::file_size(path);
  std::printf("30 robots x 1800 s, every tick, pheromones everywhere: %.1f MB\n", bytes / 1e6);
  EXPECT_LT(bytes, 20'000'000u);
  EXPECT_EQ(read_trace(path).samples.size(), 28801u);
}

TEST(Trace, AnUnfinishedTraceLeavesNoFile) {
  const std::string path = temp_path("unfinished.jsonl");
  fs::remove(path);
  {
    TraceWriter writer(path, {"random", "kinematic", 1, 0.0382, 1});
    // Destroyed without a trial ending (as when the run throws).
  }
  EXPECT_FALSE(fs::exists(path));
  for (const auto& e : fs::directory_iterator(::testing::TempDir())) {
    EXPECT_EQ(e.path().filename().string().find(".unfinished.jsonl.tmp"), std::string::npos);
  }
}

// --- Malformed traces -------------------------------------------------------------------

std::vector<std::string> lines_of(const std::string& path) {
  LineReader in(path);
  std::vector<std::string> lines;
  std::string line;
  while (in.next(line)) lines.push_back(line);
  return lines;
}

std::string write_lines(const std::string& name, const std::vector<std::string>& lines) {
  const std::string path = temp_path(name);
  std::ofstream out(path, std::ios::binary);
  for (const auto& l : lines) out << l << '\n';
  return path;
}

void expect_rejected(const std::string& path, const std::string& fragment) {
  try {
    read_trace(path);
    ADD_FAILURE() << path << ": accepted";
  } catch (const UserError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind(path + ": ", 0), 0u) << what;
    EXPECT_NE(what.find(fragment), std::string::npos)
        << "expected '" << fragment << "' in: " << what;
  }
}

class MalformedTrace : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    TraceFixture f;
    f.world.duration_s = 120;  // long enough for pickups and deliveries
    f.robots = 10;
    good_ = new std::vector<std::string>;
    const std::string path = temp_path("good.jsonl");
    f.run(path, 1);
    *good_ = lines_of(path);
  }
  static void TearDownTestSuite() { delete good_; }

  // The good trace with line `k` (0-based) replaced (`erase`: removed).
  static std::string edited(const std::string& name, std::size_t k, const std::string& line,
                            bool erase = false) {
    auto lines = *good_;
    if (erase) {
      lines.erase(lines.begin() + static_cast<std::ptrdiff_t>(k));
    } else {
      lines[k] = line;
    }
    return write_lines(name, lines);
  }
  static std::size_t find(const std::string& fragment) {
    for (std::size_t k = 0; k < good_->size(); ++k) {
      if ((*good_)[k].find(fragment) != std::string::npos) return k;
    }
    ADD_FAILURE() << "no line with " << fragment;
    return 0;
  }
  static std::vector<std::string>* good_;
};
std::vector<std::string>* MalformedTrace::good_ = nullptr;

TEST_F(MalformedTrace, MissingOrEmptyOrBinary) {
  expect_rejected(temp_path("nonexistent.jsonl"), "no such file");
  expect_rejected(write_lines("empty.jsonl", {}), "empty file");
  const std::string binary = temp_path("binary.jsonl");
  std::ofstream(binary, std::ios::binary) << std::string(
      "\x7f"
      "ELF\x02\x01\x01\0\0\0\n\x03",
      12);
  expect_rejected(binary, "line 1: not JSON");
  expect_rejected(write_lines("array.jsonl", {"[1,2,3]"}), "line 1: expected a JSON object");
  expect_rejected(write_lines("other.jsonl", {R"({"format":"geojson"})"}), "not a forage trace");
}

TEST_F(MalformedTrace, WrongVersionOrTypes) {
  const std::string header = (*good_)[0];
  expect_rejected(
      edited("v2.jsonl", 0,
             std::string(header).replace(header.find("\"version\":1"), 11, "\"version\":2")),
      "line 1: trace format version 2 is not supported");
  expect_rejected(
      edited("robots.jsonl", 0,
             std::string(header).replace(header.find("\"robots\":10"), 11, "\"robots\":\"10\"")),
      "line 1: \"robots\": expected an integer, got string");
  const std::size_t s = find("\"type\":\"sample\",\"tick\":5,");
  std::string sample = (*good_)[s];
  expect_rejected(edited("short_pose.jsonl", s,
                         std::string(sample).replace(sample.find("\"pose\":["), 8, "\"pose\":[1,")),
                  fmt::format("line {}: \"pose\": expected 30 values, got 31", s + 1));
  const std::size_t first_value = sample.find("\"pose\":[") + 8;
  expect_rejected(edited("float_pose.jsonl", s,
                         std::string(sample).replace(
                             first_value, sample.find(',', first_value) - first_value, "0.5")),
                  fmt::format("line {}: \"pose\": expected an integer, got number", s + 1));
  expect_rejected(edited("unknown.jsonl", s, R"({"type":"teleport","tick":5})"),
                  fmt::format("line {}: unknown record type \"teleport\"", s + 1));
  expect_rejected(edited("garbage.jsonl", s, "{\"type\":\"sample\",\"tick\":"),
                  fmt::format("line {}: not JSON", s + 1));
}

TEST_F(MalformedTrace, InconsistentRecords) {
  const std::size_t p = find("\"type\":\"pickup\"");
  expect_rejected(edited("no_pickup.jsonl", p, "", true), "disagrees with the pickup and delivery");
  const std::size_t d = find("\"type\":\"delivery\"");
  const nlohmann::json delivery = nlohmann::json::parse((*good_)[d]);
  const int other_seed = delivery["seed"].get<int>() == 0 ? 1 : 0;
  expect_rejected(
      edited("wrong_seed.jsonl", d,
             fmt::format(R"({{"type":"delivery","tick":{},"robot":{},"seed":{}}})",
                         delivery["tick"].get<int>(), delivery["robot"].get<int>(), other_seed)),
      fmt::format("line {}: robot {} delivers seed {} it does not carry", d + 1,
                  delivery["robot"].get<int>(), other_seed));
  const std::size_t s = find("\"type\":\"second\"");
  std::string second = (*good_)[s];
  const auto at = second.find("\"fitness\":");
  expect_rejected(edited("second.jsonl", s,
                         second.substr(0, second.find("\"pickups\":")) +
                             "\"pickups\":999,\"deliveries\":0,\"carried\":0,"
                             "\"pheromones\":0," +
                             second.substr(at)),
                  "disagree with the events");
  const std::size_t back = find("\"tick\":9,");
  expect_rejected(
      edited(
          "order.jsonl", back + 40,
          R"({"type":"second","tick":3,"second":0,"pickups":0,"deliveries":0,"carried":0,"pheromones":0,"fitness":0})"),
      "comes after tick");
}

TEST_F(MalformedTrace, Truncated) {
  auto lines = *good_;
  lines.pop_back();
  expect_rejected(write_lines("no_end.jsonl", lines), "no \"end\" record");
  const std::string cut = temp_path("cut.jsonl");
  {
    std::ofstream out(cut, std::ios::binary);
    for (const auto& l : *good_) out << l << '\n';
    out << "{\"type\":\"sam";
  }
  expect_rejected(cut, "truncated (the file ends in the middle of a line)");
  lines = *good_;
  lines.push_back((*good_)[2]);
  expect_rejected(write_lines("after_end.jsonl", lines), "after the \"end\" record");
  // A gzip file cut short.
  TraceFixture f;
  const std::string gz = temp_path("cut.jsonl.gz");
  f.run(gz, 1);
  const auto size = fs::file_size(gz);
  fs::resize_file(gz, size / 2);
  expect_rejected(gz, "truncated compressed data");
}

// --- The command line -------------------------------------------------------------------

TEST(TraceCli, RunWritesATraceWhoseTotalsMatchItsOutput) {
  const std::string path = temp_path("cli.jsonl.gz");
  const auto r =
      testing::run_forage("run -n 4 -d random --duration 120 -s 3 --json --trace " + path);
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  const Trace t = read_trace(path);
  EXPECT_EQ(t.result.pickups, j["per_trial"][0]["pickups"].get<int>());
  EXPECT_EQ(t.result.deliveries, j["per_trial"][0]["deliveries"].get<int>());
  EXPECT_EQ(t.result.seed, j["per_trial"][0]["seed"].get<uint64_t>());
  EXPECT_EQ(t.header.distribution, "random");
  EXPECT_EQ(t.header.robots, 4);
  // Tracing does not change the run.
  const auto untraced = testing::run_forage("run -n 4 -d random --duration 120 -s 3 --json");
  auto a = nlohmann::json::parse(untraced.out);
  auto b = j;
  a.erase("wall_seconds");
  b.erase("wall_seconds");
  EXPECT_EQ(a, b);
}

TEST(TraceCli, BadTraceOptionsAreClearErrors) {
  testing::expect_user_error("run -k 2 --trace " + temp_path("x.jsonl"),
                             "--trace: records one trial");
  testing::expect_user_error("run --trace-every 4", "--trace-every: needs --trace");
  testing::expect_user_error("run --trace-every 0 --trace " + temp_path("x.jsonl"),
                             "--trace-every");
  testing::expect_user_error("run --duration 1 --trace /nonexistent-dir/t.jsonl",
                             "/nonexistent-dir/t.jsonl");
  testing::expect_user_error("view " + temp_path("nonexistent.jsonl"),
                             "nonexistent.jsonl: no such file");
  const std::string bad =
      write_lines("view_bad.jsonl", {R"({"format":"forage-trace","version":7})"});
  testing::expect_user_error("view " + bad, "view_bad.jsonl: line 1: trace format version 7");
  const std::string good = temp_path("view_good.jsonl");
  ASSERT_EQ(testing::run_forage("run --duration 2 --trace " + good).status, 0);
  testing::expect_user_error("view " + good + " --port 70000", "--port");
  testing::expect_user_error("view " + good + " --viewer-dir /tmp/nowhere",
                             "not the viewer's folder");
}

}  // namespace
}  // namespace forage
