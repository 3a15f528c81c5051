#pragma once
// Islands (`experiment.islands: K`, host side): one run of K independent populations of the run's algorithm, one after
// another, each for the algorithm's full planned generations, and the run's champion named among the K island
// champions. K islands of G generations cost what one population of K·G generations costs; the option asks whether
// several short searches beat one long one within the same budget (docs/decisions.md, "Beyond the paper").
//
//  - Island 0 runs on the run's own seed, so it is exactly the run without islands; island k > 0 on
//    island_seed(seed, k), a stream of its own. The islands share the run's evaluator (its counts are the run's), and
//    the evaluator's cache is emptied when an island starts, since every island numbers its policies from 1.
//  - Generations k·G … (k+1)·G − 1 of the run are island k's; generations.csv gains an `island` column. An island that
//    ends early (its champion solved the task) ends the run.
//  - The run's champion is named once, after the last island's last generation (until then the champion is the
//    current island's):
//      fitness        the highest champion fitness, each island's own measure (its champion's mean outcome over its
//                     points, for SBB);
//      success_point  the best episode from the task's success point (solved, then fewer decisions, then its outcome
//                     fitness, then the champion fitness);
//      validation     the most of `island_validation_points` starts of the task's initial routine solved (those the
//                     task counts), then the mean outcome on them, then the champion fitness; the starts are the
//                     champion rule's validation starts (champion.hpp), never the test set.
//    The episodes of success_point and validation are counted evaluations.
//  - The final population is every island's final population, one after the other.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "neuroevo/algorithm.hpp"

namespace neuroevo {

enum class IslandChampion { Fitness, SuccessPoint, Validation };

struct IslandSettings {
  int count = 1;
  IslandChampion champion = IslandChampion::Fitness;
  int validation_points = 100;
};

// Island k's seed: the run's own for island 0, else a draw from the stream (seed, "island", k).
std::uint64_t island_seed(std::uint64_t seed, int island);

class Islands final : public Algorithm {
 public:
  using Factory = std::function<std::unique_ptr<Algorithm>()>;
  // `make` builds one island's algorithm (the run's algorithm with the run's parameters).
  Islands(const IslandSettings& s, Factory make);

  void initialize(RunContext& ctx) override;
  GenerationReport run_generation(RunContext& ctx, int generation) override;
  int planned_generations() const override { return s_.count * per_island_; }
  bool finished_early() const override { return finished_early_; }
  const Policy& champion() const override { return champion_island().champion(); }
  std::vector<std::shared_ptr<const Policy>> population() const override;
  std::vector<std::uint64_t> population_ids() const override;
  std::optional<std::uint64_t> champion_id() const override;
  std::vector<Point> training_points() const override { return islands_.back()->training_points(); }
  double champion_fitness() const override { return champion_island().champion_fitness(); }
  nlohmann::json save_state() const override;
  void load_state(const nlohmann::json& state, RunContext& ctx) override;
  // `islands` and `champion_island` beside the champion's island's own fields.
  nlohmann::json summary_fields() const override;
  std::vector<std::pair<std::string, std::string>> artifacts() const override { return champion_island().artifacts(); }

  // Read access for tests: the islands started so far, and the champion's island once it is named.
  const std::vector<std::unique_ptr<Algorithm>>& islands() const { return islands_; }
  std::optional<std::size_t> chosen() const { return chosen_; }

 private:
  const Algorithm& champion_island() const { return *islands_.at(chosen_.value_or(islands_.size() - 1)); }
  RunContext island_context(const RunContext& ctx, std::size_t k) const;
  void start_island(RunContext& ctx);
  void name_champion(RunContext& ctx);

  IslandSettings s_;
  Factory make_;
  int per_island_ = 0;
  std::vector<std::unique_ptr<Algorithm>> islands_;
  std::optional<std::size_t> chosen_;
  bool evaluated_ = false;  // the champions played episodes under the ids islands.cpp reserves
  bool finished_early_ = false;
};

}  // namespace neuroevo
