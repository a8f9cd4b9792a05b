#pragma once
// Checkpoints: an evaluated generation's whole EvolutionState as JSON.
//
// {"format": "forage-neat-checkpoint", "version": 1, "config": {...}, "seed": S,
//  "generation": G, "evaluations": E, "threshold": T, "next_innovation": I, "next_node_id": N,
//  "next_genome_id": M, "next_species_id": K, "rng": [s0, s1, s2, s3],
//  "genomes": [genome...], "fitness": [f...],
//  "species": [{"id", "representative": genome, "members": [index...], "best_fitness",
//               "stagnant_generations"}...]}
//
// Taken after evaluation, never after reproduction: resuming reproduces from exactly the
// generation that was saved. Loading checks everything a run relies on (shapes, member
// indices covering each genome once, counters beyond every id in use) so that a damaged or
// hand-edited file fails clearly instead of colliding ids later.
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "algorithms/neatfa/neat/evolution_state.hpp"

namespace forage::neat {

// Precondition: s.evaluated.
nlohmann::json checkpoint_to_json(const EvolutionState& s);
// UserError naming `where` and the offending field.
EvolutionState checkpoint_from_json(const nlohmann::json& j, const std::string& where);

void save_checkpoint(const EvolutionState& s, const std::filesystem::path& path);  // atomic
EvolutionState load_checkpoint(const std::filesystem::path& path);

}  // namespace forage::neat
