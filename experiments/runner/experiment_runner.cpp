#include "experiments/runner/experiment_runner.hpp"
#include "experiments/runner/trial_statistics.hpp"

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>
#include <sstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "algorithms/registry.hpp"
#include "algorithms/training/trials_job.hpp"
#include "arena/io/rules_json.hpp"
#include "arena/io/world_config.hpp"
#include "arena/trial.hpp"
#include "common/atomic_file.hpp"
#include "common/error.hpp"
#include "common/interrupt.hpp"
#include "common/json_fields.hpp"
#include "common/limits.hpp"
#include "common/progress.hpp"
#include "common/rng.hpp"
#include "common/stats.hpp"
#include "experiments/runner/experiment_inputs.hpp"

#ifndef FORAGE_SOURCE_DIR
#define FORAGE_SOURCE_DIR "."
#endif

namespace forage {
namespace fs = std::filesystem;
using nlohmann::ordered_json;

namespace {

// A trained (or untrained) instance of a controller: what evaluations run.
struct Variant {
  std::string id;  // unique in the experiment: e.g. neatfa-semi-clustered-6
  std::string controller;
  std::string algorithm;
  std::string trained_on = "-";  // distributions joined with '+', "-" if untrained
  int trained_robots = 0;        // 0 if untrained
  std::vector<std::string> train_distributions;
  std::string train;  // evolve, none, file
  std::string environments;
  fs::path dir;      // evolved: the training folder
  std::string file;  // train = file
  std::map<std::string, std::string> settings;
  toml::table trainer_settings;
};

uint64_t name_hash(const std::string& s) {
  uint64_t h = 0xcbf29ce484222325ULL;  // FNV-1a: stable across machines and runs
  for (unsigned char c : s) h = (h ^ c) * 0x100000001b3ULL;
  return h;
}

std::string join(const std::vector<std::string>& v, const char* sep) {
  return fmt::format("{}", fmt::join(v, sep));
}

std::vector<Variant> variants_of(const ControllerSpec& c, const fs::path& controllers_dir) {
  std::vector<Variant> out;
  Variant base;
  base.controller = c.name;
  base.algorithm = c.algorithm;
  base.train = c.train;
  base.environments = c.environments;
  base.settings = c.settings;
  base.trainer_settings = c.trainer_settings;
  if (c.train != "evolve") {
    base.id = c.name;
    base.file = c.file;
    if (c.train == "file") base.trained_on = "committed";
    out.push_back(base);
    return out;
  }
  std::vector<std::vector<std::string>> sets;
  if (c.per_distribution) {
    for (const auto& d : c.distributions) sets.push_back({d});
  } else {
    sets.push_back(c.distributions);
  }
  for (const auto& set : sets) {
    for (int n : c.robots) {
      Variant v = base;
      v.train_distributions = set;
      v.trained_on = join(set, "+");
      v.trained_robots = n;
      v.id = fmt::format("{}-{}-{}", c.name, v.trained_on, n);
      v.dir = controllers_dir / v.id;
      out.push_back(v);
    }
  }
  return out;
}

uint64_t training_seed(const ExperimentSpec& spec, const Variant& v) {
  return derive_seed(spec.seed, {kTagEvolution, name_hash(v.id)});
}

// Trains one variant with its algorithm's trainer, continuing the folder's checkpoint if it has
// one (a folder without one holds at most a run that had not finished a step: it starts again).
ExperimentOutcome train_variant(const ExperimentSpec& spec, const Budget& b, const Variant& v,
                                EvaluationBackend& backend) {
  const TrainingPlan plan{v.id,
                          training_seed(spec, v),
                          v.trained_robots,
                          v.train_distributions,
                          v.environments,
                          b.training.at(v.algorithm),
                          world_table(spec, b),
                          fmt::format("forage experiment {} (variant {})", spec.source, v.id),
                          v.trainer_settings};
  const bool resume = fs::exists(v.dir / "checkpoint.json");
  if (!resume) fs::remove_all(v.dir);
  return find_trainer(v.algorithm)->train(plan, v.dir, backend, resume) == TrainOutcome::finished
             ? ExperimentOutcome::finished
             : ExperimentOutcome::interrupted;
}

// The file a trained variant is evaluated from (its genome or parameter set), by absolute path,
// so that any process (an MPI rank started elsewhere) finds it.
fs::path artifact_path(const Variant& v) {
  if (v.train == "evolve") return fs::absolute(v.dir / find_trainer(v.algorithm)->artifact());
  return fs::absolute(fs::path(v.file).is_absolute() ? fs::path(v.file)
                                                     : fs::path(FORAGE_SOURCE_DIR) / v.file);
}

// The algorithm settings a variant is evaluated with.
std::map<std::string, std::string> settings_of(const Variant& v, const EvaluationSpec& e) {
  std::map<std::string, std::string> s = v.settings;
  for (const auto& [k, val] : e.settings) s[k] = val;
  if (v.train == "none") return s;
  s[find_trainer(v.algorithm)->artifact_setting()] = artifact_path(v).string();
  return s;
}

ordered_json variant_json(const Variant& v, const fs::path& out) {
  return {{"id", v.id},
          {"controller", v.controller},
          {"algorithm", v.algorithm},
          {"trained_on", v.trained_on},
          {"trained_robots", v.trained_robots},
          {"train", v.train},
          {"dir", v.dir.empty() ? "" : fs::relative(v.dir, out).string()},
          {"file", v.file},
          {"settings", v.settings}};
}

// Variants trained by another experiment, from its manifest.
std::vector<Variant> variants_from(const fs::path& other_out) {
  const fs::path manifest = other_out / "manifest.json";
  if (!fs::exists(manifest)) {
    fail("{}: not found: run that experiment first (into {})", manifest.string(),
         other_out.string());
  }
  const std::string where = manifest.string();
  const auto j = parse_json(read_file(manifest), where);
  if (!j.is_object() || !j.value("finished", false)) {
    fail("{}: not a finished experiment's manifest", where);
  }
  const auto& variants = json_field::array(j, "variants", where);
  std::vector<Variant> out;
  for (std::size_t i = 0; i < variants.size(); ++i) {
    const auto& x = variants[i];
    const std::string at = fmt::format("{}: variants[{}]", where, i);
    Variant v;
    v.id = json_field::string(x, "id", at);
    v.controller = json_field::string(x, "controller", at);
    v.algorithm = json_field::string(x, "algorithm", at);
    const auto known = algorithm_names();
    if (std::find(known.begin(), known.end(), v.algorithm) == known.end()) {
      fail("{}.algorithm: unknown algorithm '{}'", at, v.algorithm);
    }
    v.trained_on = json_field::string(x, "trained_on", at);
    v.trained_robots =
        static_cast<int>(json_field::integer(x, "trained_robots", at, 0, kMaxRobots));
    v.train = json_field::string(x, "train", at);
    v.file = json_field::string(x, "file", at);
    const std::string dir = json_field::string(x, "dir", at);
    if (!dir.empty()) v.dir = other_out / dir;
    const auto& settings = json_field::member(x, "settings", at);
    if (!settings.is_object()) fail("{}.settings: must be an object", at);
    for (const auto& [key, value] : settings.items()) {
      v.settings[key] = json_field::string(settings, key.c_str(), at + ".settings");
    }
    out.push_back(v);
  }
  return out;
}

constexpr const char* kTrialHeader =
    "experiment,label,algorithm,controller,trained_on,trained_robots,evaluated_on,robots,trial,"
    "trial_seed,seeds_collected,percent,fitness,fitness_percent\n";

struct Group {
  std::string label;
  Variant variant;
  const EvaluationSpec* evaluation;
  std::string distribution;
  int robots;
  fs::path file;
};

std::vector<std::string> trial_payloads(const ExperimentSpec& spec, const Budget& b,
                                        const Group& g) {
  TrialsRequest request{g.variant.algorithm,
                        settings_of(g.variant, *g.evaluation),
                        g.robots,
                        PhysicsKind::kinematic,
                        {},
                        g.evaluation->world};
  std::vector<std::string> payloads;
  for (int k = 0; k < b.eval_trials; ++k) {
    // The same environments for every controller evaluated at this size and distribution; one
    // trial a payload, so that the threads (and ranks) share a group's trials.
    const uint64_t seed =
        derive_seed(spec.seed, {kTagEnvironment, name_hash(g.distribution),
                                static_cast<uint64_t>(g.robots), static_cast<uint64_t>(k)});
    request.trials = {{seed, g.distribution}};
    payloads.push_back(encode_trials_request(request));
  }
  return payloads;
}

std::string group_csv(const ExperimentSpec& spec, const Group& g,
                      std::span<const std::string> results_text) {
  std::string csv;
  for (std::size_t k = 0; k < results_text.size(); ++k) {
    const TrialResult r = decode_trials_results(results_text[k]).at(0);
    csv += fmt::format("{},{},{},{},{},{},{},{},{},{},{},{:.6f},{},{:.6f}\n", spec.name, g.label,
                       g.variant.algorithm, g.variant.id, g.variant.trained_on,
                       g.variant.trained_robots, g.distribution, g.robots, k, r.seed, r.deliveries,
                       r.percent_collected, r.fitness, r.fitness_percent);
  }
  return csv;
}

// An evaluation file a resumed run reuses: `rows` rows of 14 fields, the last three finite
// numbers (summary_csv reads them), so that a damaged file is an error naming its line rather
// than an exception deep in the summary.
void check_evaluation_file(const fs::path& path, int rows) {
  std::istringstream in(read_file(path));
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    const std::vector<std::string> f = split_csv_row(line);
    bool ok = f.size() == 14;
    for (std::size_t k = 11; ok && k < 14; ++k) ok = finite_number(f[k]).has_value();
    if (!ok) {
      fail("{}: line {}: not an evaluation row (delete the file to recompute it)", path.string(),
           n);
    }
  }
  if (n != rows) {
    fail("{}: {} rows, expected {} (delete the file to recompute it)", path.string(), n, rows);
  }
}

std::string git_commit() {
  const std::string cmd =
      std::string("git -C '") + FORAGE_SOURCE_DIR + "' rev-parse HEAD 2>/dev/null";
  FILE* p = ::popen(cmd.c_str(), "r");
  if (!p) return "unknown";
  char buf[128] = {0};
  std::string s = std::fgets(buf, sizeof buf, p) ? std::string(buf) : "unknown";
  ::pclose(p);
  while (!s.empty() && (s.back() == '\n' || s.back() == '\r')) s.pop_back();
  return s.empty() ? "unknown" : s;
}

// Makes --out ready to run in; returns false when it holds this very run, finished, and
// --resume asked to continue it: there is nothing to do (a requeued cluster job relies on that).
bool prepare_folder(const ExperimentSpec& spec, const ExperimentOptions& o) {
  const fs::path manifest = o.out / "manifest.json";
  std::error_code ec;
  const bool exists = fs::exists(o.out, ec) && !fs::is_empty(o.out, ec);
  if (exists && fs::exists(manifest) && !o.force) {
    const auto j = nlohmann::json::parse(read_file(manifest), nullptr, false);
    const bool finished = j.is_object() && j.contains("finished") && j["finished"] == true;
    if (!o.resume && finished) {
      fail("{}: holds a finished experiment; pass --force to run it again", o.out.string());
    } else if (!o.resume) {
      fail("{}: holds an unfinished run; pass --resume to continue it (or --force to restart)",
           o.out.string());
    }
    check_same_inputs(spec, o.scale, j, manifest.string());
    if (finished) return false;
  } else if (exists && !o.force) {
    fail("{}: is not empty and holds no experiment; choose another --out", o.out.string());
  } else if (exists) {
    fs::remove_all(o.out);
  }
  fs::create_directories(o.out / "evaluations", ec);
  if (ec) fail("{}: cannot create: {}", o.out.string(), ec.message());
  return true;
}

}  // namespace

