#include "algorithms/cpfa/tuning_output.hpp"

#include <fmt/format.h>

#include "common/atomic_file.hpp"
#include "common/error.hpp"

namespace forage {

namespace {

std::string describe_budget(const TuningConfig& c) {
  if (c.kind == "ga") {
    const GaSettings& g = c.ga;
    return fmt::format(
        "GA: population {}, generations {}, tournament {}, crossover {}, mutation {} x N(0, {}), "
        "elitism {}",
        g.population, g.generations, g.tournament, g.crossover_rate, g.mutation_rate,
        g.mutation_stddev, g.elitism);
  }
  const NloptSettings& n = c.nlopt;
  return fmt::format("NLopt {}: {} evaluations{}", n.algorithm, n.evaluations,
                     n.population > 0 ? fmt::format(", population {}", n.population) : "");
}

}  // namespace

std::string describe_tuned_set(const TuningConfig& c, const TunedSet& best, long evaluations,
                               const std::string& command) {
  const EvaluationSettings& e = c.evaluation;
  const int seeds = c.world.distribution(e.distribution).seed_count();
  const double per_trial = best.fitness / e.trials;
  return fmt::format(
      "CPFA parameter set tuned by forage evolve cpfa\n"
      "command: {}\n"
      "tuner: {}; seed {}\n"
      "evaluation: {} robots, {}, {} trials of {} s per evaluation, {} physics\n"
      "fitness: {} seeds delivered over the {} trials ({:.1f} per trial, {:.2f} % collected), {}\n"
      "after {} evaluations",
      command, describe_budget(c), c.seed, e.robots, e.distribution, e.trials, c.world.duration_s,
      physics_name(e.physics), best.fitness, e.trials, per_trial, 100.0 * per_trial / seeds,
      best.how, evaluations);
}

TuningOutput::TuningOutput(std::filesystem::path dir, const TuningConfig& config,
                           std::string command)
    : dir_(std::move(dir)),
      config_(&config),
      command_(std::move(command)),
      progress_(
          fmt::format("evolve cpfa ({})", config.kind == "ga" ? "ga" : config.nlopt.algorithm),
          config.evaluation_budget()) {
  std::error_code ec;
  std::filesystem::create_directories(dir_, ec);
  if (ec) fail("--out {}: cannot create the folder: {}", dir_.string(), ec.message());
  if (std::filesystem::exists(dir_ / "generations.csv")) {
    fail("--out {}: already holds a tuning run (generations.csv); choose another folder",
         dir_.string());
  }
  // The text as given, headed by the command, whose --seed may override tuner.seed.
  write_file_atomically(dir_ / "config.toml", fmt::format("# run as: {} (seed {})\n{}", command_,
                                                          config.seed, config.text));
  // Wall time goes to its own file: everything else is byte-identical for any backend.
  append_line_durably(dir_ / "generations.csv", "generation,best,mean,std,evaluations");
  append_line_durably(dir_ / "timing.csv", "generation,wall_seconds");
}

void TuningOutput::on_row(const TuningRow& r, const TunedSet& best) {
  append_line_durably(dir_ / "generations.csv",
                      fmt::format("{},{},{:.4f},{:.4f},{}", r.generation, r.best, r.mean,
                                  r.stddev, r.evaluations));
  append_line_durably(dir_ / "timing.csv", fmt::format("{},{:.3f}", r.generation, r.wall_seconds));
  write_file_atomically(
      dir_ / "best.toml",
      format_cpfa_params(from_genes(best.genes), describe_tuned_set(*config_, best, r.evaluations, command_)));
  progress_.update(r.evaluations, fmt::format("generation {}  best {}  mean {:.1f}", r.generation,
                                              r.best, r.mean));
}

void TuningOutput::finish(const TuningResult& result) {
  progress_.finish(fmt::format("{}; best {}", result.stop_reason, result.best.fitness));
}

}  // namespace forage
