#pragma once
// What determines an experiment's results, as data: its name and seed, its [world] table as
// parsed, every controller and evaluation with every field (defaults included) and the chosen
// scale's budget. Not its comments, layout, description or other scales, so that editing those
// does not strand a run: a resumed run is checked against the run it continues on these alone.
#include <string>

#include <toml++/toml.h>
#include <nlohmann/json.hpp>

#include "experiments/runner/experiment_spec.hpp"

namespace forage {

// The experiment's [world] table with the budget's trial length: the world its controllers are
// trained in.
toml::table world_table(const ExperimentSpec& spec, const Budget& budget);

// A scale's budget as the manifest records it, trainer by trainer in registry order (also the
// resume check's "scales.NAME" entry).
nlohmann::ordered_json budget_json(const Budget& b);

// The inputs of a run of `spec` at `scale`, keyed as in the file ("scales.NAME.eval_trials",
// "controller[0].robots", "world.arena_half_m").
nlohmann::json result_inputs(const ExperimentSpec& spec, const std::string& scale);

// A UserError unless `spec` at `scale` has the inputs of the run recorded in `manifest` (the
// manifest.json at `where`, holding the run's scale and the text of its experiment file). The
// message names the first input that differs, with both values.
void check_same_inputs(const ExperimentSpec& spec, const std::string& scale,
                       const nlohmann::json& manifest, const std::string& where);

}  // namespace forage
