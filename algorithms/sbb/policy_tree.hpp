#pragma once
// Policy trees (paper §2.4, docs/design.md §5). A Node is a host: a set of symbionts, each ⟨action, program⟩. At level
// 0 an action is atomic (a task action); at level l > 0 it is the index of a host of the frozen level l − 1 (a meta
// action). Evaluation is top-down at every decision: the node's highest bid wins; a meta action hands the same
// decision to the referenced lower host, until an atomic action is reached.
//
// `meta_hold` (not the paper's; docs/decisions.md "Beyond the paper"): a route through the meta levels, once chosen,
// holds for that many decisions of an episode, so the level-0 host it reached takes them all. 1 (the default) chooses
// the route at every decision, as the paper does; 0 holds it for the whole episode, which makes the levels above 0 a
// router that hands each start to one level-0 host. The route is per episode: a new trial chooses it afresh.
#include <atomic>
#include <memory>
#include <string>
#include <vector>

#include "linear_gp/program.hpp"
#include "neuroevo/policy.hpp"

namespace neuroevo::sbb {

struct Symbiont {
  std::uint64_t id = 0;
  int action = 0;
  lgp::Program program;
};

struct Node {
  std::uint64_t id = 0;           // the host's id
  std::vector<Symbiont> members;  // in the host's order (ties go to the first)
};

// Frozen levels 0 … L−1; level l's hosts are the actions of level l + 1.
using FrozenLevels = std::vector<std::vector<Node>>;

nlohmann::json node_to_json(const Node& node);
// Throws UsageError when an action is outside [0, num_actions) or the host has fewer than two symbionts.
Node node_from_json(const nlohmann::json& j, int registers, int num_actions);
nlohmann::json levels_to_json(const FrozenLevels& levels);
// Level 0's actions are the task's `num_actions`; level l's are the hosts of level l − 1.
FrozenLevels levels_from_json(const nlohmann::json& j, int registers, int num_actions);

// Which members of a host have won a bid at its root (SCM's team::_active), marked by PolicyTree::act while
// `recording` is on: SBB turns it on for its training evaluations only, so test episodes never count. Marks from
// several threads are a set union, the same at any thread count.
class WinLog {
 public:
  explicit WinLog(std::size_t members) : won_(members) {}
  void mark(std::size_t member) { won_[member].store(1, std::memory_order_relaxed); }
  bool won(std::size_t member) const { return won_[member].load(std::memory_order_relaxed) != 0; }
  std::size_t size() const { return won_.size(); }
  std::atomic<bool> recording{false};

 private:
  std::vector<std::atomic<std::uint8_t>> won_;
};

class PolicyTree final : public StatelessPolicy {
 public:
  PolicyTree(std::shared_ptr<const FrozenLevels> below, Node root, int observation_size, int num_actions,
             std::shared_ptr<WinLog> wins = nullptr, int meta_hold = 1);

  std::string kind() const override { return "sbb_policy_tree"; }
  int observation_size() const override { return observation_size_; }
  int action_count() const override { return num_actions_; }
  void act(const Observations& obs, std::span<const std::uint8_t> active, std::span<int> actions) const override;
  // The stateless controller, or with meta_hold ≠ 1 above level 0 one that keeps each episode's route.
  std::unique_ptr<Controller> controller(int lanes) const override;
  // "meta_hold" is written only when it is not 1, so a paper champion's file is as it always was.
  nlohmann::json to_json() const override;
  // Throws UsageError (or a JSON error) on malformed input.
  static PolicyTree load(const nlohmann::json& j);

  // Graphviz DOT of the tree reachable from the root, like the paper's Figure 3.
  std::string to_dot() const;

  int level() const { return static_cast<int>(below_->size()); }
  int meta_hold() const { return hold_; }
  const Node& root() const { return root_; }
  const FrozenLevels& below() const { return *below_; }
  // The atomic action of one observation, and the hosts visited on the way (root first), for tests and tracing;
  // `meta`: the meta action chosen at each level above 0 (root first), the index of the next host in its level.
  int decide(std::span<const double> observation, std::vector<std::uint64_t>* path = nullptr,
             std::vector<int>* meta = nullptr) const;
  // For a tree of levels 0 … L: "level{L−1}_host" … "level0_host", the index of the host that decides at that level
  // (champion.dot's node h{l}_{index}). A one-level tree has none. `trace` names the route the tree chooses on that
  // observation afresh; with meta_hold ≠ 1 the route an episode holds is its controller's (HeldRoutes::trace).
  std::vector<std::string> trace_names() const override;
  void trace(std::span<const double> observation, std::span<double> out) const override;

 private:
  class HeldRoutes;
  // The level-0 host an observation is routed to, the meta action chosen at each level above 0 (root first, as in
  // `decide`) and the hosts visited before it; `root_winner`: the root's winning member.
  const Node& route(std::span<const double> observation, std::vector<std::uint64_t>* path, std::vector<int>* meta,
                    std::size_t* root_winner) const;
  void decide_lanes(const Node& node, int level, const Observations& obs, std::span<const int> lanes,
                    std::span<int> actions, lgp::Scratch& scratch) const;
  std::shared_ptr<const FrozenLevels> below_;
  Node root_;
  int observation_size_;
  int num_actions_;
  std::shared_ptr<WinLog> wins_;
  int hold_ = 1;
};

}  // namespace neuroevo::sbb
