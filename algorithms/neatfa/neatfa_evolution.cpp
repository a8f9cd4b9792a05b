#include "algorithms/neatfa/neatfa_evolution.hpp"

#include <algorithm>
#include <limits>
#include <numeric>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "algorithms/neatfa/neat/checkpoint.hpp"
#include "algorithms/neatfa/neat/evolution.hpp"
#include "algorithms/neatfa/neat/genome_io.hpp"
#include "algorithms/training/timing_csv.hpp"
#include "algorithms/training/trials_job.hpp"
#include "arena/io/world_config.hpp"
#include "common/atomic_file.hpp"
#include "common/error.hpp"
#include "common/interrupt.hpp"
#include "common/json_fields.hpp"
#include "common/limits.hpp"
#include "common/progress.hpp"
#include "common/rng.hpp"
#include "common/toml_reader.hpp"

namespace forage {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

constexpr uint64_t kFinalEvaluation = 0xF1A1;  // tag of the champion's fresh environments

constexpr uint64_t kHeldOut = 0x4E1D;  // tag of the held-out environments

// Each genome's results on its trials, one payload per genome (its settings: the genome as
// JSON; all its trials one lockstep batch), on any backend.
std::vector<std::vector<TrialResult>> run_genomes(EvaluationBackend& backend, const Job& job,
                                                  const NeatfaEvolutionConfig& c,
                                                  std::span<const neat::Genome* const> genomes,
                                                  std::span<const std::vector<TrialSpec>> trials) {
  std::vector<std::string> payloads;
  payloads.reserve(genomes.size());
  for (std::size_t i = 0; i < genomes.size(); ++i) {
    // The id plays no part in a genome's trials: sent as 0, so that a clone's payload is its
    // original's, which the backend answers once.
    json genome = neat::genome_to_json(*genomes[i]);
    genome["id"] = 0;
    TrialsRequest request{"neatfa",
                          {{"genome_json", genome.dump()},
                           {"lay_pheromones", c.controller.lay_pheromones ? "true" : "false"}},
                          c.robots,
                          c.physics,
                          {},
                          {}};
    for (const TrialSpec& t : trials[i]) request.trials.push_back({t.seed, t.distribution->name});
    payloads.push_back(encode_trials_request(request));
  }
  std::vector<std::vector<TrialResult>> out;
  for (const std::string& r : backend.run(job, payloads)) out.push_back(decode_trials_results(r));
  return out;
}

double mean_fitness(const std::vector<TrialResult>& r) {
  return total_fitness(r) / static_cast<double>(r.size());
}

// NEAT's Evaluator over an EvaluationBackend; fitness is computed here from the results, so
// every backend gives the same numbers.
class BackendEvaluator final : public neat::Evaluator {
 public:
  BackendEvaluator(EvaluationBackend& backend, const NeatfaEvolutionConfig& c)
      : backend_(backend), c_(c), job_(trials_job(c.text)) {}

  // The generation the next evaluate() scores (common environments depend on it).
  void set_generation(int generation) { generation_ = generation; }

  void evaluate(std::span<const neat::Genome> genomes, std::span<const uint64_t> seeds,
                std::span<double> fitness) override {
    std::vector<const neat::Genome*> which;
    std::vector<std::vector<TrialSpec>> trials;
    for (std::size_t i = 0; i < genomes.size(); ++i) {
      which.push_back(&genomes[i]);
      trials.push_back(neatfa_fitness_trials(c_, seeds[i], generation_));
    }
    const auto results = run_genomes(backend_, job_, c_, which, trials);
    for (std::size_t i = 0; i < genomes.size(); ++i) {
      fitness[i] = c_.environments == NeatfaEvolutionConfig::Environments::fixed
                       ? total_fitness(results[i])
                       : mean_fitness(results[i]);
    }
  }

  // The mean fitness of each genome on the held-out environments.
  std::vector<double> held_out(std::span<const neat::Genome* const> genomes) {
    const std::vector<std::vector<TrialSpec>> trials(genomes.size(), neatfa_held_out_trials(c_));
    std::vector<double> scores;
    for (const auto& r : run_genomes(backend_, job_, c_, genomes, trials)) {
      scores.push_back(mean_fitness(r));
    }
    return scores;
  }

