#pragma once
// The one evaluation job of forage: an algorithm by name with its settings, a swarm size and a
// list of trial seeds in; the trials' results out. Every trainer encodes its candidates as
// settings (a CPFA parameter set as its seven keys, a NeatFA genome as JSON), the experiment
// runner sends its evaluation trials the same way, and the thread and MPI backends serve this
// one kind.
//
// The context is a TOML document whose [world] table is the world (an experiment file, a
// trainer's configuration), with an optional trial length over it: every process rebuilds the
// same world from it. The trials of one payload run as one lockstep batch (what a NeatFA genome
// needs: robots x trials lanes per network step), which gives the results each trial would give
// alone.
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "arena/physics.hpp"
#include "arena/trial.hpp"
#include "common/evaluation.hpp"

namespace forage {

inline constexpr const char* kTrialsJob = "trials";

struct TrialsRequest {
  std::string algorithm;
  std::map<std::string, std::string> settings;  // files named by absolute path
  int robots = 0;
  PhysicsKind physics = PhysicsKind::kinematic;
  struct Trial {
    uint64_t seed = 0;
    std::string distribution;
  };
  std::vector<Trial> trials;
  // [world] keys over the context's world for these trials (an evaluation's conditions, e.g.
  // an error model's level), as a TOML document; empty: the context's world as it is.
  std::string world;
};

// The job whose context is `toml_document`'s [world] table, its trial length replaced by
// `duration_s` if given.
Job trials_job(const std::string& toml_document, std::optional<double> duration_s = {});

std::string encode_trials_request(const TrialsRequest& request);
// The results of a request's trials, in its order, exactly as the evaluating process had them
// (the fields of TrialResult that evaluations report).
std::vector<TrialResult> decode_trials_results(std::string_view text);

// Registers the job kind; `make` builds an algorithm by name from its settings (the registry's
// make_algorithm, which this layer cannot see). Idempotent.
using AlgorithmMaker = std::shared_ptr<const Algorithm> (*)(
    const std::string& name, const std::map<std::string, std::string>& settings,
    const WorldConfig& world);
void register_trials_job(AlgorithmMaker make);

// Sums of the trial results' fitness and deliveries (in trial order, so every backend adds
// the same numbers in the same order).
double total_fitness(const std::vector<TrialResult>& results);
double total_deliveries(const std::vector<TrialResult>& results);

}  // namespace forage
