#include "algorithms/training/tuning/tuning_output.hpp"

#include <fmt/format.h>

#include "algorithms/training/timing_csv.hpp"
#include "algorithms/training/tuning/tuning_checkpoint.hpp"
#include "common/atomic_file.hpp"
#include "common/error.hpp"

namespace forage {
namespace fs = std::filesystem;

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

constexpr const char* kGenerationsHeader = "generation,best,mean,std,evaluations";

std::string generations_line(const TuningRow& r) {
  return fmt::format("{},{},{:.4f},{:.4f},{}", r.generation, r.best, r.mean, r.stddev,
                     r.evaluations);
}

std::string timing_line(const TuningRow& r) {
  return timing_csv_line(r.generation, r.wall_seconds);
}

// What determines a run's results, which a resumed run must match: the configuration and the
// seed (a --seed may override tuner.seed).
std::string run_identity(const TuningConfig& c) {
  return fmt::format("seed {}\n{}", c.seed, c.text);
}

}  // namespace

std::string describe_tuned_set(const ParameterSpace& space, const TuningConfig& c,
                               const TunedSet& best, long evaluations, const std::string& command) {
  const EvaluationSettings& e = c.evaluation;
  const int seeds = c.world.distribution(e.distribution).seed_count();
  const double per_trial = best.fitness / e.trials;
  return fmt::format(
      "{} parameter set tuned by forage evolve {}\n"
      "command: {}\n"
      "tuner: {}; seed {}\n"
      "evaluation: {} robots, {}, {} trials of {} s per evaluation, {} physics\n"
      "fitness: {} seeds delivered over the {} trials ({:.1f} per trial, {:.2f} % collected), {}\n"
      "after {} evaluations",
      space.title, space.algorithm, command, describe_budget(c), c.seed, e.robots, e.distribution,
      e.trials, c.world.duration_s, physics_name(e.physics), best.fitness, e.trials, per_trial,
      100.0 * per_trial / seeds, best.how, evaluations);
}

TuningOutput::TuningOutput(fs::path dir, const ParameterSpace& space, const TuningConfig& config,
                           std::string command, bool resume)
    : dir_(std::move(dir)),
      space_(&space),
      config_(&config),
      command_(std::move(command)),
      progress_(fmt::format("evolve {} ({})", space.algorithm,
                            config.kind == "ga" ? "ga" : config.nlopt.algorithm),
                config.evaluation_budget()) {
  if (resume) {
    if (!fs::exists(dir_ / "checkpoint.json")) {
      fail("--out {}: no checkpoint.json to resume from", dir_.string());
    }
    resumed_ = load_tuning_checkpoint(dir_ / "checkpoint.json", run_identity(config));
    const auto wall = read_timing_csv(dir_ / "timing.csv", resumed_->rows.size());
    for (std::size_t g = 0; g < wall.size(); ++g) resumed_->rows[g].wall_seconds = wall[g];
    std::string generations = std::string(kGenerationsHeader) + "\n";
    std::string timing = std::string(kTimingCsvHeader) + "\n";
    for (const TuningRow& r : resumed_->rows) {
      generations += generations_line(r) + "\n";
      timing += timing_line(r) + "\n";
    }
    write_file_atomically(dir_ / "generations.csv", generations);
    write_file_atomically(dir_ / "timing.csv", timing);
    write_best(*resumed_);
    progress_.resume_at(resumed_->evaluations);
    return;
  }
  std::error_code ec;
  fs::create_directories(dir_, ec);
  if (ec) fail("--out {}: cannot create the folder: {}", dir_.string(), ec.message());
  // A run is its checkpoint. Without one the folder holds a run stopped before its first
  // checkpoint (its first row may be written already: the checkpoint comes last), which starts
  // again and writes the same rows; a run with a checkpoint is never overwritten.
  const fs::path generations = dir_ / "generations.csv";
  if (fs::exists(dir_ / "checkpoint.json")) {
    fail(
        "--out {}: already holds a tuning run; pass --resume to continue it, or choose another "
        "folder",
        dir_.string());
  }
  fs::remove(generations);
  fs::remove(dir_ / "timing.csv");
  // The text as given, headed by the command, whose --seed may override tuner.seed.
  write_file_atomically(dir_ / "config.toml", fmt::format("# run as: {} (seed {})\n{}", command_,
                                                          config.seed, config.text));
  // Wall time goes to its own file: everything else is byte-identical for any backend.
  append_line_durably(dir_ / "generations.csv", kGenerationsHeader);
  append_line_durably(dir_ / "timing.csv", kTimingCsvHeader);
}

void TuningOutput::write_best(const TuningProgress& p) const {
  write_file_atomically(dir_ / "best.toml",
                        format_parameter_file(*space_, p.best.genes,
                                              describe_tuned_set(*space_, *config_, p.best,
                                                                 p.evaluations, command_)));
}

void TuningOutput::on_row(const TuningProgress& p) {
  const TuningRow& r = p.rows.back();
  append_line_durably(dir_ / "generations.csv", generations_line(r));
  append_line_durably(dir_ / "timing.csv", timing_line(r));
  write_best(p);
  // Last: a checkpoint never refers to outputs that were not written.
  save_tuning_checkpoint(dir_ / "checkpoint.json", run_identity(*config_), p);
  progress_.update(r.evaluations, fmt::format("generation {}  best {}  mean {:.1f}", r.generation,
                                              r.best, r.mean));
}

void TuningOutput::finish(const TuningResult& result) {
  progress_.finish(fmt::format("{}; best {}", result.stop_reason, result.progress.best.fitness));
}

}  // namespace forage
