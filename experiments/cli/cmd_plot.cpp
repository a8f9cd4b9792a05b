// forage plot DIR: the paper's figures from an experiment's CSVs (results/plot.py).
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "algorithms/registry.hpp"
#include "common/error.hpp"
#include "experiments/cli/commands.hpp"
#include "experiments/cli/options.hpp"

#ifndef FORAGE_SOURCE_DIR
#define FORAGE_SOURCE_DIR "."
#endif

namespace forage::cli {

std::string quoted(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

namespace {

std::string python() {
  // Debian's python3 has matplotlib (scripts/bootstrap installs it); a python3 earlier on PATH
  // (pyenv, a virtualenv) may not.
  return std::filesystem::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
}

void run_or_fail(const std::string& cmd, const std::string& what) {
  if (std::system(cmd.c_str()) != 0) fail("plot: {} failed", what);
}

// One overhead picture per algorithm and distribution, like the paper's Figures 1, 3-5: a
// traced 6-robot trial of each (seed 1), rendered by results/plot_arena.py; and the general
// NeatFA controller's network drawn from its DOT file.
void draw_pictures(const std::string& out) {
  const std::string src = FORAGE_SOURCE_DIR;
  const std::string self = std::filesystem::read_symlink("/proc/self/exe").string();
  std::filesystem::create_directories(out);
  for (const std::string& algorithm : algorithm_names()) {
    for (const char* distribution : {"random", "semi-clustered", "clustered"}) {
      const std::string name = std::string(algorithm) + "-" + distribution;
      const std::string trace = out + "/." + name + ".jsonl.gz";
      run_or_fail(quoted(self) + " run -a " + algorithm + " -d " + distribution +
                      " -n 6 -s 1 --trace " + quoted(trace) + " --trace-every 4 > /dev/null",
                  "the traced run of " + name);
      run_or_fail(python() + " " + quoted(src + "/results/plot_arena.py") + " " + quoted(trace) +
                      " " + quoted(out + "/" + name + ".png") + " --title " +
                      quoted(name + ", 6 robots, 30 min"),
                  "plot_arena.py for " + name);
      std::filesystem::remove(trace);
      std::printf("%s/%s.png\n", out.c_str(), name.c_str());
    }
  }
  const std::string dot = src + "/results/neatfa/general/champion.dot";
  run_or_fail(python() + " " + quoted(src + "/results/render_dot.py") + " " + quoted(dot) + " " +
                  quoted(out + "/neatfa-general-network.png"),
              "render_dot.py");
  std::printf("%s/neatfa-general-network.png\n", out.c_str());
}

}  // namespace

void plot_results(const std::vector<std::string>& dirs, const std::string& out) {
  for (const auto& d : dirs) {
    if (!std::filesystem::exists(std::filesystem::path(d) / "summary.csv")) {
      fail("{}: no summary.csv (run `forage experiment` into it first)", d);
    }
  }
  std::string cmd = python() + " " + quoted(std::string(FORAGE_SOURCE_DIR) + "/results/plot.py");
  for (const auto& d : dirs) cmd += " " + quoted(d);
  if (!out.empty()) cmd += " --out " + quoted(out);
  const int status = std::system(cmd.c_str());
  if (status != 0)
    fail(
        "plot: results/plot.py failed (is python3-matplotlib installed? scripts/bootstrap installs "
        "it)");
}

void add_plot_command(CLI::App& app) {
  auto dirs = std::make_shared<std::vector<std::string>>();
  auto out = std::make_shared<std::string>();
  auto pictures = std::make_shared<std::string>();
  CLI::App* c = app.add_subcommand("plot", "Draw the paper's figures from experiment results");
  c->add_option("dirs", *dirs, "Experiment output folders")->check(non_empty());
  c->add_option("--out", *out, "Folder for the figures (default: the first folder's figures/)")
      ->check(non_empty());
  c->add_option("--pictures", *pictures,
                "Also draw an overhead picture per algorithm and distribution, and the general "
                "NeatFA network, into this folder")
      ->check(non_empty());
  c->callback([dirs, out, pictures] {
    if (dirs->empty() && pictures->empty())
      fail("plot: name experiment folders, or --pictures DIR");
    if (!dirs->empty()) plot_results(*dirs, *out);
    if (!pictures->empty()) draw_pictures(*pictures);
  });
}

}  // namespace forage::cli