 private:
  EvaluationBackend& backend_;
  const NeatfaEvolutionConfig& c_;
  Job job_;
  int generation_ = 0;
};

struct HistoryRow {
  int generation;
  double best, mean;
  int species;
  double nodes, connections;
  int64_t evaluations;
  // Held-out selection only: the best held-out score of this generation's candidates, and
  // the run's champion's held-out score after this generation.
  double held_out_best = 0, champion_held_out = 0;
};

std::string generations_csv(const std::vector<HistoryRow>& rows, bool held_out) {
  std::string s = "generation,best,mean,species,mean_nodes,mean_connections,evaluations";
  s += held_out ? ",held_out_best,champion_held_out\n" : "\n";
  for (const auto& r : rows) {
    s += fmt::format("{},{:.17g},{:.17g},{},{:.17g},{:.17g},{}", r.generation, r.best, r.mean,
                     r.species, r.nodes, r.connections, r.evaluations);
    s += held_out ? fmt::format(",{:.17g},{:.17g}\n", r.held_out_best, r.champion_held_out) : "\n";
  }
  return s;
}

json row_to_json(const HistoryRow& r, bool held_out) {
  json j = {r.generation, r.best, r.mean, r.species, r.nodes, r.connections, r.evaluations};
  if (held_out) {
    j.push_back(r.held_out_best);
    j.push_back(r.champion_held_out);
  }
  return j;
}

HistoryRow row_from_json(const json& j, bool held_out, const std::string& where) {
  const std::size_t n = held_out ? 9 : 7;
  if (!j.is_array() || j.size() != n) {
    fail("{}: history row must be an array of {} numbers", where, n);
  }
  for (const auto& v : j) {
    if (!v.is_number()) fail("{}: history row must be an array of {} numbers", where, n);
  }
  constexpr int64_t kMaxInt = std::numeric_limits<int>::max();
  HistoryRow r{static_cast<int>(json_field::element(j, 0, where, 0, kMaxInt)),
               j[1].get<double>(),
               j[2].get<double>(),
               static_cast<int>(json_field::element(j, 3, where, 0, kMaxInt)),
               j[4].get<double>(),
               j[5].get<double>(),
               json_field::element(j, 6, where, 0, std::numeric_limits<int64_t>::max())};
  if (held_out) {
    r.held_out_best = j[7].get<double>();
    r.champion_held_out = j[8].get<double>();
  }
  return r;
}

// The run's state beyond NEAT's own: what the output folder is rebuilt from.
struct RunState {
  std::vector<HistoryRow> history;
  std::vector<double> wall_seconds;  // per generation, cumulative
  neat::Genome champion;
  double champion_fitness = -1;  // its training fitness
  int champion_generation = -1;
  double champion_held_out = -1;  // held-out selection: its held-out score
};

// Held-out selection: the generation's best `champion_candidates` genomes by training fitness
// (ties: the first) scored on the held-out environments; the best of them replaces the
// champion if it beats the champion's held-out score.
void choose_held_out_champion(const NeatfaEvolutionConfig& c, const neat::Evolution& evo,
                              BackendEvaluator& evaluator, RunState& run, HistoryRow& row) {
  const auto fitness = evo.fitness();
  std::vector<std::size_t> order(fitness.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return fitness[a] > fitness[b]; });
  order.resize(std::min<std::size_t>(order.size(), c.champion_candidates));
  std::vector<const neat::Genome*> candidates;
  for (const std::size_t i : order) candidates.push_back(&evo.genomes()[i]);
  const std::vector<double> scores = evaluator.held_out(candidates);
  const std::size_t best = std::max_element(scores.begin(), scores.end()) - scores.begin();
  row.held_out_best = scores[best];
  if (scores[best] > run.champion_held_out) {
    run.champion = *candidates[best];
    run.champion_fitness = fitness[order[best]];
    run.champion_generation = evo.generation();
    run.champion_held_out = scores[best];
  }
  row.champion_held_out = run.champion_held_out;
}

void write_outputs(const fs::path& out, const NeatfaEvolutionConfig& c, const neat::Evolution& evo,
                   const RunState& r) {
  neat::save_genome(r.champion, out / "champion.json");
  write_file_atomically(out / "champion.dot", neat::genome_to_dot(r.champion));
  const bool held_out = c.champion_candidates > 0;
  write_file_atomically(out / "generations.csv", generations_csv(r.history, held_out));
  std::string timing = std::string(kTimingCsvHeader) + "\n";
  for (std::size_t g = 0; g < r.wall_seconds.size(); ++g) {
    timing += timing_csv_line(g, r.wall_seconds[g]) + "\n";
  }
  write_file_atomically(out / "timing.csv", timing);
  json history = json::array();
  for (const auto& row : r.history) history.push_back(row_to_json(row, held_out));
  json ck{{"format", "forage-neatfa-checkpoint"},
          {"version", 1},
          {"config_text", c.text},
          {"neat", evo.checkpoint()},
          {"history", history},
          {"champion", neat::genome_to_json(r.champion)},
          {"champion_fitness", r.champion_fitness},
          {"champion_generation", r.champion_generation}};
  if (held_out) ck["champion_held_out"] = r.champion_held_out;
  // Last: a checkpoint never refers to outputs that were not written.
  write_file_atomically(out / "checkpoint.json", ck.dump());
}

