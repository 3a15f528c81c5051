#pragma once
// Symbiotic bid-based GP (paper §2, SPEC §4) and its hierarchical form (paper §2.4, SPEC §5).
//
// Three populations: points (start states, from the task's routines), hosts (sets of 2…ω symbiont references) and
// symbionts (⟨action, linear program⟩, no fitness of their own). Each generation (breeder model):
//   1. replace P_gap points;  2. breed H_gap child hosts from the survivors;  3. evaluate every (host, point) pair
//   not cached;  4. shared fitness (Eq. 1);  5. remove the H_gap worst hosts and every symbiont no host references.
// With `levels: N` the host population of a finished level (t_max generations) is frozen and becomes the action
// set of the next level: a level-(l+1) symbiont's action is the index of a level-l host.
#include <map>
#include <memory>

#include "neuroevo/algorithm.hpp"
#include "neuroevo/params.hpp"
#include "neuroevo/point_population.hpp"
#include "policy_tree.hpp"
#include "variation.hpp"

namespace neuroevo::sbb {

ParamSchema schema(int default_levels);

struct Settings {
  int host_size = 120, host_gap = 60;    // H_size, H_gap
  int point_size = 120, point_gap = 20;  // P_size, P_gap
  int generations = 1000;                // t_max per level
  int levels = 1;
  bool stop_when_solved = false;
  lgp::Shape shape;  // registers, max program size (inputs from the task)
  VariationRates rates;
  static Settings from(const Params& p);
};

class Sbb final : public Algorithm {
 public:
  explicit Sbb(const Params& p) : params_(p), s_(Settings::from(p)) {}

  void initialize(RunContext& ctx) override;
  GenerationReport run_generation(RunContext& ctx, int generation) override;
  int planned_generations() const override { return s_.generations * s_.levels; }
  int levels() const override { return level_ + 1; }
  bool finished_early() const override { return finished_early_; }
  const Policy& champion() const override { return *champion_; }
  double champion_fitness() const override { return champion_fitness_; }
  nlohmann::json save_state() const override;
  void load_state(const nlohmann::json& state, RunContext& ctx) override;
  void write_artifacts(const std::filesystem::path& out_dir) const override;
  // A finished run can go on with more levels (SPEC §5); nothing else may change.
  bool continue_from(const Params& previous) override;

  // Read access for tests.
  struct Host {
    std::uint64_t id = 0;
    std::vector<std::uint64_t> members;
    std::shared_ptr<const PolicyTree> policy;
  };
  const std::vector<Host>& hosts() const { return hosts_; }
  const std::map<std::uint64_t, Symbiont>& symbionts() const { return symbionts_; }
  const PointPopulation& points() const { return points_; }
  const FrozenLevels& frozen() const { return *frozen_; }
  int level() const { return level_; }
  int level_actions() const;

 private:
  void adopt_task(const Task& task);
  void start_level(Rng& rng);
  void freeze_level();
  Host make_host(std::vector<std::uint64_t> members);
  SymbiontPool pool();
  void collect_garbage();

  Params params_;
  Settings s_;
  PointPopulation points_;
  std::map<std::uint64_t, Symbiont> symbionts_;
  std::vector<std::uint64_t> symbiont_ids_;  // keys of symbionts_, in order (the pool for `add`)
  std::vector<Host> hosts_;
  std::shared_ptr<const FrozenLevels> frozen_ = std::make_shared<FrozenLevels>();
  std::uint64_t next_host_id_ = 1;
  std::uint64_t next_symbiont_id_ = 1;
  int level_ = 0;
  int observation_size_ = 0;
  int num_actions_ = 0;
  bool finished_early_ = false;
  std::shared_ptr<const PolicyTree> champion_;
  double champion_fitness_ = 0.0;
};

}  // namespace neuroevo::sbb
