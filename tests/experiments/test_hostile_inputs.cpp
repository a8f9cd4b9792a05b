// Hostile inputs: every kind of file forage reads, damaged in the ways a person, a disk or a
// truncated copy damages files. Each case runs the real binary and checks the promise of
// common/error.hpp: exit status 2, one line on stderr "forage: error: FILE: ..." naming the key
// or position, and the output folder exactly as it was before.
#include <gtest/gtest.h>
#include <zlib.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>

#include <nlohmann/json.hpp>

#include "tests/test_helpers.hpp"

namespace forage {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using testing::run_forage;

// A variant of a file and what its error message must contain (the key or the position).
struct Case {
  std::string name;
  std::string contents;
  std::string expect;
};

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::path(::testing::TempDir()) / "hostile" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string slurp(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void write(const fs::path& path, const std::string& contents) {
  std::ofstream(path, std::ios::binary) << contents;
}

std::string gzip(const std::string& text) {
  uLongf size = compressBound(text.size()) + 32;
  std::string out(size, '\0');
  z_stream z{};
  deflateInit2(&z, 6, Z_DEFLATED, 15 + 16, 8, Z_DEFAULT_STRATEGY);  // 16: gzip header
  z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(text.data()));
  z.avail_in = static_cast<uInt>(text.size());
  z.next_out = reinterpret_cast<Bytef*>(out.data());
  z.avail_out = static_cast<uInt>(out.size());
  deflate(&z, Z_FINISH);
  out.resize(z.total_out);
  deflateEnd(&z);
  return out;
}

// Every file under `dir`, by relative path, with its contents.
std::map<std::string, std::string> snapshot(const fs::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    files[fs::relative(e.path(), dir).string()] = e.is_regular_file() ? slurp(e.path()) : "<dir>";
  }
  return files;
}

const std::string kBinary(
    "\x7f"
    "ELF\x02\x01\x01\0\0\0\xff\xfe\x00\x80garbage\x1b[31m",
    24);

// Writes each case's contents to `file` and runs `forage ARGS` (which reads it), expecting a
// user error and an untouched `out` folder.
void expect_all_refused(const std::vector<Case>& cases, const fs::path& file, const fs::path& out,
                        const std::string& args) {
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    write(file, c.contents);
    const auto before = snapshot(out);
    const auto r = testing::expect_user_error(args, c.expect);
    EXPECT_NE(r.err.find(file.filename().string()), std::string::npos) << r.err;
    EXPECT_EQ(snapshot(out), before);
  }
}

// A folder holding earlier results that every refused command must leave alone.
fs::path results_folder(const fs::path& dir) {
  const fs::path out = dir / "out";
  fs::create_directories(out / "sub");
  write(out / "trace.jsonl", "earlier results\n");
  write(out / "sub" / "keep.csv", "a,b\n1,2\n");
  return out;
}