std::pair<neat::Evolution, RunState> load_run(const fs::path& out, const NeatfaEvolutionConfig& c) {
  const fs::path path = out / "checkpoint.json";
  const std::string where = path.string();
  const json ck = parse_json(read_file(path), where);
  if (!ck.is_object() || !ck.contains("format") || ck["format"] != "forage-neatfa-checkpoint") {
    fail("{}: not a forage NeatFA checkpoint (\"format\" must be \"forage-neatfa-checkpoint\")",
         where);
  }
  json_field::only_keys(ck,
                        {"format", "version", "config_text", "neat", "history", "champion",
                         "champion_fitness", "champion_generation", "champion_held_out"},
                        where);
  if (json_field::integer(ck, "version", where) != 1) fail("{}.version: unsupported", where);
  if (json_field::string(ck, "config_text", where) != c.text) {
    fail("{}: the run was started with a different configuration ({}/config.toml)", where,
         out.string());
  }
  RunState r;
  const auto& history = json_field::array(ck, "history", where);
  for (std::size_t i = 0; i < history.size(); ++i) {
    r.history.push_back(row_from_json(history[i], c.champion_candidates > 0,
                                      fmt::format("{}: history[{}]", where, i)));
  }
  r.champion =
      neat::genome_from_json(json_field::member(ck, "champion", where), where + ": champion");
  r.champion_fitness = json_field::number(ck, "champion_fitness", where);
  r.champion_generation = static_cast<int>(
      json_field::integer(ck, "champion_generation", where, -1, std::numeric_limits<int>::max()));
  // Older checkpoints (before held-out selection) have no held-out score.
  if (ck.contains("champion_held_out")) {
    r.champion_held_out = json_field::number(ck, "champion_held_out", where);
  }
  neat::Evolution evo(
      neat::checkpoint_from_json(json_field::member(ck, "neat", where), where + ": neat"));
  // The genomes must fit this run's networks: a hand-edited NEAT config would only fail later.
  if (evo.config().to_json() != c.neat.to_json()) {
    fail("{}.neat.config: differs from the [neat] table of {}", where, c.source);
  }
  if (static_cast<int>(r.history.size()) != evo.generation() + 1) {
    fail("{}: history does not match generation {}", where, evo.generation());
  }
  r.wall_seconds = read_timing_csv(out / "timing.csv", r.history.size());
  return {std::move(evo), std::move(r)};
}

void write_final_evaluation(const fs::path& out, const NeatfaEvolutionConfig& c,
                            const RunState& r) {
  const auto trials = neatfa_final_trials(c);
  auto algorithm = make_neatfa(r.champion, c.controller, c.world, "champion");
  const BatchSetup setup{&c.world, c.robots, c.physics, 0};
  const auto results = run_trials(*algorithm, setup, trials, 1, static_cast<int>(trials.size()));
  std::string csv =
      "trial,seed,distribution,robots,pickups,deliveries,fitness,percent_collected,fitness_"
      "percent\n";
  for (std::size_t k = 0; k < results.size(); ++k) {
    const auto& t = results[k];
    csv += fmt::format("{},{},{},{},{},{},{},{:.17g},{:.17g}\n", k, t.seed,
                       trials[k].distribution->name, t.robots, t.pickups, t.deliveries, t.fitness,
                       t.percent_collected, t.fitness_percent);
  }
  write_file_atomically(out / "champion-eval.csv", csv);
}

}  // namespace

NeatfaEvolutionConfig read_neatfa_evolution_config(const std::string& text,
                                                   const std::string& source) {
  NeatfaEvolutionConfig c;
  c.text = text;
  c.source = source;
  TomlReader root = TomlReader::from_string(text, source);
  TomlReader e = root.table("evolution");
  e.get("seed", c.seed);
  e.get("generations", c.generations, 1, kMaxGenerations);
  e.get("robots", c.robots, 1, kMaxRobots);
  e.get("trials", c.trials, 1, 10000);
  e.get("final_trials", c.final_trials, 0, 10000);
  std::string environments = "fresh";
  e.get_choice("environments", environments, {"fresh", "fixed", "common"});
  using Environments = NeatfaEvolutionConfig::Environments;
  c.environments = environments == "fixed"    ? Environments::fixed
                   : environments == "common" ? Environments::common
                                              : Environments::fresh;
  e.get("champion_candidates", c.champion_candidates, 0, 1000);
  e.get("held_out_trials", c.held_out_trials, 1, 10000);
  std::string physics = "kinematic";
  e.get_choice("physics", physics, {"kinematic", "box2d"});
  c.physics = parse_physics(physics);
  e.get("lay_pheromones", c.controller.lay_pheromones);
  e.get("distributions", c.distributions);
  if (c.distributions.empty()) e.error("distributions", "must name at least one distribution");
  // A genome's trials run as one lockstep batch: every robot of every trial is in memory.
  const int64_t lanes = int64_t{c.robots} * c.trials * static_cast<int64_t>(c.distributions.size());
  if (lanes > kMaxBatchRobots) {
    e.error("trials", fmt::format("robots x trials x distributions must be at most {}, got {}",
                                  kMaxBatchRobots, lanes));
  }
  e.finish();
  TomlReader w = root.table("world");
  read_world_config(w, c.world);
  check_distribution_names(e, "distributions", c.distributions, c.world);
  TomlReader n = root.table("neat");
  c.neat = neat::read_config(n);
  if (c.neat.inputs != kNeatInputCount || c.neat.outputs != 3) {
    fail("{}: neat: NeatFA networks have {} inputs and 3 outputs", source,
         static_cast<int>(kNeatInputCount));
  }
  root.finish();
  return c;
}

