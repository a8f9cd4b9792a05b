// forage plot DIR: the paper's figures from an experiment's CSVs (results/plot.py).
#include <cstdlib>
#include <filesystem>
#include <string>

#include "common/error.hpp"
#include "experiments/cli/commands.hpp"

#ifndef FORAGE_SOURCE_DIR
#define FORAGE_SOURCE_DIR "."
#endif

namespace forage::cli {

std::string quoted(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

void plot_results(const std::vector<std::string>& dirs, const std::string& out) {
  for (const auto& d : dirs) {
    if (!std::filesystem::exists(std::filesystem::path(d) / "summary.csv")) {
      fail("{}: no summary.csv (run `forage experiment` into it first)", d);
    }
  }
  // Debian's python3 has matplotlib (scripts/bootstrap installs it); a python3 earlier on
  // PATH (pyenv, a virtualenv) may not.
  const char* python = std::filesystem::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
  std::string cmd = std::string(python) + " " + quoted(std::string(FORAGE_SOURCE_DIR) + "/results/plot.py");
  for (const auto& d : dirs) cmd += " " + quoted(d);
  if (!out.empty()) cmd += " --out " + quoted(out);
  const int status = std::system(cmd.c_str());
  if (status != 0) fail("plot: results/plot.py failed (is python3-matplotlib installed? scripts/bootstrap installs it)");
}

void add_plot_command(CLI::App& app) {
  auto dirs = std::make_shared<std::vector<std::string>>();
  auto out = std::make_shared<std::string>();
  CLI::App* c = app.add_subcommand("plot", "Draw the paper's figures from experiment results");
  c->add_option("dirs", *dirs, "Experiment output folders")->required();
  c->add_option("--out", *out, "Folder for the figures (default: the first folder's figures/)");
  c->callback([dirs, out] { plot_results(*dirs, *out); });
}

}  // namespace forage::cli