std::string replace_first(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

// A valid file with one TOML line replaced (or removed, for an empty replacement).
std::string replace_line(const std::string& text, const std::string& old_line,
                         const std::string& new_line) {
  const std::size_t at = text.find(old_line + "\n");
  EXPECT_NE(at, std::string::npos) << old_line;
  return text.substr(0, at) + new_line + (new_line.empty() ? "" : "\n") +
         text.substr(at + old_line.size() + 1);
}

// --- TOML files ---------------------------------------------------------------------------

const std::string kWorld = "[world]\nduration_s = 30\nrobot_radius_m = 0.085\n";

TEST(HostileInputs, WorldConfig) {
  const fs::path dir = scratch("world");
  const fs::path out = results_folder(dir), file = dir / "world.toml";
  write(file, kWorld);
  ASSERT_EQ(run_forage("run -n 2 --duration 1 --config " + file.string()).status, 0);
  const std::string big_cluster =
      "[world]\n[[world.distributions]]\nname = \"huge\"\ncluster_sides = [1000]\n"
      "cluster_counts = [1000000]\n";
  const std::vector<Case> cases = {
      {"wrong type", replace_line(kWorld, "duration_s = 30", "duration_s = \"long\""),
       "world.duration_s: must be a number"},
      {"unknown key", kWorld + "robot_radius = 0.1\n", "world.robot_radius: unknown key"},
      {"unknown table", kWorld + "[robots]\ncount = 3\n", "robots: unknown key"},
      {"out of range", replace_line(kWorld, "robot_radius_m = 0.085", "robot_radius_m = -3"),
       "world.robot_radius_m: must be in"},
      {"nan", replace_line(kWorld, "duration_s = 30", "duration_s = nan"),
       "world.duration_s: must be a finite number"},
      {"inf", replace_line(kWorld, "duration_s = 30", "duration_s = inf"),
       "world.duration_s: must be a finite number"},
      {"truncated", kWorld.substr(0, 20), "line 2"},
      {"binary", kBinary, "NUL byte"},
      {"syntax", "[world\nduration_s = 1\n", "line 1"},
      {"a table where a number goes", "[world]\nduration_s = { s = 1 }\n", "world.duration_s"},
      {"absurd arena", "[world]\narena_half_m = 5000\nseed_bound_m = 4.9\n", "world.arena_half_m"},
      {"absurd duration", "[world]\nduration_s = 1e9\n", "world.duration_s: must be in"},
      {"absurd seed count", big_cluster, "world.distributions[0].cluster_counts"},
      {"seed count overflowing an int",
       "[world]\n[[world.distributions]]\nname = \"x\"\ncluster_sides = [1000, 1000, 1000]\n"
       "cluster_counts = [900000, 900000, 900000]\n",
       "world.distributions[0].cluster_counts"},
      {"distribution name leaving the folder",
       "[world]\n[[world.distributions]]\nname = \"../../etc\"\ncluster_sides = [1]\n"
       "cluster_counts = [3]\n",
       "world.distributions[0].name"},
      {"inconsistent",
       "[world]\narena_half_m = 1\nnest_radius_m = 2\nseed_bound_m = 0.9\n"
       "start_half_m = 0.5\n",
       "nest_radius_m must be smaller"},
  };
  expect_all_refused(cases, file, out,
                     "run -n 2 --duration 1 --trace " + (out / "trace.jsonl").string() +
                         " --config " + file.string());
}

const std::string kParams =
    "p_s = 0.5\np_r = 0.001\nomega_rad = 0.12\nlambda_id = 0.28\nlambda_sf = 4.27\n"
    "lambda_lp = 3.75\nlambda_pd_per_s = 0.03\n";

TEST(HostileInputs, CpfaParameterFile) {
  const fs::path dir = scratch("cpfa");
  const fs::path out = results_folder(dir), file = dir / "params.toml";
  write(file, kParams);
  ASSERT_EQ(run_forage("run -a cpfa -n 2 --duration 1 --params " + file.string()).status, 0);
  const std::vector<Case> cases = {
      {"missing key", replace_line(kParams, "lambda_sf = 4.27", ""), "lambda_sf: missing"},
      {"wrong type", replace_line(kParams, "p_s = 0.5", "p_s = true"), "p_s: must be a number"},
      {"unknown key", kParams + "lambda_xx = 1\n", "lambda_xx: unknown key"},
      {"out of range", replace_line(kParams, "p_r = 0.001", "p_r = 1.5"), "p_r: must be in"},
      {"nan", replace_line(kParams, "omega_rad = 0.12", "omega_rad = nan"), "omega_rad"},
      {"inf", replace_line(kParams, "lambda_id = 0.28", "lambda_id = -inf"), "lambda_id"},
      {"truncated", kParams.substr(0, 30), "line 3"},
      {"binary", kBinary, "NUL byte"},
      {"empty", "", "p_s: missing"},
      {"degrees instead of radians", replace_line(kParams, "omega_rad = 0.12", "omega_rad = 90"),
       "omega_rad: must be in"},
  };
  expect_all_refused(cases, file, out,
                     "run -a cpfa -n 2 --duration 1 --trace " + (out / "trace.jsonl").string() +
                         " --params " + file.string());
}

const std::string kExperiment = R"([experiment]
name = "tiny"
seed = 3
[scales.smoke]
eval_trials = 1
duration_s = 5
[[controller]]
name = "walk"
algorithm = "random"
[[evaluation]]
label = "main"
controllers = ["walk"]
distributions = ["random"]
robots = [2]
)";

