#include "algorithms/neatfa/neat/speciation.hpp"

#include <algorithm>

#include "algorithms/neatfa/neat/distance.hpp"

namespace forage::neat {

void speciate(std::span<const Genome> genomes, const Config& c, double threshold,
              std::vector<Species>& species, uint64_t& next_species_id) {
  for (auto& s : species) s.members.clear();
  for (std::size_t i = 0; i < genomes.size(); ++i) {
    auto fit = std::find_if(species.begin(), species.end(), [&](const Species& s) {
      return compatibility_distance(genomes[i], s.representative, c) < threshold;
    });
    if (fit == species.end()) {
      Species s;
      s.id = next_species_id++;
      s.representative = genomes[i];
      species.push_back(std::move(s));
      fit = species.end() - 1;
    }
    fit->members.push_back(static_cast<int>(i));
  }
  std::erase_if(species, [](const Species& s) { return s.members.empty(); });
}

double adapt_threshold(double threshold, std::size_t count, const Config& c) {
  if (c.target_species == 0) return threshold;
  const std::size_t target = static_cast<std::size_t>(c.target_species);
  if (count < target) threshold -= c.threshold_step;
  if (count > target) threshold += c.threshold_step;
  return std::max(threshold, c.threshold_min);
}

}  // namespace forage::neat
