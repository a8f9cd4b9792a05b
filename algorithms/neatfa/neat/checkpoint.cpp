#include "algorithms/neatfa/neat/checkpoint.hpp"

#include <limits>
#include <stdexcept>

#include <fmt/format.h>

#include "algorithms/neatfa/neat/genome_io.hpp"
#include "common/atomic_file.hpp"
#include "common/error.hpp"

namespace forage::neat {
namespace {

constexpr const char* kFormat = "forage-neat-checkpoint";
constexpr int kVersion = 1;

nlohmann::json species_to_json(const Species& sp) {
  return {{"id", sp.id},
          {"representative", genome_to_json(sp.representative)},
          {"members", sp.members},
          {"best_fitness", sp.best_fitness},
          {"stagnant_generations", sp.stagnant_generations}};
}

int checked_int(const nlohmann::json& j, const char* key, const std::string& where, int64_t lo,
                int64_t hi) {
  return static_cast<int>(json_field::integer(j, key, where, lo, hi));
}

// The genome fits the config's problem shape.
void check_shape(const Genome& g, const Config& c, const std::string& where) {
  if (g.count(NodeType::kInput) != c.inputs || g.count(NodeType::kOutput) != c.outputs ||
      g.count(NodeType::kBias) != (c.bias_node ? 1 : 0)) {
    fail("{}: node counts do not match the config ({} inputs, {} outputs, bias {})", where,
         c.inputs, c.outputs, c.bias_node);
  }
}

// Every id in use is below its counter, so the resumed run cannot hand one out again.
void check_counters(const EvolutionState& s, const std::string& where) {
  auto check_genome = [&](const Genome& g, const std::string& at) {
    if (g.id >= s.next_genome_id) fail("{}: id {} is not below next_genome_id", at, g.id);
    for (const auto& n : g.nodes) {
      if (n.id >= s.next_node_id) fail("{}: node id {} is not below next_node_id", at, n.id);
    }
    for (const auto& c : g.connections) {
      if (c.innovation >= s.next_innovation) {
        fail("{}: innovation {} is not below next_innovation", at, c.innovation);
      }
    }
  };
  for (std::size_t i = 0; i < s.genomes.size(); ++i) {
    check_genome(s.genomes[i], fmt::format("{}: genomes[{}]", where, i));
  }
  for (std::size_t k = 0; k < s.species.size(); ++k) {
    const std::string at = fmt::format("{}: species[{}]", where, k);
    if (s.species[k].id >= s.next_species_id) fail("{}: id is not below next_species_id", at);
    check_genome(s.species[k].representative, at + ".representative");
  }
}

}  // namespace

nlohmann::json checkpoint_to_json(const EvolutionState& s) {
  if (!s.evaluated) throw std::logic_error("checkpoint: the generation is not evaluated");
  nlohmann::json genomes = nlohmann::json::array();
  for (const auto& g : s.genomes) genomes.push_back(genome_to_json(g));
  nlohmann::json species = nlohmann::json::array();
  for (const auto& sp : s.species) species.push_back(species_to_json(sp));
  const Rng::State r = s.rng.state();
  return {{"format", kFormat},
          {"version", kVersion},
          {"config", s.config.to_json()},
          {"seed", s.seed},
          {"generation", s.generation},
          {"evaluations", s.evaluations},
          {"threshold", s.threshold},
          {"next_innovation", s.next_innovation},
          {"next_node_id", s.next_node_id},
          {"next_genome_id", s.next_genome_id},
          {"next_species_id", s.next_species_id},
          {"rng", {r.s[0], r.s[1], r.s[2], r.s[3]}},
          {"genomes", std::move(genomes)},
          {"fitness", s.fitness},
          {"species", std::move(species)}};
}

EvolutionState checkpoint_from_json(const nlohmann::json& j, const std::string& where) {
  if (!j.is_object() || j.value("format", "") != kFormat) {
    fail("{}: not a NEAT checkpoint (\"format\" must be \"{}\")", where, kFormat);
  }
  if (json_field::integer(j, "version", where) != kVersion) {
    fail("{}: unsupported checkpoint version (this build reads version {})", where, kVersion);
  }
  json_field::only_keys(j,
                        {"format", "version", "config", "seed", "generation", "evaluations",
                         "threshold", "next_innovation", "next_node_id", "next_genome_id",
                         "next_species_id", "rng", "genomes", "fitness", "species"},
                        where);
  EvolutionState s;
  s.config = Config::from_json(json_field::member(j, "config", where), where);
  s.seed = json_field::unsigned_integer(j, "seed", where);
  s.generation = checked_int(j, "generation", where, 0, std::numeric_limits<int>::max());
  s.evaluations =
      json_field::integer(j, "evaluations", where, 0, std::numeric_limits<int64_t>::max());
  s.evaluated = true;
  s.threshold = json_field::number(j, "threshold", where);
  if (s.threshold < 0) fail("{}.threshold: must not be negative, got {}", where, s.threshold);
  s.next_innovation =
      json_field::integer(j, "next_innovation", where, 0, std::numeric_limits<int64_t>::max());
  s.next_node_id = checked_int(j, "next_node_id", where, 0, std::numeric_limits<int>::max());
  s.next_genome_id = json_field::unsigned_integer(j, "next_genome_id", where);
  s.next_species_id = json_field::unsigned_integer(j, "next_species_id", where);

  const auto& rng = json_field::array(j, "rng", where);
  Rng::State r{};
  if (rng.size() != 4) fail("{}.rng: must hold 4 integers", where);
  for (int i = 0; i < 4; ++i) {
    if (!rng[i].is_number_unsigned()) fail("{}.rng[{}]: must be a non-negative integer", where, i);
    r.s[i] = rng[i].get<uint64_t>();
  }
  if ((r.s[0] | r.s[1] | r.s[2] | r.s[3]) == 0) fail("{}.rng: an all-zero state is invalid", where);
  s.rng.set_state(r);

  const auto& genomes = json_field::array(j, "genomes", where);
  if (genomes.size() != std::size_t(s.config.population_size)) {
    fail("{}.genomes: {} genomes, but population_size is {}", where, genomes.size(),
         s.config.population_size);
  }
  for (std::size_t i = 0; i < genomes.size(); ++i) {
    const std::string at = fmt::format("{}: genomes[{}]", where, i);
    s.genomes.push_back(genome_from_json(genomes[i], at));
    check_shape(s.genomes.back(), s.config, at);
  }
  const auto& fitness = json_field::array(j, "fitness", where);
  if (fitness.size() != genomes.size()) fail("{}.fitness: must have one entry per genome", where);
  for (std::size_t i = 0; i < fitness.size(); ++i) {
    if (!fitness[i].is_number()) fail("{}.fitness[{}]: must be a number", where, i);
    s.fitness.push_back(fitness[i].get<double>());
  }

  std::vector<int> owner(genomes.size(), -1);
  const auto& species = json_field::array(j, "species", where);
  for (std::size_t k = 0; k < species.size(); ++k) {
    const std::string at = fmt::format("{}: species[{}]", where, k);
    json_field::only_keys(
        species[k], {"id", "representative", "members", "best_fitness", "stagnant_generations"},
        at);
    Species sp;
    sp.id = json_field::unsigned_integer(species[k], "id", at);
    sp.representative = genome_from_json(json_field::member(species[k], "representative", at),
                                         at + ".representative");
    check_shape(sp.representative, s.config, at + ".representative");
    sp.best_fitness = json_field::number(species[k], "best_fitness", at);
    sp.stagnant_generations =
        checked_int(species[k], "stagnant_generations", at, 0, std::numeric_limits<int>::max());
    const auto& members = json_field::array(species[k], "members", at);
    if (members.empty()) fail("{}.members: a species must have members", at);
    for (std::size_t m = 0; m < members.size(); ++m) {
      if (!members[m].is_number_integer()) fail("{}.members[{}]: must be an integer", at, m);
      const int64_t i = members[m].get<int64_t>();
      if (i < 0 || std::size_t(i) >= genomes.size() || owner[i] != -1 ||
          (m > 0 && i <= sp.members.back())) {
        fail("{}.members[{}]: {} is out of range, out of order or in two species", at, m, i);
      }
      owner[i] = static_cast<int>(k);
      sp.members.push_back(static_cast<int>(i));
    }
    for (const auto& other : s.species) {
      if (other.id == sp.id) fail("{}.id: duplicate species id {}", at, sp.id);
    }
    s.species.push_back(std::move(sp));
  }
  for (std::size_t i = 0; i < owner.size(); ++i) {
    if (owner[i] < 0) fail("{}: genomes[{}] belongs to no species", where, i);
  }
  check_counters(s, where);
  return s;
}

void save_checkpoint(const EvolutionState& s, const std::filesystem::path& path) {
  write_file_atomically(path, checkpoint_to_json(s).dump(1) + "\n");
}

EvolutionState load_checkpoint(const std::filesystem::path& path) {
  return checkpoint_from_json(parse_json(read_file(path), path.string()), path.string());
}

}  // namespace forage::neat
