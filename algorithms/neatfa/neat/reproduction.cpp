#include "algorithms/neatfa/neat/reproduction.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

#include "algorithms/neatfa/neat/crossover.hpp"
#include "algorithms/neatfa/neat/mutation.hpp"

namespace forage::neat {

int best_genome_index(std::span<const double> fitness) {
  return static_cast<int>(std::max_element(fitness.begin(), fitness.end()) - fitness.begin());
}

std::vector<int> allot_offspring(std::span<const double> scores, int total) {
  const std::size_t n = scores.size();
  std::vector<int> counts(n, 0);
  if (n == 0) return counts;
  const double sum = std::accumulate(scores.begin(), scores.end(), 0.0);
  std::vector<double> exact(n);
  for (std::size_t k = 0; k < n; ++k) {
    exact[k] = sum > 0 ? total * scores[k] / sum : double(total) / double(n);
  }
  int given = 0;
  for (std::size_t k = 0; k < n; ++k) {
    counts[k] = std::min(total - given, static_cast<int>(std::floor(exact[k])));
    given += counts[k];
  }
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return exact[a] - counts[a] > exact[b] - counts[b];
  });
  for (std::size_t i = 0; given < total; i = (i + 1) % n, ++given) ++counts[order[i]];
  return counts;
}

std::vector<double> species_scores(const EvolutionState& s, int best_index) {
  const double lowest = *std::min_element(s.fitness.begin(), s.fitness.end());
  const double shift = std::min(0.0, lowest);
  std::vector<double> scores;
  for (const Species& sp : s.species) {
    double sum = 0;
    bool holds_best = false;
    for (int m : sp.members) {
      sum += s.fitness[m] - shift;
      holds_best = holds_best || m == best_index;
    }
    double score = sum / static_cast<double>(sp.members.size());
    if (!holds_best && sp.stagnant_generations >= s.config.stagnation_generations) {
      score *=
          s.config.stagnation_mode == StagnationMode::kPenalty ? s.config.stagnation_penalty : 0.0;
    }
    scores.push_back(score);
  }
  return scores;
}

namespace {

// Breeds the offspring of one species; `ranked` are its members, best first.
class Breeder {
 public:
  Breeder(EvolutionState& s, InnovationTracker& tracker, std::vector<Genome>& children)
      : s_(s), c_(s.config), tracker_(tracker), children_(children) {}

  void breed_species(std::size_t k, const std::vector<int>& ranked, int count) {
    const int size = static_cast<int>(ranked.size());
    if (count > 0 && size > c_.champion_copy_above) {
      children_.push_back(s_.genomes[ranked[0]]);
      --count;
    }
    const int parents =
        std::min(size, static_cast<int>(std::floor(c_.survival_fraction * size)) + 1);
    for (int i = 0; i < count; ++i) breed_child(k, ranked, parents);
  }

 private:
  void breed_child(std::size_t k, const std::vector<int>& ranked, int parents) {
    Rng& rng = s_.rng;
    const int mom = ranked[rng.below(parents)];
    Genome child;
    bool mutate_child = true;
    if (rng.bernoulli(c_.mutate_only_prob)) {
      child = s_.genomes[mom];
    } else {
      int dad;
      if (s_.species.size() > 1 && rng.bernoulli(c_.interspecies_mating)) {
        std::size_t other = rng.below(s_.species.size() - 1);
        if (other >= k) ++other;
        dad = best_member(s_.species[other]);
      } else {
        dad = ranked[rng.below(parents)];
      }
      const bool mom_fitter =
          first_is_fitter(s_.genomes[mom], s_.fitness[mom], s_.genomes[dad], s_.fitness[dad]);
      child = mom_fitter ? crossover(s_.genomes[mom], s_.genomes[dad], c_, rng)
                         : crossover(s_.genomes[dad], s_.genomes[mom], c_, rng);
      // A child of one parent with itself is a copy: always mutate it.
      mutate_child = mom == dad || !rng.bernoulli(c_.mate_only_prob);
    }
    if (mutate_child) mutate(child, c_, rng, tracker_);
    child.id = s_.next_genome_id++;
    children_.push_back(std::move(child));
  }

  int best_member(const Species& sp) const {
    int best = sp.members.front();
    for (int m : sp.members) {
      if (s_.fitness[m] > s_.fitness[best]) best = m;
    }
    return best;
  }

  EvolutionState& s_;
  const Config& c_;
  InnovationTracker& tracker_;
  std::vector<Genome>& children_;
};

}  // namespace

void reproduce(EvolutionState& s) {
  if (!s.evaluated) throw std::logic_error("reproduce: the generation is not evaluated");
  const int best = best_genome_index(s.fitness);
  const std::vector<int> counts =
      allot_offspring(species_scores(s, best), s.config.population_size);

  InnovationTracker tracker(s.next_innovation, s.next_node_id);
  std::vector<Genome> children;
  children.reserve(s.config.population_size);
  Breeder breeder(s, tracker, children);
  std::vector<Species> survivors;
  for (std::size_t k = 0; k < s.species.size(); ++k) {
    if (counts[k] == 0) continue;
    Species& sp = s.species[k];
    std::vector<int> ranked = sp.members;
    std::stable_sort(ranked.begin(), ranked.end(),
                     [&](int a, int b) { return s.fitness[a] > s.fitness[b]; });
    breeder.breed_species(k, ranked, counts[k]);
    // The next generation is compared with a random member of this one (the paper's rule).
    Species next = sp;
    next.representative = s.genomes[sp.members[s.rng.below(sp.members.size())]];
    survivors.push_back(std::move(next));
  }

  s.genomes = std::move(children);
  s.fitness.clear();
  s.species = std::move(survivors);
  s.next_innovation = tracker.next_innovation();
  s.next_node_id = tracker.next_node_id();
  ++s.generation;
  s.evaluated = false;
  speciate(s.genomes, s.config, s.threshold, s.species, s.next_species_id);
  s.threshold = adapt_threshold(s.threshold, s.species.size(), s.config);
}

}  // namespace forage::neat