// The environments of `count` trials per distribution, each derive_seed(base, {tag, d, k}).
std::vector<TrialSpec> environments(const NeatfaEvolutionConfig& c, uint64_t base, uint64_t tag,
                                    int count) {
  std::vector<TrialSpec> trials;
  for (std::size_t d = 0; d < c.distributions.size(); ++d) {
    for (int k = 0; k < count; ++k) {
      trials.push_back({derive_seed(base, {tag, d, static_cast<uint64_t>(k)}),
                        &c.world.distribution(c.distributions[d])});
    }
  }
  return trials;
}

std::vector<TrialSpec> neatfa_fitness_trials(const NeatfaEvolutionConfig& c, uint64_t genome_seed,
                                             int generation) {
  using Environments = NeatfaEvolutionConfig::Environments;
  const uint64_t base =
      c.environments == Environments::fixed ? c.seed
      : c.environments == Environments::common
          ? derive_seed(c.seed, {kTagGeneration, static_cast<uint64_t>(generation)})
          : genome_seed;
  return environments(c, base, kTagEnvironment, c.trials);
}

std::vector<TrialSpec> neatfa_held_out_trials(const NeatfaEvolutionConfig& c) {
  return environments(c, c.seed, kHeldOut, c.held_out_trials);
}

std::vector<TrialSpec> neatfa_final_trials(const NeatfaEvolutionConfig& c) {
  return environments(c, c.seed, kFinalEvaluation, c.final_trials);
}

RunOutcome run_neatfa_evolution(const NeatfaEvolutionConfig& c, const fs::path& out,
                                EvaluationBackend& backend, bool resume) {
  const bool has_run = fs::exists(out / "checkpoint.json");
  if (has_run && !resume) {
    fail("{}: holds a run already (pass --resume to continue it, or choose another --out)",
         out.string());
  }
  if (!has_run && resume) fail("{}: no checkpoint.json to resume from", out.string());
  std::error_code ec;
  fs::create_directories(out, ec);
  if (ec) fail("{}: cannot create the folder: {}", out.string(), ec.message());

  auto [evo, run] =
      has_run ? load_run(out, c) : std::pair{neat::Evolution(c.neat, c.seed), RunState{}};
  if (!has_run) write_file_atomically(out / "config.toml", c.text);
  BackendEvaluator evaluator(backend, c);
  const double wall_before = run.wall_seconds.empty() ? 0.0 : run.wall_seconds.back();
  Progress progress(fmt::format("neatfa {} ({})", out.filename().string(), backend.describe()),
                    c.generations);
  progress.resume_at(static_cast<long>(run.history.size()));
  while (!(evo.evaluated() && evo.generation() >= c.generations - 1)) {
    if (evo.evaluated()) evo.reproduce();
    evaluator.set_generation(evo.generation());
    const neat::GenerationStats& st = evo.evaluate(evaluator);
    HistoryRow row{st.generation, st.best_fitness,     st.mean_fitness, st.species,
                   st.mean_nodes, st.mean_connections, st.evaluations};
    if (c.champion_candidates > 0) {
      choose_held_out_champion(c, evo, evaluator, run, row);
    } else if (st.best_fitness > run.champion_fitness) {
      run.champion = st.champion;
      run.champion_fitness = st.best_fitness;
      run.champion_generation = st.generation;
    }
    run.history.push_back(row);
    run.wall_seconds.push_back(wall_before + progress.elapsed_seconds());
    write_outputs(out, c, evo, run);
    progress.update(st.generation + 1, fmt::format("best {:.1f} mean {:.1f} species {}",
                                                   st.best_fitness, st.mean_fitness, st.species));
    if (stop_requested() && evo.generation() < c.generations - 1) return RunOutcome::interrupted;
  }
  progress.finish(fmt::format("champion {:.1f} (generation {})", run.champion_fitness,
                              run.champion_generation));
  if (c.final_trials > 0) write_final_evaluation(out, c, run);
  return RunOutcome::finished;
}

}  // namespace forage
