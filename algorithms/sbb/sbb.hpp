#pragma once
// Symbiotic bid-based GP (paper §2, docs/design.md §4) and its hierarchical form (paper §2.4, docs/design.md §5).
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
#include "neuroevo/champion.hpp"
#include "neuroevo/params.hpp"
#include "neuroevo/point_population.hpp"
#include "neuroevo/settings.hpp"
#include "sbb/policy_tree.hpp"
#include "sbb/variation.hpp"

namespace neuroevo::sbb {

// Every value is declared once, with its key, default, range and doc, in settings() (sbb.cpp).
struct Settings {
  int host_size, host_gap;    // H_size, H_gap
  int point_size, point_gap;  // P_size, P_gap
  int generations;            // t_max per level
  int levels;
  bool stop_when_solved;
  lgp::Shape shape;  // registers, max program size (inputs from the task)
  VariationRates rates;
  // The SBB code family's mechanisms (docs/decisions.md, "the SBB code family"), all off by default.
  PointRules point_rules;  // point_fresh, point_parent, point_removal
  bool points_per_level;   // a fresh point population at the start of every level after the first
  bool unique_bids;        // a new symbiont must bid differently from every other one on the profile states
  int bid_profile_size;    // profile states (start observations of points drawn for the profile)
  double bid_epsilon;      // bids closer than this count as equal
  bool prune;              // remove members that never won a bid (at size ω; from every host at a level's end)
  bool freeze_champion;    // the level's champion joins the frozen hosts when selection removed it
  // Options beyond the paper (docs/decisions.md, "Beyond the paper"), the paper's by default: how the champion is
  // named, and what selection ranks hosts by.
  ChampionChoice champion;
  enum class HostFitness { Shared, Solved } host_fitness;
  int meta_hold;  // a policy tree's route through its meta levels holds this many decisions (0: the episode)
};

// SBB's parameters bound to Settings (Table 2); `default_levels` is 1 for sbb, 2 for hsbb.
SettingsSchema<Settings> settings(int default_levels);

class Sbb final : public Algorithm {
 public:
  // `params`: the resolved parameters `s` was bound from (continue_from compares them).
  Sbb(const Settings& s, Params params) : params_(std::move(params)), s_(s) {}

  void initialize(RunContext& ctx) override;
  GenerationReport run_generation(RunContext& ctx, int generation) override;
  int planned_generations() const override { return s_.generations * s_.levels; }
  bool finished_early() const override { return finished_early_; }
  const Policy& champion() const override { return *champion_; }
  std::vector<std::shared_ptr<const Policy>> population() const override;  // the hosts of the current level
  double champion_fitness() const override { return champion_fitness_; }
  std::vector<Point> training_points() const override { return points_.values(); }
  nlohmann::json save_state() const override;
  void load_state(const nlohmann::json& state, RunContext& ctx) override;
  std::vector<std::pair<std::string, std::string>> artifacts() const override;
  // A finished run can go on with more levels (docs/design.md §5); nothing else may change.
  bool continue_from(const Params& previous) override;
  // `levels`: the levels started so far.
  // `level_champions_frozen`: for each frozen level, whether its champion is among its meta actions.
  nlohmann::json summary_fields() const override;

  // Read access for tests.
  struct Host {
    std::uint64_t id = 0;
    std::vector<std::uint64_t> members;
    std::shared_ptr<const PolicyTree> policy;
    std::shared_ptr<WinLog> wins;  // prune: which members have won a bid (null otherwise)
  };
  const std::vector<Host>& hosts() const { return hosts_; }
  const std::map<std::uint64_t, Symbiont>& symbionts() const { return symbionts_; }
  const PointPopulation& points() const { return points_; }
  const std::vector<std::vector<double>>& profile_states() const { return profile_states_; }  // unique_bids
  const FrozenLevels& frozen() const { return *frozen_; }
  int level() const { return level_; }
  int level_actions() const;

 private:
  void adopt_task(const Task& task);
  void start_level(Rng& rng);
  void freeze_level();
  Host make_host(std::vector<std::uint64_t> members);
  Host make_host(std::uint64_t id, std::vector<std::uint64_t> members);
  // unique_bids: the profile states, a program's bids on them, and a mutation loop until they differ from every
  // symbiont's (at most kUniqueTries mutations).
  void draw_profile_states(const RunContext& ctx);
  std::vector<double> profile_of(const lgp::Program& program) const;
  bool duplicate(const std::vector<double>& profile) const;
  void make_unique(lgp::Program& program, Rng& rng);
  // prune: members that never won a bid leave their host (at least two members and two actions stay).
  void prune_hosts(bool every_host);
  bool is_champion(const Host& h) const { return champion_ && champion_->root().id == h.id; }
  SymbiontPool pool();
  void collect_garbage();

  Params params_;
  Settings s_;
  PointPopulation points_;
  std::map<std::uint64_t, Symbiont> symbionts_;
  std::vector<std::uint64_t> symbiont_ids_;  // keys of symbionts_, in order (the pool for `add`)
  std::vector<Host> hosts_;
  std::map<std::uint64_t, std::vector<double>> profiles_;  // unique_bids: each symbiont's bids on profile_states_
  std::vector<std::vector<double>> profile_states_;
  std::shared_ptr<const FrozenLevels> frozen_ = std::make_shared<FrozenLevels>();
  std::uint64_t next_host_id_ = 1;
  std::uint64_t next_symbiont_id_ = 1;
  int level_ = 0;
  int observation_size_ = 0;
  int num_actions_ = 0;
  bool finished_early_ = false;
  std::shared_ptr<const PolicyTree> champion_;
  double champion_fitness_ = 0.0;
  std::vector<bool> champion_frozen_;  // per frozen level
};

}  // namespace neuroevo::sbb