TEST(HostileInputs, ExperimentFile) {
  const fs::path dir = scratch("experiment");
  const fs::path out = results_folder(dir), file = dir / "experiment.toml";
  write(file, kExperiment);
  const std::string args = "experiment " + file.string() + " --scale smoke --out " + out.string();
  // The valid file gets past loading: the non-empty folder is what stops it.
  const auto valid = run_forage(args);
  EXPECT_NE(valid.err.find("is not empty and holds no experiment"), std::string::npos) << valid.err;
  const std::vector<Case> cases = {
      {"wrong type", replace_line(kExperiment, "seed = 3", "seed = \"three\""),
       "experiment.seed: must be an integer"},
      {"missing key", replace_line(kExperiment, "name = \"tiny\"", ""), "experiment.name"},
      {"unknown key", kExperiment + "[extra]\n", "extra: unknown key"},
      {"unknown key in a table", replace_line(kExperiment, "seed = 3", "seed = 3\nsead = 4"),
       "experiment.sead: unknown key"},
      {"out of range", replace_line(kExperiment, "eval_trials = 1", "eval_trials = 0"),
       "scales.smoke.eval_trials: must be in"},
      {"nan", replace_line(kExperiment, "duration_s = 5", "duration_s = nan"),
       "scales.smoke.duration_s"},
      {"absurd robots", replace_line(kExperiment, "robots = [2]", "robots = [100000]"),
       "evaluation[0].robots: element 0 must be in"},
      {"absurd duration", replace_line(kExperiment, "duration_s = 5", "duration_s = 1e8"),
       "scales.smoke.duration_s: must be in"},
      {"unknown algorithm",
       replace_line(kExperiment, "algorithm = \"random\"", "algorithm = \"x\""),
       "controller[0].algorithm: unknown value"},
      {"name leaving the folder", replace_line(kExperiment, "name = \"walk\"", "name = \"../w\""),
       "controller[0].name"},
      {"truncated", kExperiment.substr(0, 60), "line 5"},
      {"binary", kBinary, "NUL byte"},
      {"empty", "", "experiment.name"},
  };
  expect_all_refused(cases, file, out, args);
}

TEST(HostileInputs, ExperimentImportingABrokenManifest) {
  const fs::path dir = scratch("manifest");
  const fs::path out = results_folder(dir), file = dir / "experiment.toml";
  fs::create_directories(dir / "other");
  write(file, replace_line(kExperiment, "label = \"main\"",
                           "label = \"main\"\n"
                           "from_experiment = \"other\""));
  const json good = {{"finished", true},
                     {"variants",
                      {{{"id", "walk"},
                        {"controller", "walk"},
                        {"algorithm", "random"},
                        {"trained_on", "-"},
                        {"trained_robots", 0},
                        {"train", "none"},
                        {"dir", ""},
                        {"file", ""},
                        {"settings", json::object()}}}}};
  auto with = [&](const char* key, json value) {
    json j = good;
    j["variants"][0][key] = std::move(value);
    return j.dump();
  };
  const std::vector<Case> cases = {
      {"wrong type", with("trained_robots", "six"), "variants[0].trained_robots: must be an"},
      {"missing key",
       [&] {
         json j = good;
         j["variants"][0].erase("algorithm");
         return j.dump();
       }(),
       "variants[0]: missing \"algorithm\""},
      {"setting of the wrong type", with("settings", {{"step_m", 3}}), "variants[0].settings"},
      {"unknown algorithm", with("algorithm", "nosuch"), "unknown algorithm 'nosuch'"},
      {"truncated", good.dump().substr(0, 40), "not valid JSON"},
      {"binary", kBinary, "not valid JSON"},
  };
  expect_all_refused(cases, dir / "other" / "manifest.json", out,
                     "experiment " + file.string() + " --scale smoke --out " + out.string());
}

