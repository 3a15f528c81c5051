#pragma once
// NEAT (Stanley & Miikkulainen 2002) as in the C++ distribution 1.2.1, with the paper's Table 3 parameters and
// the point population of SBB (docs/design.md §6): each genome's fitness is its mean outcome G over the current points
// (the paper's Σ_k G divided by P_size, which changes no selection).
//
// One generation: breed the next population from the evaluated one (explicit fitness sharing, stagnation, survival
// threshold, offspring allocation, champion copies, mutate-only and mating paths), speciate the offspring, replace
// P_gap points, evaluate every genome on every point.
#include <memory>
#include <vector>

#include <optional>
#include <utility>

#include "neat/genome.hpp"
#include "neat/neat_policy.hpp"
#include "neuroevo/algorithm.hpp"
#include "neuroevo/champion.hpp"
#include "neuroevo/point_population.hpp"
#include "neuroevo/settings.hpp"

namespace neuroevo::neat {

// Every value is declared once, with its key, default, range and doc, in settings() (neat.cpp).
struct Settings {
  int generations;
  int population;
  int point_size, point_gap;
  double survival_threshold;
  double compatibility_threshold;
  CompatibilitySettings compatibility;
  MutationSettings mutation;
  double p_weights, p_toggle, p_reenable, p_add_node, p_add_link;
  double p_mate_only, p_mutate_only, p_interspecies, p_mate_multipoint;
  int dropoff_age;
  double bias;
  bool stop_when_solved;
  bool fresh_points = false;
  PointRules point_rules;   // point_fresh, point_parent, point_removal (the SBB code family's point rules)
  ChampionChoice champion;  // how the champion is named (neuroevo/champion.hpp)
};

// NEAT's parameters bound to Settings (Table 3).
SettingsSchema<Settings> settings();

struct Organism {
  std::uint64_t id = 0;
  std::shared_ptr<const NeatPolicy> policy;  // the genome and its network
  double fitness = 0.0;
  int species = 0;
  const Genome& genome() const { return policy->genome(); }
};

struct Species {
  int id = 0;
  int age = 0;
  int age_of_last_improvement = 0;
  double max_fitness_ever = 0.0;
  Genome representative;  // the best member of the last evaluated generation
  bool checked = false;   // its champion went through the task's goal test and the species has not improved since
  bool novel = false;     // founded by offspring during breeding; does not age in that generation
};

// Offspring per species of an evaluated population (NEAT 1.2.1 Population::epoch), in the order of `species`; sums
// to `population_size`. With `population_stagnant` (no new best for dropoff_age + 5 generations) only the two best
// species reproduce, half the population each: `stagnation` names them.
struct Allocation {
  std::vector<int> offspring;
  std::optional<std::pair<std::size_t, std::size_t>> stagnation;
};
Allocation allocate_offspring(const std::vector<Organism>& population, const std::vector<Species>& species,
                              int population_size, int dropoff_age, bool population_stagnant);

class Neat final : public Algorithm {
 public:
  explicit Neat(const Settings& s) : s_(s) {}

  void initialize(RunContext& ctx) override;
  GenerationReport run_generation(RunContext& ctx, int generation) override;
  int planned_generations() const override { return s_.generations; }
  const Policy& champion() const override { return *champion_; }
  std::vector<std::shared_ptr<const Policy>> population() const override;  // every genome
  std::vector<std::uint64_t> population_ids() const override;
  std::optional<std::uint64_t> champion_id() const override { return champion_id_; }
  double champion_fitness() const override { return champion_fitness_; }
  std::vector<Point> training_points() const override { return points_.values(); }
  nlohmann::json save_state() const override;
  void load_state(const nlohmann::json& state, RunContext& ctx) override;
  std::vector<std::pair<std::string, std::string>> artifacts() const override;
  bool finished_early() const override { return solved_; }
  nlohmann::json summary_fields() const override;

  const std::vector<Organism>& organisms() const { return population_; }
  const std::vector<Species>& species() const { return species_; }

 private:
  void breed(Rng& rng);
  void mutate(Genome& g, Rng& rng);
  int speciate(const Genome& g);
  std::size_t goal_candidate();
  // Every genome on the points (sets its fitness), and every genome on `points` (the cache then keeps only the
  // training points' outcomes).
  OutcomeTable evaluate(RunContext& ctx);
  OutcomeTable evaluate(RunContext& ctx, std::span<const IdentifiedPoint> points);

  Settings s_;
  PointPopulation points_;
  std::vector<Organism> population_;
  std::vector<Species> species_;
  InnovationTracker tracker_{1, 1};
  std::uint64_t next_id_ = 1;
  int next_species_ = 1;
  double highest_fitness_ = 0.0;
  int highest_last_changed_ = 0;
  std::shared_ptr<const NeatPolicy> champion_;
  std::optional<std::uint64_t> champion_id_;  // the champion's evaluator id (unknown after load_state)
  double champion_fitness_ = 0.0;
  bool solved_ = false;    // stop_when_solved: a genome solved the task's success point
  bool breeding_ = false;  // inside breed(): a species founded now is novel
};

}  // namespace neuroevo::neat
