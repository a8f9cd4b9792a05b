#pragma once
// What a tuning run leaves in its output folder, written as it goes:
//   generations.csv  one row per generation (appended durably)
//   best.toml        the current best parameter set, a loadable --params file (atomic rewrite)
//   timing.csv       wall seconds per generation (apart, so that the rest is reproducible)
//   config.toml      the configuration the run used
//   checkpoint.json  what a resumed run continues from (tuning_checkpoint.hpp), written last
// and a progress line with the ETA on stderr. A resumed run first rewrites generations.csv and
// timing.csv from its checkpoint (a row appended after the last checkpoint is dropped: the
// resumed run computes it again, the same).
#include <filesystem>
#include <optional>
#include <string>

#include "algorithms/training/tuning/tuner.hpp"
#include "common/progress.hpp"

namespace forage {

class TuningOutput final : public TuningObserver {
 public:
  // Creates `dir`. Without `resume`, a folder that already holds a run is an error (results are
  // never overwritten); with it, the folder must hold a checkpoint of this configuration.
  // `command` is the command line, recorded in best.toml.
  TuningOutput(std::filesystem::path dir, const ParameterSpace& space, const TuningConfig& config,
               std::string command, bool resume);
  // The checkpoint a resumed run continues from (none for a new run).
  const TuningProgress* resumed() const { return resumed_ ? &*resumed_ : nullptr; }
  void on_row(const TuningProgress& progress) override;
  void finish(const TuningResult& result);

 private:
  void write_best(const TuningProgress& progress) const;

  std::filesystem::path dir_;
  const ParameterSpace* space_;
  const TuningConfig* config_;
  std::string command_;
  Progress progress_;
  std::optional<TuningProgress> resumed_;
};

// The comment block of a tuned parameter file: how, on what and with which budget.
std::string describe_tuned_set(const ParameterSpace& space, const TuningConfig& config,
                               const TunedSet& best, long evaluations, const std::string& command);

}  // namespace forage