// A resumed experiment reuses the evaluation files of the interrupted run.
TEST(HostileInputs, ExperimentResumedWithADamagedEvaluation) {
  const fs::path dir = scratch("resume");
  const fs::path out = dir / "out", file = dir / "experiment.toml";
  write(file, kExperiment);
  const std::string args =
      "experiment " + file.string() + " --scale smoke --threads 1 --out " + out.string();
  ASSERT_EQ(run_forage(args).status, 0);
  // What an interrupted run leaves: an unfinished manifest (nothing else differs here).
  auto manifest = nlohmann::ordered_json::parse(slurp(out / "manifest.json"));
  manifest["finished"] = false;
  manifest.erase("wall_seconds");
  write(out / "manifest.json", manifest.dump(2) + "\n");
  const fs::path csv = out / "evaluations" / "main__walk__random__2.csv";
  const std::string row = slurp(csv);
  const std::vector<Case> cases = {
      {"a row cut short", row.substr(0, row.size() / 2) + "\n", "line 1: not an evaluation row"},
      {"not a number", replace_first(row, ",0.000000,", ",abc,"), "line 1"},
      {"a missing row", "", "0 rows, expected 1"},
      {"binary", kBinary, "line 1"},
  };
  expect_all_refused(cases, csv, out, args + " --resume");
}

// FORAGE_SIMD names a SIMD level of the network kernel; an unknown one is refused before the
// command writes anything.
TEST(HostileInputs, UnknownSimdLevel) {
  const fs::path dir = scratch("simd");
  const fs::path out = results_folder(dir);
  const auto before = snapshot(out);
  ::setenv("FORAGE_SIMD", "avx9000", 1);
  testing::expect_user_error("compare --scale smoke --no-plot --out " + (out / "c").string(),
                             "FORAGE_SIMD: this CPU or build has no SIMD level 'avx9000'");
  ::unsetenv("FORAGE_SIMD");
  EXPECT_EQ(snapshot(out), before);
}

TEST(HostileInputs, StatsOfADamagedTrialsCsv) {
  const fs::path dir = scratch("stats");
  const fs::path out = dir / "out", file = dir / "experiment.toml";
  write(file, kExperiment);
  ASSERT_EQ(
      run_forage("experiment " + file.string() + " --scale smoke --threads 1 --out " + out.string())
          .status,
      0);
  const std::string trials = slurp(out / "trials.csv");
  const std::string header = trials.substr(0, trials.find('\n') + 1);
  const std::string row =
      trials.substr(header.size(), trials.find('\n', header.size()) + 1 - header.size());
  const std::vector<Case> cases = {
      {"a row cut short", header + row.substr(0, row.size() / 2) + "\n",
       "line 2: 10 fields, expected 14"},
      {"not a number", header + replace_first(row, ",0.000000,", ",abc,"), "line 2: 'abc'"},
      {"binary", kBinary, "not an experiment's trials.csv"},
      {"another header", "a,b,c\n" + row, "not an experiment's trials.csv"},
  };
  expect_all_refused(cases, out / "trials.csv", out, "stats " + out.string());
  // Comparing with another run: the two flags go together, and a damaged run on either side
  // writes no file.
  write(out / "trials.csv", trials);
  const fs::path between = dir / "between.csv";
  const auto before = snapshot(out);
  testing::expect_user_error("stats " + out.string() + " --against " + out.string(),
                             "--against and --out go together");
  testing::expect_user_error(
      "stats " + out.string() + " --against " + dir.string() + " --out " + between.string(),
      "no trials.csv");
  EXPECT_FALSE(fs::exists(between));
  EXPECT_EQ(snapshot(out), before);
  ASSERT_EQ(run_forage("stats " + out.string() + " --against " + out.string() + " --out " +
                       between.string())
                .status,
            0);
  EXPECT_EQ(slurp(between).rfind("experiment,label,evaluated_on,robots,", 0), 0u);
  fs::remove(out / "trials.csv");
  testing::expect_user_error("stats " + out.string(), "no trials.csv");
}

