#pragma once
// The algorithm interface: initialise, run one generation, name a champion, save and restore its state.
// An algorithm gets outcomes only through the Evaluator; every random draw of generation g comes from
// Rng::stream(seed, {...g...}), so a resumed run continues exactly as an uninterrupted one.
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "neuroevo/evaluator.hpp"
#include "neuroevo/params.hpp"
#include "neuroevo/policy.hpp"
#include "neuroevo/task.hpp"

namespace neuroevo {

struct RunContext {
  const Task& task;
  Evaluator& evaluator;
  std::uint64_t seed;
};

// One row of generations.csv beyond the runner's own columns. Column names must be the same every generation.
struct GenerationReport {
  double best_fitness = 0.0;
  double mean_fitness = 0.0;
  std::vector<std::pair<std::string, double>> extra;
};

class Algorithm {
 public:
  virtual ~Algorithm() = default;
  virtual void initialize(RunContext& ctx) = 0;
  // Runs generation `generation` (0-based).
  virtual GenerationReport run_generation(RunContext& ctx, int generation) = 0;
  // Generations this configuration runs in all (over all levels).
  virtual int planned_generations() const = 0;
  // True when the algorithm wants to stop before planned_generations (e.g. solved at a level).
  virtual bool finished_early() const { return false; }
  virtual const Policy& champion() const = 0;
  // The policies of the current population (every host, genome, ...), judged on the task's test set after training
  // for the population's generalization figures. Empty for an algorithm without a population.
  virtual std::vector<std::shared_ptr<const Policy>> population() const { return {}; }
  // The evaluator ids under which population() (in the same order) and the champion were evaluated, if the algorithm
  // knows them (empty / nullopt otherwise): the test after training then takes the outcomes the evaluator already
  // holds for them instead of replaying those episodes (Evaluator::judge; the same outcomes).
  virtual std::vector<std::uint64_t> population_ids() const { return {}; }
  virtual std::optional<std::uint64_t> champion_id() const { return std::nullopt; }
  // The start points the population is trained on now (its point population), for the spread columns of
  // generations.csv (Starts::spread). Empty for an algorithm without one.
  virtual std::vector<Point> training_points() const { return {}; }
  virtual double champion_fitness() const = 0;
  virtual nlohmann::json save_state() const = 0;
  virtual void load_state(const nlohmann::json& state, RunContext& ctx) = 0;
  // Called after load_state when the run continues with parameters other than `previous`, those the checkpoint was
  // written with (e.g. more levels for a finished hierarchical run). Returns false to refuse the change; most
  // algorithms allow none.
  virtual bool continue_from(const Params& /*previous*/) { return false; }
  // Extra fields for summary.json (e.g. the champion's size; a hierarchical algorithm's `levels`, 1 otherwise).
  virtual nlohmann::json summary_fields() const { return nlohmann::json::object(); }
  // Optional extra files (e.g. a policy-tree drawing) for the runner to write next to champion.json, as (file name,
  // content) pairs; the runner writes each atomically, as it writes every file.
  virtual std::vector<std::pair<std::string, std::string>> artifacts() const { return {}; }
};

}  // namespace neuroevo
