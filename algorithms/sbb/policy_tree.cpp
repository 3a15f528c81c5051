#include "sbb/policy_tree.hpp"

#include <algorithm>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

#include <fmt/format.h>

#include "neuroevo/errors.hpp"
#include "neuroevo/json_int.hpp"

namespace neuroevo::sbb {

PolicyTree::PolicyTree(std::shared_ptr<const FrozenLevels> below, Node root, int observation_size, int num_actions,
                       std::shared_ptr<WinLog> wins, int meta_hold)
    : below_(std::move(below)),
      root_(std::move(root)),
      observation_size_(observation_size),
      num_actions_(num_actions),
      wins_(std::move(wins)),
      hold_(meta_hold) {
  if (wins_ && wins_->size() != root_.members.size()) throw std::logic_error("PolicyTree: a win log of another size");
  if (hold_ < 0) throw UsageError(fmt::format("policy tree: meta_hold {} is below 0", hold_));
}

// Each lane's route through the meta levels, chosen at its episode's first decision and again every `hold`
// decisions (never again with 0); the level-0 host it reached takes the lane's decisions in between. The routes are
// chosen by PolicyTree::route, the scalar path `decide` and `trace` take, so a trace names the host that decided.
class PolicyTree::HeldRoutes final : public Controller {
 public:
  HeldRoutes(const PolicyTree& tree, int lanes)
      : tree_(tree),
        leaf_(static_cast<std::size_t>(lanes), nullptr),
        meta_(static_cast<std::size_t>(lanes)),
        since_(static_cast<std::size_t>(lanes), 0) {}

  void act(const Observations& obs, std::span<const std::uint8_t> active, ActionBatch& actions) override {
    std::vector<double> row(static_cast<std::size_t>(obs.cols()));
    const bool record = tree_.wins_ && tree_.wins_->recording.load(std::memory_order_relaxed);
    // The lanes of each level-0 host, hosts in the order their first lane comes.
    std::vector<std::pair<const Node*, std::vector<int>>> groups;
    for (std::size_t i = 0; i < active.size(); ++i) {
      if (active[i] == 0) continue;
      if (leaf_[i] == nullptr || (tree_.hold_ > 0 && since_[i] == tree_.hold_)) {
        for (std::size_t j = 0; j < row.size(); ++j)
          row[j] = obs(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j));
        meta_[i].clear();
        std::size_t winner = 0;
        leaf_[i] = &tree_.route(row, nullptr, &meta_[i], &winner);
        if (record) tree_.wins_->mark(winner);
        since_[i] = 0;
      }
      ++since_[i];
      auto g = std::find_if(groups.begin(), groups.end(), [&](const auto& e) { return e.first == leaf_[i]; });
      if (g == groups.end()) g = groups.insert(groups.end(), {leaf_[i], {}});
      g->second.push_back(static_cast<int>(i));
    }
    thread_local lgp::Scratch scratch;
    for (const auto& [leaf, lanes] : groups) tree_.decide_lanes(*leaf, 0, obs, lanes, actions.index, scratch);
  }

  void flush(std::span<const std::uint8_t> lanes) override {
    for (std::size_t i = 0; i < lanes.size(); ++i)
      if (lanes[i] != 0) leaf_[i] = nullptr;
  }

  bool trace(int lane, std::span<double> out) const override {
    const auto& meta = meta_[static_cast<std::size_t>(lane)];
    for (std::size_t l = 0; l < meta.size() && l < out.size(); ++l) out[l] = meta[l];
    return true;
  }

 private:
  const PolicyTree& tree_;
  std::vector<const Node*> leaf_;       // the level-0 host of each lane's route (null: choose one)
  std::vector<std::vector<int>> meta_;  // the route's meta actions, root first
  std::vector<int> since_;              // decisions taken on the route
};

std::unique_ptr<Controller> PolicyTree::controller(int lanes) const {
  if (hold_ == 1 || level() == 0) return StatelessPolicy::controller(lanes);
  return std::make_unique<HeldRoutes>(*this, lanes);
}

void PolicyTree::act(const Observations& obs, std::span<const std::uint8_t> active, std::span<int> actions) const {
  std::vector<int> lanes;
  lanes.reserve(active.size());
  for (std::size_t i = 0; i < active.size(); ++i)
    if (active[i] != 0) lanes.push_back(static_cast<int>(i));
  thread_local lgp::Scratch scratch;
  decide_lanes(root_, level(), obs, lanes, actions, scratch);
}