const std::string kTuning = R"([tuner]
kind = "ga"
seed = 1
[evaluation]
robots = 2
distribution = "random"
trials = 1
[ga]
population = 4
generations = 1
[world]
duration_s = 5
)";

TEST(HostileInputs, CpfaTuningConfig) {
  const fs::path dir = scratch("tuning");
  const fs::path out = results_folder(dir), file = dir / "tuning.toml";
  write(out / "best.toml", kParams);  // a folder holding a run: refused once the config loads
  const std::string args = "evolve cpfa --config " + file.string() + " --out " + out.string();
  const std::vector<Case> cases = {
      {"wrong type", replace_line(kTuning, "robots = 2", "robots = 2.5"),
       "evaluation.robots: must be an integer"},
      {"unknown key", replace_line(kTuning, "trials = 1", "trials = 1\ntrails = 2"),
       "evaluation.trails: unknown key"},
      {"the other tuner's table", kTuning + "[nlopt]\nevaluations = 5\n", "nlopt: is not used"},
      {"out of range", replace_line(kTuning, "population = 4", "population = 1"),
       "ga.population: must be in"},
      {"absurd population", replace_line(kTuning, "population = 4", "population = 50000000"),
       "ga.population: must be in"},
      {"a table defined twice", kTuning + "[ga]\n", "line 13"},
      {"nan rate", replace_line(kTuning, "generations = 1", "generations = 1\nmutation_rate = nan"),
       "ga.mutation_rate: must be a finite number"},
      {"unknown distribution",
       replace_line(kTuning, "distribution = \"random\"", "distribution = \"spiral\""),
       "evaluation.distribution: unknown value 'spiral'"},
      {"truncated", kTuning.substr(0, 50), "line 5"},
      {"binary", kBinary, "NUL byte"},
  };
  expect_all_refused(cases, file, out, args);
}

// --- JSON files ---------------------------------------------------------------------------

// A valid NeatFA genome (16 inputs, 3 outputs) with a hidden node in a cycle and a self-loop:
// recurrent networks are allowed, so cycles are not errors.
json valid_genome() {
  json nodes = json::array(), connections = json::array();
  for (int i = 0; i < 16; ++i) nodes.push_back({{"id", i}, {"type", "input"}});
  for (int i = 16; i < 19; ++i) nodes.push_back({{"id", i}, {"type", "output"}});
  nodes.push_back({{"id", 19}, {"type", "hidden"}});
  const int links[][2] = {{0, 16}, {1, 17}, {2, 18}, {3, 19}, {19, 16}, {16, 19}, {19, 19}};
  int innovation = 0;
  for (const auto& l : links) {
    connections.push_back({{"innovation", innovation++},
                           {"from", l[0]},
                           {"to", l[1]},
                           {"weight", 0.5},
                           {"enabled", true}});
  }
  return {{"id", 1}, {"nodes", nodes}, {"connections", connections}};
}

// `base` with the value at JSON pointer `at` replaced (or removed, for a discarded value).
std::string edited(json base, const std::string& at, const json& value) {
  const json::json_pointer p(at);
  if (value.is_discarded()) {
    base[p.parent_pointer()].erase(p.back());
  } else {
    base[p] = value;
  }
  return base.dump(1);
}

const json kRemove = json(json::value_t::discarded);

