#pragma once
// random_search: the baseline. Each generation samples `samples` linear policies (weights ~ N(0, weight_scale²)),
// evaluates them on a fixed sample of `points` start points drawn once from the task's initial routine, and keeps the
// best by mean outcome. The champion is re-evaluated from the cache, never replayed.
#include <memory>
#include <optional>

#include "linear_policy.hpp"
#include "neuroevo/algorithm.hpp"
#include "neuroevo/params.hpp"
#include "neuroevo/point_population.hpp"

namespace neuroevo::random_search {

ParamSchema schema();

class RandomSearch final : public Algorithm {
 public:
  explicit RandomSearch(const Params& p);

  void initialize(RunContext& ctx) override;
  GenerationReport run_generation(RunContext& ctx, int generation) override;
  int planned_generations() const override { return generations_; }
  const Policy& champion() const override { return *champion_; }
  double champion_fitness() const override { return champion_fitness_; }
  nlohmann::json save_state() const override;
  void load_state(const nlohmann::json& state, RunContext& ctx) override;

 private:
  int generations_;
  int samples_;
  int num_points_;
  double scale_;
  PointPopulation points_;
  std::unique_ptr<LinearPolicy> champion_;
  std::uint64_t champion_id_ = 0;
  double champion_fitness_ = 0.0;
};

}  // namespace neuroevo::random_search