void PolicyTree::decide_lanes(const Node& node, int level, const Observations& obs, std::span<const int> lanes,
                              std::span<int> actions, lgp::Scratch& scratch) const {
  if (lanes.empty()) return;
  const std::size_t n = lanes.size();
  // The bids' buffers are the thread's (a lower level reuses them once this one has routed its lanes). The winner's
  // index is kept as a double beside the best bid, so that the comparison loop is one of equal-width lanes.
  thread_local std::vector<double> best, bid, winner;
  best.resize(n);
  bid.resize(n);
  winner.assign(n, 0.0);
  lgp::gather(obs, lanes, scratch);
  for (std::size_t m = 0; m < node.members.size(); ++m) {
    lgp::execute_gathered(node.members[m].program, scratch,
                          m == 0 ? std::span<double>(best.data(), n) : std::span<double>(bid.data(), n));
    if (m == 0) continue;
    const auto index = static_cast<double>(m);
    for (std::size_t i = 0; i < n; ++i) {
      // strictly higher: ties go to the first symbiont in the host's order
      const bool higher = bid[i] > best[i];
      best[i] = higher ? bid[i] : best[i];
      winner[i] = higher ? index : winner[i];
    }
  }
  if (wins_ && &node == &root_ && wins_->recording.load(std::memory_order_relaxed))
    for (std::size_t i = 0; i < n; ++i) wins_->mark(static_cast<std::size_t>(winner[i]));
  auto action_of = [&](std::size_t i) { return node.members[static_cast<std::size_t>(winner[i])].action; };
  if (level == 0) {
    for (std::size_t i = 0; i < n; ++i) actions[static_cast<std::size_t>(lanes[i])] = action_of(i);
    return;
  }
  // Meta actions: each lower host decides for the lanes routed to it, lower hosts in index order, lanes in order.
  std::vector<int> hosts(n);
  for (std::size_t i = 0; i < n; ++i) hosts[i] = action_of(i);
  std::vector<int> distinct = hosts;
  std::sort(distinct.begin(), distinct.end());
  distinct.erase(std::unique(distinct.begin(), distinct.end()), distinct.end());
  std::vector<int> group;
  const auto& lower = (*below_)[static_cast<std::size_t>(level - 1)];
  for (const int host : distinct) {
    group.clear();
    for (std::size_t i = 0; i < n; ++i)
      if (hosts[i] == host) group.push_back(lanes[i]);
    decide_lanes(lower[static_cast<std::size_t>(host)], level - 1, obs, group, actions, scratch);
  }
}

namespace {

// The winning member of a host on one observation (ties go to the first).
std::size_t winner_of(const Node& node, std::span<const double> observation) {
  std::size_t winner = 0;
  double best = 0.0;
  for (std::size_t m = 0; m < node.members.size(); ++m) {
    const double r0 = lgp::execute(node.members[m].program, observation);
    if (m == 0 || r0 > best) {
      best = r0;
      winner = m;
    }
  }
  return winner;
}

}  // namespace

const Node& PolicyTree::route(std::span<const double> observation, std::vector<std::uint64_t>* path,
                              std::vector<int>* meta, std::size_t* root_winner) const {
  const Node* node = &root_;
  for (int l = level(); l > 0; --l) {
    if (path != nullptr) path->push_back(node->id);
    const std::size_t winner = winner_of(*node, observation);
    if (root_winner != nullptr && l == level()) *root_winner = winner;
    const int action = node->members[winner].action;
    if (meta != nullptr) meta->push_back(action);
    node = &(*below_)[static_cast<std::size_t>(l - 1)][static_cast<std::size_t>(action)];
  }
  return *node;
}

int PolicyTree::decide(std::span<const double> observation, std::vector<std::uint64_t>* path,
                       std::vector<int>* meta) const {
  const Node& leaf = route(observation, path, meta, nullptr);
  if (path != nullptr) path->push_back(leaf.id);
  return leaf.members[winner_of(leaf, observation)].action;
}

std::vector<std::string> PolicyTree::trace_names() const {
  std::vector<std::string> names;
  for (int l = level() - 1; l >= 0; --l) names.push_back(fmt::format("level{}_host", l));
  return names;
}

void PolicyTree::trace(std::span<const double> observation, std::span<double> out) const {
  std::vector<int> meta;
  decide(observation, nullptr, &meta);
  for (std::size_t i = 0; i < meta.size() && i < out.size(); ++i) out[i] = meta[i];
}

nlohmann::json node_to_json(const Node& node) {
  nlohmann::json members = nlohmann::json::array();
  for (const auto& s : node.members)
    members.push_back({{"id", s.id}, {"action", s.action}, {"program", s.program.to_json()}});
  return {{"id", node.id}, {"symbionts", members}};
}