TEST(HostileInputs, Genome) {
  const fs::path dir = scratch("genome");
  const fs::path out = results_folder(dir), file = dir / "genome.json";
  const json g = valid_genome();
  write(file, g.dump(1));
  ASSERT_EQ(run_forage("run -a neatfa -n 2 --duration 1 --genome " + file.string()).status, 0);
  const std::string text = g.dump(1);
  const std::vector<Case> cases = {
      {"dangling from", edited(g, "/connections/0/from", 42), "connections[0]: from node 42"},
      {"dangling to", edited(g, "/connections/2/to", 99), "connections[2]: to node 99"},
      {"duplicate node id", edited(g, "/nodes/5/id", 4), "nodes[5]: id 4 is duplicated"},
      {"duplicate innovation", edited(g, "/connections/3/innovation", 2),
       "connections[3]: innovation 2 is duplicated"},
      {"duplicate link",
       edited(json::parse(edited(g, "/connections/1/from", 0)), "/connections/1/to", 16),
       "connections[1]: a second connection 0 -> 16"},
      {"link into an input", edited(g, "/connections/0/to", 5), "connections[0]: targets input"},
      {"wrong type", edited(g, "/connections/4/weight", "heavy"),
       "connections[4].weight: must be a number"},
      {"missing key", edited(g, "/connections/1/enabled", kRemove),
       "connections[1]: missing \"enabled\""},
      {"unknown key", edited(g, "/connections/1/wieght", 1.0),
       "connections[1].wieght: unknown key"},
      {"unknown node type", edited(g, "/nodes/19/type", "sensor"), "nodes[19].type: unknown node"},
      {"negative node id", edited(g, "/nodes/0/id", -1), "nodes[0].id: must be in"},
      {"huge node id", edited(g, "/nodes/19/id", 1e12), "nodes[19].id: must be an integer"},
      {"huge integer id", edited(g, "/nodes/19/id", int64_t{1} << 40), "nodes[19].id: must be in"},
      {"wrong shape", edited(g, "/nodes/15/type", "output"), "16 inputs and 3 outputs"},
      {"no outputs", edited(g, "/nodes", json::array({{{"id", 0}, {"type", "input"}}})),
       "at least one input and one output"},
      {"not an object", "[1, 2, 3]", "must be an object"},
      {"infinite weight", replace_first(text, "0.5", "1e999"), "genome.json"},
      {"nan weight", replace_first(text, "0.5", "NaN"), "not valid JSON"},
      {"truncated", text.substr(0, text.size() / 2), "not valid JSON"},
      {"binary", kBinary, "not valid JSON"},
      {"empty", "", "not valid JSON"},
  };
  expect_all_refused(cases, file, out,
                     "run -a neatfa -n 2 --duration 1 --trace " + (out / "trace.jsonl").string() +
                         " --genome " + file.string());
}

const char* kEvolution = R"([evolution]
seed = 5
generations = 1
robots = 1
distributions = ["random"]
trials = 1
final_trials = 0
[neat]
population_size = 4
[world]
duration_s = 2
)";

