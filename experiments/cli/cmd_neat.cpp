// `forage neat xor|pole`: the NEAT paper's benchmarks, run R times, summarised.
#include <cstdio>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "algorithms/neatfa/neat/tasks/benchmark.hpp"
#include "algorithms/neatfa/neat/tasks/pole.hpp"
#include "algorithms/neatfa/neat/tasks/pole_nv.hpp"
#include "algorithms/neatfa/neat/tasks/xor.hpp"
#include "common/limits.hpp"
#include "common/progress.hpp"
#include "common/toml_reader.hpp"
#include "experiments/cli/commands.hpp"
#include "experiments/cli/options.hpp"

namespace forage::cli {
namespace {

struct BenchmarkOptions {
  int runs = 100;
  std::optional<int> population;  // default: the task's config
  int generations = 100;
  uint64_t seed = 1;
  std::optional<int> threads;
  std::string config_file;
  bool json = false;
};

void add_common_options(CLI::App& cmd, BenchmarkOptions& o) {
  cmd.add_option("--runs", o.runs, "Independent runs")->check(CLI::Range(1, 100000));
  cmd.add_option("--population", o.population, "Population size (default: the paper's 150)")
      ->check(CLI::Range(1, kMaxPopulation));
  cmd.add_option("--generations", o.generations, "Generations before a run counts as failed")
      ->check(CLI::Range(1, kMaxGenerations));
  cmd.add_option("--seed", o.seed, "Master seed (run i uses a stream derived from it)");
  add_threads_option(cmd, o.threads);
  cmd.add_option("--config", o.config_file, "TOML file of NEAT keys overriding the paper's")
      ->check(non_empty());
  cmd.add_flag("--json", o.json, "Print the summary as JSON");
}

// `generalises`: the task has a generalisation test, whose mean score is then reported too.
void print_summary(const std::string& task, const neat::tasks::BenchmarkSummary& s,
                   bool generalises, bool json) {
  if (json) {
    nlohmann::json j = {{"runs", s.runs},
                        {"population", s.population},
                        {"mean_evaluations", s.mean_evaluations},
                        {"worst_evaluations", s.worst_evaluations},
                        {"failures", s.failures},
                        {"mean_hidden_nodes", s.mean_hidden_nodes},
                        {"mean_connections", s.mean_connections},
                        {"wall_seconds", s.wall_seconds}};
    if (generalises) j["mean_generalisation"] = s.mean_generalisation;
    std::printf("%s\n", j.dump(2).c_str());
    return;
  }
  std::string text = fmt::format(
      "NEAT {}: {} runs, population {}\n"
      "  mean evaluations   {:.1f}\n"
      "  worst evaluations  {}\n"
      "  failures           {}\n"
      "  mean hidden nodes  {:.2f}\n"
      "  mean connections   {:.2f}\n",
      task, s.runs, s.population, s.mean_evaluations, s.worst_evaluations, s.failures,
      s.mean_hidden_nodes, s.mean_connections);
  if (generalises) {
    text += fmt::format("  generalisation     {:.1f} of 625 start states\n", s.mean_generalisation);
  }
  text += fmt::format("  wall seconds       {:.2f}\n", s.wall_seconds);
  std::printf("%s", text.c_str());
}

// The task sees the final config (a --config file may change e.g. the activation function).
using TaskFactory = std::function<neat::tasks::Task(const neat::Config&)>;

void run(const std::string& task_name, neat::Config config, const TaskFactory& make_task,
         const BenchmarkOptions& o) {
  if (!o.config_file.empty()) {
    TomlReader reader = TomlReader::from_file(o.config_file);
    config = neat::read_config(reader, config);
  }
  if (o.population) config.population_size = *o.population;
  config.validate();
  Progress progress("neat " + task_name, o.runs);
  const neat::tasks::Task task = make_task(config);
  const auto summary =
      neat::tasks::run_benchmark(config, task, o.runs, o.generations, o.seed,
                                 thread_count(o.threads), [&](int done) { progress.update(done); });
  progress.finish();
  print_summary(task_name, summary, bool(task.champion_test), o.json);
}

}  // namespace

void add_neat_command(CLI::App& app) {
  CLI::App* neat = app.add_subcommand("neat", "NEAT benchmarks from the paper (XOR, double pole)");
  neat->require_subcommand(1);

  auto xor_options = std::make_shared<BenchmarkOptions>();
  CLI::App* xor_cmd = neat->add_subcommand(
      "xor", "XOR: evaluations until all four outputs are on the right side of 0.5");
  add_common_options(*xor_cmd, *xor_options);
  xor_cmd->callback([xor_options] {
    run(
        "xor", neat::tasks::xor_config(),
        [](const neat::Config& c) { return neat::tasks::xor_task(c); }, *xor_options);
  });

  auto pole_options = std::make_shared<BenchmarkOptions>();
  auto pole_settings = std::make_shared<neat::tasks::PoleSettings>();
  auto no_velocities = std::make_shared<bool>(false);
  pole_options->runs = 50;
  pole_options->generations = 200;
  CLI::App* pole_cmd = neat->add_subcommand(
      "pole", "Double pole balancing: evaluations until 100,000 steps balanced");
  add_common_options(*pole_cmd, *pole_options);
  CLI::Option* angle = pole_cmd->add_option(
      "--initial-angle", pole_settings->initial_angle_degrees,
      "Long pole's initial angle in degrees (default 1, without velocities 4.5)");
  pole_cmd->add_option("--max-steps", pole_settings->max_steps, "Steps that count as balanced")
      ->check(CLI::Range(1, 100000000));
  pole_cmd->add_flag("--no-velocities", *no_velocities,
                     "The network sees no velocities (Gruau's fitness, recurrent networks, "
                     "population 1,000; a solution must also generalise)");
  pole_cmd->callback([pole_options, pole_settings, no_velocities, angle] {
    neat::tasks::PoleSettings settings = *pole_settings;
    if (!*no_velocities) {
      run(
          "pole", neat::tasks::pole_config(),
          [settings](const neat::Config& c) { return neat::tasks::pole_task(c, settings); },
          *pole_options);
      return;
    }
    if (angle->count() == 0) settings.initial_angle_degrees = 4.5;
    run(
        "pole without velocities", neat::tasks::pole_nv_config(),
        [settings](const neat::Config& c) { return neat::tasks::pole_nv_task(c, settings); },
        *pole_options);
  });
}

}  // namespace forage::cli
