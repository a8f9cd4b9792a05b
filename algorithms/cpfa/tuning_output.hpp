#pragma once
// What a tuning run leaves in its output folder, written as it goes:
//   generations.csv  one row per generation (appended durably: a crash loses at most one row)
//   best.toml        the current best parameter set, a loadable --params file (atomic rewrite)
//   timing.csv       wall seconds per generation (apart, so that the rest is reproducible)
//   config.toml      the configuration the run used
// and a progress line with the ETA on stderr.
#include <filesystem>
#include <string>

#include "algorithms/cpfa/tuner.hpp"
#include "common/progress.hpp"

namespace forage {

class TuningOutput final : public TuningObserver {
 public:
  // Creates `dir`; a folder that already holds a run is an error (results are never overwritten).
  // `command` is the command line, recorded in best.toml.
  TuningOutput(std::filesystem::path dir, const TuningConfig& config, std::string command);
  void on_row(const TuningRow& row, const TunedSet& best) override;
  void finish(const TuningResult& result);

 private:
  std::filesystem::path dir_;
  const TuningConfig* config_;
  std::string command_;
  Progress progress_;
};

// The comment block of a tuned parameter file: how, on what and with which budget.
std::string describe_tuned_set(const TuningConfig& config, const TunedSet& best, long evaluations,
                               const std::string& command);

}  // namespace forage