TEST(HostileInputs, NeatfaEvolutionCheckpoint) {
  const fs::path dir = scratch("checkpoint");
  const fs::path config = dir / "evolution.toml", run = dir / "run";
  write(config, kEvolution);
  const std::string args =
      "evolve neatfa --threads 1 --config " + config.string() + " --out " + run.string();
  ASSERT_EQ(run_forage(args).status, 0);
  const fs::path file = run / "checkpoint.json";
  const json ck = json::parse(slurp(file));
  // Resuming a finished run reads the checkpoint and writes nothing.
  const auto before = snapshot(run);
  ASSERT_EQ(run_forage(args + " --resume").status, 0);
  EXPECT_EQ(snapshot(run), before);

  const std::string g0 = "/neat/genomes/0";
  const int64_t innovation = ck.at(json::json_pointer(g0 + "/connections/0/innovation"));
  const std::string text = ck.dump();
  const std::vector<Case> cases = {
      {"dangling connection", edited(ck, g0 + "/connections/0/from", 9999),
       "genomes[0]: connections[0]: from node 9999 does not exist"},
      {"duplicate node id", edited(ck, g0 + "/nodes/1/id", 0), "nodes[1]: id 0 is duplicated"},
      {"duplicate innovation", edited(ck, g0 + "/connections/1/innovation", innovation),
       "connections[1]: innovation"},
      {"dangling species member", edited(ck, "/neat/species/0/members/0", 99), "members[0]: 99"},
      {"empty species", edited(ck, "/neat/species/0/members", json::array()), "must have members"},
      {"negative generation", edited(ck, "/neat/generation", -1), "neat.generation: must be in"},
      {"history value beyond an int", edited(ck, "/history/0/0", 1e300),
       "history[0][0]: must be an integer"},
      {"history count out of range", edited(ck, "/history/0/6", -3), "history[0][6]: must be in"},
      {"champion generation beyond an int", edited(ck, "/champion_generation", int64_t{1} << 40),
       "champion_generation: must be in"},
      {"wrong type", edited(ck, "/neat/config/population_size", "many"),
       "config: population_size: must be an integer"},
      {"population absurd", edited(ck, "/neat/config/population_size", 1 << 30),
       "config: population_size: must be in"},
      {"config of another shape", edited(ck, "/neat/config/inputs", 5), "node counts do not match"},
      {"config edited", edited(ck, "/neat/config/weight_power", 3.0), "neat.config: differs"},
      {"inconsistent config", edited(ck, "/neat/config/allow_recurrent", false),
       "config: allow_self_loops needs allow_recurrent"},
      {"all-zero rng", edited(ck, "/neat/rng", json::array({0, 0, 0, 0})), "rng: an all-zero"},
      {"negative threshold", edited(ck, "/neat/threshold", -1.0),
       "threshold: must not be negative"},
      {"negative evaluations", edited(ck, "/neat/evaluations", -5), "evaluations: must be in"},
      {"stale innovation counter", edited(ck, "/neat/next_innovation", 0),
       "is not below next_innovation"},
      {"fitness of the wrong type", edited(ck, "/neat/fitness/0", "high"), "fitness[0]"},
      {"unknown key", edited(ck, "/neat/bogus", 1), "neat.bogus: unknown key"},
      {"unknown key at the top", edited(ck, "/extra", 1), "checkpoint.json.extra: unknown key"},
      {"missing key", edited(ck, "/neat", kRemove), "missing \"neat\""},
      {"missing key in a genome", edited(ck, g0 + "/connections", kRemove),
       "genomes[0]: missing \"connections\""},
      {"another format", edited(ck, "/format", "forage-neat-checkpoint"), "not a forage NeatFA"},
      {"another run's configuration", edited(ck, "/config_text", "x"), "different configuration"},
      {"infinite fitness",
       replace_first(text, "\"champion_fitness\":", "\"champion_fitness\":1e999,\"x\":"),
       "checkpoint.json"},
      {"truncated", text.substr(0, text.size() * 2 / 3), "not valid JSON"},
      {"binary", kBinary, "not valid JSON"},
      {"empty", "", "not valid JSON"},
  };
  expect_all_refused(cases, file, run, args + " --resume");
}

TEST(HostileInputs, NeatfaEvolutionConfig) {
  const fs::path dir = scratch("evolution");
  const fs::path out = results_folder(dir), file = dir / "evolution.toml";
  const std::string base = kEvolution;
  const std::vector<Case> cases = {
      {"a table defined twice", base + "[neat]\n", "line 12"},
      {"unknown table", base + "[evolutoin]\n", "evolutoin: unknown key"},
      {"unknown neat key", replace_line(base, "population_size = 4", "population = 4"),
       "neat.population: unknown key"},
      {"absurd population", replace_line(base, "population_size = 4", "population_size = 1000000"),
       "neat.population_size: must be in"},
      {"absurd batch",
       replace_line(replace_line(base, "robots = 1", "robots = 10000"), "trials = 1",
                    "trials = 1000"),
       "evolution.trials: robots x trials x distributions"},
      {"unknown distribution",
       replace_line(base, "distributions = [\"random\"]", "distributions = [\"spiral\"]"),
       "evolution.distributions"},
      {"wrong shape", replace_line(base, "population_size = 4", "population_size = 4\ninputs = 5"),
       "NeatFA networks have 16 inputs"},
      {"binary", kBinary, "NUL byte"},
  };
  expect_all_refused(
      cases, file, out,
      "evolve neatfa --config " + file.string() + " --out " + (out / "sub").string());
}

