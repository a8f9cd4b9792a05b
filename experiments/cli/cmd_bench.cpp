// forage bench: whole trials on one thread for about T seconds; robot-ticks per second.
#include <chrono>
#include <cstdio>
#include <optional>

#include <nlohmann/json.hpp>

#include "common/error.hpp"
#include "common/simd.hpp"
#include "experiments/cli/commands.hpp"
#include "experiments/cli/scenario.hpp"

namespace forage::cli {
namespace {

struct BenchOptions {
  ScenarioOptions scenario;
  double seconds = 5.0;
  std::optional<int> batch;  // default: the algorithm's lockstep_trials()
  bool json = false;
};

void bench(const BenchOptions& o) {
  if (!(o.seconds > 0) || o.seconds > 86400)
    fail("--seconds: must be in (0, 86400], got {}", o.seconds);
  if (o.batch && (*o.batch < 1 || *o.batch > 1000)) {
    fail("--batch: must be between 1 and 1000, got {}", *o.batch);
  }
  auto sc = resolve_scenario(o.scenario);
  const int batch = o.batch.value_or(sc->algorithm->lockstep_trials());
  using clock = std::chrono::steady_clock;
  const auto start = clock::now();
  double wall = 0;
  int64_t robot_ticks = 0, trials = 0;
  std::vector<TrialSpec> specs(batch);
  do {
    for (auto& s : specs)
      s = {trial_seed(sc->seed, static_cast<uint64_t>(trials++)), sc->distribution};
    for (const auto& r : run_batch(*sc->algorithm, sc->setup, specs))
      robot_ticks += r.ticks * r.robots;
    wall = std::chrono::duration<double>(clock::now() - start).count();
  } while (wall < o.seconds);
  const double rate = robot_ticks / wall;
  if (o.json) {
    nlohmann::ordered_json j{{"algorithm", o.scenario.algorithm},
                             {"distribution", sc->distribution->name},
                             {"robots", sc->setup.robots},
                             {"physics", sc->physics_name},
                             {"batch", batch},
                             {"trials", trials},
                             {"robot_ticks", robot_ticks},
                             {"wall_seconds", wall},
                             {"robot_ticks_per_second", rate},
                             {"trials_per_second", trials / wall},
                             {"ns_per_robot_tick", 1e9 / rate},
                             {"network_simd", simd_target()}};
    std::printf("%s\n", j.dump(2).c_str());
  } else {
    std::printf(
        "%s, %d robots, %s physics, batches of %d: %.3g robot-ticks/s (%.1f ns each), "
        "%.3g trials/s (%lld trials in %.1f s, one thread; network kernel: %s)\n",
        o.scenario.algorithm.c_str(), sc->setup.robots, sc->physics_name.c_str(), batch, rate,
        1e9 / rate, trials / wall, static_cast<long long>(trials), wall, simd_target().c_str());
  }
}

}  // namespace

void add_bench_command(CLI::App& app) {
  auto opts = std::make_shared<BenchOptions>();
  CLI::App* c =
      app.add_subcommand("bench", "Measure simulation speed (robot-ticks per second, one thread)");
  opts->scenario.add_to(*c);
  c->add_option("--seconds,-t", opts->seconds, "How long to run")->capture_default_str();
  c->add_option("--batch", opts->batch,
                "Trials advanced in lockstep per batch (default: as the algorithm trains; "
                "NeatFA 10, others 1)");
  c->add_flag("--json", opts->json, "Print one JSON object");
  c->callback([opts] { bench(*opts); });
}

}  // namespace forage::cli