std::optional<double> finite_number(std::string_view field) {
  double v = 0;
  const auto [end, ec] = std::from_chars(field.data(), field.data() + field.size(), v);
  if (ec != std::errc() || end != field.data() + field.size() || !std::isfinite(v)) return {};
  return v;
}

std::vector<std::string> split_csv_row(const std::string& line) {
  std::vector<std::string> fields;
  std::stringstream ss(line);
  for (std::string cell; std::getline(ss, cell, ',');) fields.push_back(cell);
  return fields;
}

void register_job_kinds() {
  register_algorithm_jobs();
}

namespace {

// What a run works from, known before anything is written: every variant, and the evaluation
// groups on environments shared by every controller.
struct ExperimentPlan {
  Budget budget;
  WorldConfig world;  // with the scale's trial length
  std::vector<Variant> variants;
  std::vector<Group> groups;
  std::map<std::string, std::string> imported;  // imported_fingerprints(groups)
};

// How the manifest names an imported controller: "experiment1/neatfa-semi-clustered-8".
std::string import_key(const Group& g) {
  return g.evaluation->from_experiment + "/" + g.variant.id;
}

// Another experiment's controllers this run evaluates, "experiment/variant" -> a fingerprint of
// the file each was evaluated from: the run is stale for a controller whose file has changed
// since (that experiment run again).
std::map<std::string, std::string> imported_fingerprints(const std::vector<Group>& groups) {
  std::map<std::string, std::string> out;
  for (const Group& g : groups) {
    if (g.evaluation->from_experiment.empty() || g.variant.train == "none") continue;
    const std::string key = import_key(g);
    if (!out.contains(key)) {
      out[key] = fmt::format("{:016x}", name_hash(read_file(artifact_path(g.variant))));
    }
  }
  return out;
}

// Stage 1. Everything read from elsewhere is read here, before anything is written, so that a
// bad file leaves the output folder as it was: other experiments' manifests, then every
// controller that needs no training here (its genome or parameter file, its settings). A clash
// of two groups is reported here too.
ExperimentPlan plan_experiment(const ExperimentSpec& spec, const ExperimentOptions& o) {
  ExperimentPlan plan;
  plan.budget = budget_of(spec, o.scale);
  plan.world = spec.world;
  plan.world.duration_s = plan.budget.duration_s;
  for (const auto& c : spec.controllers) {
    for (auto& v : variants_of(c, o.out / "controllers")) plan.variants.push_back(v);
  }
  std::map<std::string, std::vector<Variant>> imported;
  for (const auto& e : spec.evaluations) {
    if (!e.from_experiment.empty() && !imported.contains(e.from_experiment)) {
      imported[e.from_experiment] = variants_from(o.out.parent_path() / e.from_experiment);
    }
  }
  std::set<std::string> group_files;
  for (const auto& e : spec.evaluations) {
    const bool trained_here = e.from_experiment.empty();
    const std::vector<Variant>& pool =
        trained_here ? plan.variants : imported.at(e.from_experiment);
    for (const auto& name : e.controllers) {
      bool found = false;
      for (const auto& v : pool) {
        if (v.controller != name) continue;
        found = true;
        if (!trained_here || v.train != "evolve") {
          make_algorithm_from_map(v.algorithm, settings_of(v, e), e.conditions);
        }
        const std::vector<int> sizes = e.at_training_size && v.trained_robots > 0
                                           ? std::vector<int>{v.trained_robots}
                                           : e.robots;
        for (const auto& d : e.distributions) {
          for (int n : sizes) {
            const std::string file = fmt::format("{}__{}__{}__{}.csv", e.label, v.id, d, n);
            // Two such groups would share one file and one summary row, silently mixing two
            // controllers (another experiment's and this one's of the same name).
            if (!group_files.insert(file).second) {
              fail(
                  "{}: evaluation '{}' evaluates controller {} on {} at {} robots a second time "
                  "(another experiment's controller of the same name?): give it its own label",
                  spec.source, e.label, v.id, d, n);
            }
            plan.groups.push_back({e.label, v, &e, d, n, o.out / "evaluations" / file});
          }
        }
      }
      if (!found)
        fail("{}: evaluation '{}': no controller '{}' in {}", spec.source, e.label, name,
             e.from_experiment.empty() ? spec.name : e.from_experiment);
    }
  }
  plan.imported = imported_fingerprints(plan.groups);
  return plan;
}

// A resumed run whose imported controllers changed since it evaluated them (experiment 1 run
// again under experiment 2) drops those groups' files, so that they are evaluated again; a run
// that recorded no fingerprints (made before they were) counts as changed. True if any did.
bool drop_stale_imports(const ExperimentPlan& plan, const fs::path& out) {
  const fs::path manifest = out / "manifest.json";
  if (plan.imported.empty() || !fs::exists(manifest)) return false;
  const auto j = nlohmann::json::parse(read_file(manifest), nullptr, false);
  const auto recorded = j.is_object() && j.contains("imported") && j["imported"].is_object()
                            ? j["imported"]
                            : nlohmann::json::object();
  bool any = false;
  for (const auto& [key, fingerprint] : plan.imported) {
    if (recorded.contains(key) && recorded[key] == fingerprint) continue;
    std::fprintf(stderr, "forage: %s %s: evaluating it again\n", key.c_str(),
                 recorded.contains(key) ? "has changed since this run evaluated it"
                                        : "is not fingerprinted in this run's manifest");
    for (const Group& g : plan.groups) {
      if (import_key(g) == key) fs::remove(g.file);
    }
    any = true;
  }
  return any;
}

// Stage 2 (after prepare_folder): the manifest of a run begun, finished = false.
ordered_json start_manifest(const ExperimentSpec& spec, const ExperimentOptions& o,
                            const ExperimentPlan& plan, const EvaluationBackend& backend) {
  ordered_json manifest{{"experiment", spec.name},
                        {"description", spec.description},
                        {"source", spec.source},
                        {"scale", o.scale},
                        {"seed", spec.seed},
                        {"budget", budget_json(plan.budget)},
                        {"world_rules", world_rules_json(spec.world)},
                        {"git_commit", git_commit()},
                        {"backend", backend.describe()},
                        {"finished", false},
                        {"text", spec.text}};
  // The rules of each evaluation that changes the world for its trials (an error model's
  // level, say), by label.
  ordered_json evaluation_rules = ordered_json::object();
  for (const auto& e : spec.evaluations) {
    if (!e.world.empty()) evaluation_rules[e.label] = world_rules_json(e.conditions);
  }
  if (!evaluation_rules.empty()) manifest["evaluation_world_rules"] = evaluation_rules;
  ordered_json variants_json = ordered_json::array();
  for (const auto& v : plan.variants) variants_json.push_back(variant_json(v, o.out));
  manifest["variants"] = variants_json;
  if (!plan.imported.empty()) manifest["imported"] = plan.imported;
  write_file_atomically(o.out / "manifest.json", manifest.dump(2) + "\n");
  return manifest;
}

// Stage 3: every variant that is trained here, by its algorithm's trainer.
ExperimentOutcome train_variants(const ExperimentSpec& spec, const ExperimentPlan& plan,
                                 EvaluationBackend& backend) {
  for (const auto& v : plan.variants) {
    if (v.train != "evolve") continue;
    std::fprintf(stderr, "forage: training %s\n", v.id.c_str());
    if (train_variant(spec, plan.budget, v, backend) == ExperimentOutcome::interrupted ||
        stop_requested()) {
      return ExperimentOutcome::interrupted;
    }
  }
  return ExperimentOutcome::finished;
}

// Stage 4: the evaluations, in waves of several groups, so that every thread (and rank) has
// trials to run; each group's file is written as soon as its wave is done, and a resumed run
// skips it.
ExperimentOutcome evaluate_in_waves(const ExperimentSpec& spec, const ExperimentPlan& plan,
                                    EvaluationBackend& backend) {
  const Budget& b = plan.budget;
  const Job job = trials_job(spec.text, b.duration_s);
  const std::size_t wave_trials = 4 * static_cast<std::size_t>(std::max(backend.threads(), 1));
  const std::vector<Group>& groups = plan.groups;
  const auto finished_before = std::count_if(groups.begin(), groups.end(),
                                             [](const Group& g) { return fs::exists(g.file); });
  Progress progress(fmt::format("{} evaluations", spec.name), static_cast<long>(groups.size()));
  progress.resume_at(static_cast<long>(finished_before));
  for (std::size_t i = 0; i < groups.size();) {
    std::vector<const Group*> wave;
    std::vector<std::string> payloads;
    for (; i < groups.size() && payloads.size() < wave_trials; ++i) {
      if (fs::exists(groups[i].file)) {
        check_evaluation_file(groups[i].file, b.eval_trials);
        continue;
      }
      wave.push_back(&groups[i]);
      for (auto& p : trial_payloads(spec, b, groups[i])) payloads.push_back(std::move(p));
    }
    const std::vector<std::string> results = backend.run(job, payloads);
    for (std::size_t w = 0; w < wave.size(); ++w) {
      const auto slice = std::span(results).subspan(w * b.eval_trials, b.eval_trials);
      write_file_atomically(wave[w]->file, group_csv(spec, *wave[w], slice));
    }
    progress.update(static_cast<long>(i), wave.empty() ? "" : wave.back()->variant.id);
    if (stop_requested() && i < groups.size()) return ExperimentOutcome::interrupted;
  }
  progress.finish();
  return ExperimentOutcome::finished;
}

// Stage 5: the tidy results, and the manifest marked finished.
void write_results(const ExperimentOptions& o, const ExperimentPlan& plan, ordered_json manifest,
                   std::chrono::steady_clock::time_point start) {
  std::string trials = kTrialHeader;
  for (const Group& g : plan.groups) trials += read_file(g.file);
  write_file_atomically(o.out / "trials.csv", trials);
  const std::vector<TrialGroup> groups = read_trial_groups(trials);
  write_file_atomically(o.out / "summary.csv", summary_csv(groups));
  write_file_atomically(o.out / "statistics.csv", statistics_csv(groups));
  manifest["finished"] = true;
  manifest["wall_seconds"] =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  write_file_atomically(o.out / "manifest.json", manifest.dump(2) + "\n");
}

ExperimentOutcome report_interrupted(const ExperimentSpec& spec, const ExperimentOptions& o) {
  std::fprintf(stderr,
               "\nforage: interrupted; finished stages are kept. Resume with:\n"
               "  forage experiment %s --scale %s --out %s --resume\n",
               spec.source.c_str(), o.scale.c_str(), o.out.string().c_str());
  return ExperimentOutcome::interrupted;
}

}  // namespace

ExperimentOutcome run_experiment(const ExperimentSpec& spec, const ExperimentOptions& o,
                                 EvaluationBackend& backend) {
  register_job_kinds();
  const ExperimentPlan plan = plan_experiment(spec, o);
  const bool unfinished = prepare_folder(spec, o);
  const bool stale = o.resume && !o.force && drop_stale_imports(plan, o.out);
  if (!unfinished && !stale) return ExperimentOutcome::complete;
  const auto start = std::chrono::steady_clock::now();
  const ordered_json manifest = start_manifest(spec, o, plan, backend);
  if (train_variants(spec, plan, backend) == ExperimentOutcome::interrupted ||
      evaluate_in_waves(spec, plan, backend) == ExperimentOutcome::interrupted) {
    return report_interrupted(spec, o);
  }
  write_results(o, plan, manifest, start);
  return ExperimentOutcome::finished;
}

}  // namespace forage