// --- Traces -------------------------------------------------------------------------------

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

std::string joined(const std::vector<std::string>& lines) {
  std::string out;
  for (const auto& l : lines) out += l + "\n";
  return out;
}

// The trace with line `k` (0-based) edited at JSON pointer `at`.
std::string edit_line(const std::vector<std::string>& lines, std::size_t k, const std::string& at,
                      const json& value) {
  std::vector<std::string> copy = lines;
  copy[k] = edited(json::parse(copy[k]), at, value);
  copy[k].erase(std::remove(copy[k].begin(), copy[k].end(), '\n'), copy[k].end());
  return joined(copy);
}

std::string insert_line(std::vector<std::string> lines, std::size_t k, const std::string& line) {
  lines.insert(lines.begin() + static_cast<std::ptrdiff_t>(k), line);
  return joined(lines);
}

TEST(HostileInputs, Trace) {
  const fs::path dir = scratch("trace");
  const fs::path out = results_folder(dir), good = dir / "good.jsonl";
  ASSERT_EQ(run_forage("run -a random -n 3 --duration 5 --trace " + good.string()).status, 0);
  const std::string text = slurp(good);
  const auto lines = lines_of(text);
  ASSERT_GT(lines.size(), 4u);
  const std::size_t last = lines.size() - 1;
  const std::vector<Case> cases = {
      {"empty", "", "empty file"},
      {"binary", kBinary, "line 1"},
      {"not a trace", "{\"a\": 1}\n", "line 1: not a forage trace"},
      {"another version", edit_line(lines, 0, "/version", 2), "line 1: trace format version 2"},
      {"wrong type", edit_line(lines, 0, "/robots", "three"), "line 1: \"robots\": expected an"},
      {"missing key", edit_line(lines, 0, "/arena_half_m", kRemove),
       "line 1: missing \"arena_half_m\""},
      {"out of range", edit_line(lines, 0, "/robots", 0), "line 1: \"robots\": 0 is outside"},
      {"unknown record type", insert_line(lines, 1, "{\"type\":\"teleport\",\"tick\":0}"),
       "line 2: unknown record type \"teleport\""},
      {"a seed that does not exist",
       insert_line(lines, last, "{\"type\":\"pickup\",\"tick\":80,\"robot\":0,\"seed\":99999}"),
       "\"seed\": 99999 is outside"},
      {"time running backwards", insert_line(lines, last, "{\"type\":\"second\",\"tick\":0}"),
       "tick 0 comes after tick"},
      {"nan", insert_line(lines, 1, "{\"type\":\"second\",\"tick\":NaN}"), "line 2: not JSON"},
      {"no end record", joined({lines.begin(), lines.end() - 1}), "no \"end\" record"},
      {"cut in a line", text.substr(0, text.size() - 10), "ends in the middle of a line"},
      {"a very long line", std::string(70 << 20, '['), "longer than 64 MB"},
  };
  expect_all_refused(cases, dir / "trace.jsonl", out,
                     "view --port 0 " + (dir / "trace.jsonl").string());

  const std::string gz = gzip(text);
  std::string flipped = gz;
  for (std::size_t i = gz.size() / 2; i < gz.size() / 2 + 16; ++i) flipped[i] ^= 0x5a;
  const std::vector<Case> gz_cases = {
      {"truncated gzip", gz.substr(0, gz.size() / 2), "truncated compressed data"},
      {"corrupt gzip", flipped, "trace.jsonl.gz: line"},
      {"gzip of garbage", gzip(kBinary), "line 1"},
      {"gzip of a truncated trace", gzip(joined({lines.begin(), lines.end() - 1})),
       "no \"end\" record"},
  };
  expect_all_refused(gz_cases, dir / "trace.jsonl.gz", out,
                     "view --port 0 " + (dir / "trace.jsonl.gz").string());
  fs::remove_all(dir);  // the long-line case left 70 MB
}

}  // namespace
}  // namespace forage