Node node_from_json(const nlohmann::json& j, int registers, int num_actions) {
  Node node;
  node.id = json_int<std::uint64_t>(j.at("id"));
  for (const auto& s : j.at("symbionts")) {
    if (!s.at("action").is_number_integer()) throw UsageError(fmt::format("policy tree: host {}: bad action", node.id));
    const auto action64 = json_int<std::int64_t>(s.at("action"));
    const int action = action64 < 0 || action64 > num_actions ? -1 : static_cast<int>(action64);
    if (action < 0 || action >= num_actions)
      throw UsageError(fmt::format("policy tree: host {} has a symbiont with action {} outside [0, {})", node.id,
                                   action, num_actions));
    node.members.push_back(
        {json_int<std::uint64_t>(s.at("id")), action, lgp::Program::from_json(s.at("program"), registers)});
  }
  if (node.members.size() < 2)
    throw UsageError(fmt::format("policy tree: host {} has fewer than 2 symbionts", node.id));
  return node;
}

nlohmann::json levels_to_json(const FrozenLevels& levels) {
  nlohmann::json j = nlohmann::json::array();
  for (const auto& level : levels) {
    nlohmann::json hosts = nlohmann::json::array();
    for (const auto& h : level) hosts.push_back(node_to_json(h));
    j.push_back(hosts);
  }
  return j;
}

FrozenLevels levels_from_json(const nlohmann::json& j, int registers, int num_actions) {
  FrozenLevels levels;
  int level_actions = num_actions;
  for (const auto& level : j) {
    std::vector<Node> hosts;
    for (const auto& h : level) hosts.push_back(node_from_json(h, registers, level_actions));
    level_actions = static_cast<int>(hosts.size());
    levels.push_back(std::move(hosts));
  }
  return levels;
}

nlohmann::json PolicyTree::to_json() const {
  nlohmann::json j{{"kind", kind()},
                   {"observation_size", observation_size_},
                   {"num_actions", num_actions_},
                   {"registers", root_.members.front().program.registers()},
                   {"levels", levels_to_json(*below_)},
                   {"root", node_to_json(root_)}};
  if (hold_ != 1) j["meta_hold"] = hold_;
  return j;
}

PolicyTree PolicyTree::load(const nlohmann::json& j) {
  const int obs = json_int<int>(j.at("observation_size"));
  const int actions = json_int<int>(j.at("num_actions"));
  const int registers = json_int<int>(j.at("registers"));
  if (obs < 1 || actions < 2 || registers < 1 || registers > 255)
    throw UsageError("policy tree: observation_size, num_actions or registers out of range");
  auto below = std::make_shared<FrozenLevels>(levels_from_json(j.at("levels"), registers, actions));
  const int root_actions = below->empty() ? actions : static_cast<int>(below->back().size());
  Node root = node_from_json(j.at("root"), registers, root_actions);
  const int hold = j.contains("meta_hold") ? json_int<int>(j.at("meta_hold")) : 1;
  return PolicyTree(std::move(below), std::move(root), obs, actions, nullptr, hold);
}

std::string PolicyTree::to_dot() const {
  // Hosts are boxes, each symbiont an ellipse labelled with its action; arcs go host → symbiont → lower host.
  std::ostringstream dot;
  dot << "digraph policy_tree {\n  rankdir=TB;\n  node [fontname=\"Helvetica\"];\n";
  std::set<std::pair<int, std::size_t>> drawn;
  std::vector<std::tuple<int, const Node*, std::size_t>> todo{{level(), &root_, 0}};
  while (!todo.empty()) {
    auto [l, node, index] = todo.back();
    todo.pop_back();
    if (!drawn.insert({l, l == level() ? std::size_t{0} : index}).second) continue;
    const std::string hname = l == level() ? "root" : fmt::format("h{}_{}", l, index);
    dot << fmt::format("  {} [shape=box, style=bold, label=\"level {} host {}\\n{} symbionts\"];\n", hname, l, node->id,
                       node->members.size());
    for (std::size_t m = 0; m < node->members.size(); ++m) {
      const auto& s = node->members[m];
      const std::string sname = fmt::format("{}_s{}", hname, m);
      const std::string label = l == 0 ? fmt::format("a = {}", s.action) : fmt::format("meta {}", s.action);
      dot << fmt::format("  {} [shape=ellipse, label=\"symbiont {}\\n{}\\n{} / {} instr.\"];\n", sname, s.id, label,
                         s.program.effective().size(), s.program.code().size());
      dot << fmt::format("  {} -> {};\n", hname, sname);
      if (l > 0) {
        const auto target = static_cast<std::size_t>(s.action);
        dot << fmt::format("  {} -> h{}_{};\n", sname, l - 1, target);
        todo.emplace_back(l - 1, &(*below_)[static_cast<std::size_t>(l - 1)][target], target);
      }
    }
  }
  dot << "}\n";
  return dot.str();
}

}  // namespace neuroevo::sbb
