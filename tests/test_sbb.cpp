// SBB and hierarchical SBB (docs/design.md §4–5): Eq. 1, evaluation counts at the paper's sizes, population invariants,
// the variation loops' probabilities, policy trees and frozen levels.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "neuroevo/errors.hpp"
#include "neuroevo/registry.hpp"
#include "neuroevo/trajectory.hpp"
#include "sbb/sbb.hpp"
#include "sbb/shared_fitness.hpp"
#include "support/cli.hpp"
#include "support/registry.hpp"

using namespace neuroevo;
using namespace neuroevo::sbb;

namespace {

std::unique_ptr<Task> swingup(int max_steps) {
  return test::make_task("acrobot_swingup", {{"max_steps", {std::to_string(max_steps), "test"}}});
}

int default_levels(const std::string& name) {
  return name == "hsbb" ? 2 : 1;
}

Params sbb_params(const GivenValues& given, const std::string& name = "sbb") {
  return settings(default_levels(name)).params().resolve(given, name);
}

Sbb sbb_from(const Params& p, const std::string& name = "sbb") {
  return Sbb(settings(default_levels(name)).bind(p), p);
}

Sbb make_sbb(const GivenValues& given, const std::string& name = "sbb") {
  return sbb_from(sbb_params(given, name), name);
}

// A pool over a fixed set of symbionts with the given actions (programs are irrelevant here).
struct TestPool {
  std::vector<std::uint64_t> ids;
  std::map<std::uint64_t, int> actions;
  std::map<std::uint64_t, lgp::Program> programs;
  std::uint64_t next = 1000;
  SymbiontPool pool() {
    SymbiontPool p;
    p.ids = [this]() -> const std::vector<std::uint64_t>& { return ids; };
    p.action_of = [this](std::uint64_t id) { return actions.at(id); };
    p.program_of = [this](std::uint64_t id) -> const lgp::Program& { return programs.at(id); };
    p.clone = [this](std::uint64_t, lgp::Program prog, int action) {
      const auto id = next++;
      actions[id] = action;
      programs[id] = std::move(prog);
      return id;
    };
    return p;
  }
  TestPool(int n, int num_actions) {
    Rng rng(1);
    for (int i = 1; i <= n; ++i) {
      const auto id = static_cast<std::uint64_t>(i);
      ids.push_back(id);
      actions[id] = i % num_actions;
      programs[id] = lgp::Program::random({8, 4, 10}, rng);
    }
  }
};

}  // namespace

TEST(SharedFitness, EquationOneOnAHandComputedTable) {
  // G = [[1, 0, 0], [1, 0.5, 0], [0, 0.5, 0]]: column sums 2, 1, 0 (the last point counts for nobody).
  OutcomeTable t{3, 3, {}};
  for (double g : {1.0, 0.0, 0.0, 1.0, 0.5, 0.0, 0.0, 0.5, 0.0}) t.outcomes.push_back({g, false, 1});
  const auto s = shared_fitness(t);
  ASSERT_EQ(s.size(), 3u);
  EXPECT_DOUBLE_EQ(s[0], 0.125);          // (1/2)³
  EXPECT_DOUBLE_EQ(s[1], 0.125 + 0.125);  // (1/2)³ + (0.5/1)³
  EXPECT_DOUBLE_EQ(s[2], 0.125);          // (0.5/1)³
}

TEST(SharedFitness, SolvedShareRanksTheGeneralistAboveTheBestScorer) {
  // Solved outcomes: host 0 solves points 0 and 1, host 1 point 0, host 2 point 2 (alone), host 3 nothing but scores
  // highest on Eq. 1's terms.
  OutcomeTable t{4, 3, {}};
  t.outcomes = {{0.6, true, 1},  {0.6, true, 1},  {0.0, false, 1},   // 0
                {0.6, true, 1},  {0.0, false, 1}, {0.0, false, 1},   // 1
                {0.0, false, 1}, {0.0, false, 1}, {0.5, true, 1},    // 2
                {0.9, false, 1}, {0.9, false, 1}, {0.5, false, 1}};  // 3
  const auto c = solved_share(t);
  ASSERT_EQ(c.size(), 4u);
  EXPECT_DOUBLE_EQ(c[0], 0.5 + 1.0);  // point 0 has two solvers, point 1 one
  EXPECT_DOUBLE_EQ(c[1], 0.5);
  EXPECT_DOUBLE_EQ(c[2], 1.0);
  EXPECT_DOUBLE_EQ(c[3], 0.0);
  const auto shared = shared_fitness(t);
  EXPECT_GT(shared[3], shared[0]);  // Eq. 1 keeps host 3 before host 0 …
  EXPECT_EQ(removal_order(t, shared, false).back(), 3u);
  // … the solved share removes it first, then host 1, host 2, and keeps host 0.
  EXPECT_EQ(removal_order(t, shared, true), (std::vector<std::size_t>{3, 1, 2, 0}));
  // Equal shares: Eq. 1 decides, then the candidates' order.
  OutcomeTable none{3, 1, {{0.2, false, 1}, {0.1, false, 1}, {0.2, false, 1}}};
  EXPECT_EQ(removal_order(none, shared_fitness(none), true), (std::vector<std::size_t>{1, 0, 2}));
}

TEST(Sbb, PaperSizesComputeExactly8400OutcomesPerGeneration) {
  const auto task = swingup(20);  // short episodes: the counts do not depend on episode length
  Evaluator ev(*task, 2);
  RunContext ctx{*task, ev, 7};
  Sbb sbb = make_sbb({});
  sbb.initialize(ctx);
  EXPECT_EQ(sbb.hosts().size(), 60u);  // H_size − H_gap survive between generations
  sbb.run_generation(ctx, 0);
  EXPECT_EQ(ev.counts().evaluations, 120u * 120u);  // the first generation's full table
  for (int g = 1; g <= 3; ++g) {
    const auto before = ev.counts();
    sbb.run_generation(ctx, g);
    EXPECT_EQ(ev.counts().evaluations - before.evaluations, 60u * 120u + 60u * 20u);  // H_gap·P_size + (H−H_gap)·P_gap
    // Swing-up copies (p_pf = 0.5) share one episode per host, so far fewer episodes are simulated.
    EXPECT_LT(ev.counts().episodes - before.episodes, 8400u * 3u / 4u);
    EXPECT_EQ(sbb.hosts().size(), 60u);
    EXPECT_EQ(sbb.points().size(), 120u);
  }
}

TEST(Sbb, PopulationInvariantsHoldEveryGeneration) {
  const auto task = swingup(30);
  Evaluator ev(*task, 2);
  RunContext ctx{*task, ev, 11};
  Sbb sbb = make_sbb({{"host_population", {"40", "t"}},
                      {"host_gap", {"20", "t"}},
                      {"point_population", {"30", "t"}},
                      {"point_gap", {"6", "t"}}});
  sbb.initialize(ctx);
  for (int g = 0; g < 25; ++g) {
    std::map<std::uint64_t, nlohmann::json> before;
    for (const auto& h : sbb.hosts()) before[h.id] = h.policy->to_json();
    std::set<std::uint64_t> old_symbionts;
    for (const auto& [id, s] : sbb.symbionts()) old_symbionts.insert(id);
    sbb.run_generation(ctx, g);

    std::set<std::uint64_t> referenced;
    for (const auto& h : sbb.hosts()) {
      ASSERT_GE(h.members.size(), 2u);
      ASSERT_LE(h.members.size(), 10u);
      std::set<int> actions;
      for (auto id : h.members) {
        ASSERT_TRUE(sbb.symbionts().contains(id)) << "host " << h.id << " references a deleted symbiont";
        actions.insert(sbb.symbionts().at(id).action);
        referenced.insert(id);
      }
      ASSERT_GE(actions.size(), 2u) << "host " << h.id;
      if (auto it = before.find(h.id); it != before.end()) {
        ASSERT_EQ(h.policy->to_json(), it->second) << "surviving host " << h.id << " changed";
      } else {
        continue;  // a new host
      }
      for (auto id : h.members) ASSERT_TRUE(old_symbionts.contains(id)) << "new symbiont in an old host";
    }
    ASSERT_EQ(referenced.size(), sbb.symbionts().size()) << "unreferenced symbionts survived";
  }
}

// The k-th firing of a loop happens, given the (k−1)-th, with probability p^(k−1) (1, p, p², …), so
// P(at least k firings) = p^(0+1+…+(k−1)) = p^(k(k−1)/2).
TEST(SbbVariation, DeleteLoopFiresWithProbabilitiesOnePmdPmdSquared) {
  TestPool tp(10, 3);
  auto pool = tp.pool();
  Rng rng(99);
  constexpr int n = 20000;
  std::array<int, 12> at_least{};
  for (int i = 0; i < n; ++i) {
    std::vector<std::uint64_t> host(tp.ids.begin(), tp.ids.end());
    delete_members(host, 0.7, pool, rng);
    const int deleted = 10 - static_cast<int>(host.size());
    for (int k = 0; k <= deleted; ++k) ++at_least[static_cast<std::size_t>(k)];
  }
  EXPECT_EQ(at_least[1], n);  // the first deletion always happens
  for (int k = 2; k <= 4; ++k) {
    const double p = std::pow(0.7, k * (k - 1) / 2);
    EXPECT_NEAR(static_cast<double>(at_least[static_cast<std::size_t>(k)]) / n, p, 4 * std::sqrt(p * (1 - p) / n))
        << "at least " << k;
  }
}

TEST(SbbVariation, AddLoopRespectsOmegaAndItsProbabilities) {
  TestPool tp(40, 3);
  auto pool = tp.pool();
  Rng rng(5);
  constexpr int n = 20000;
  std::array<int, 12> at_least{};
  for (int i = 0; i < n; ++i) {
    std::vector<std::uint64_t> host{1, 2};
    add_members(host, 0.7, 10, pool, rng);
    ASSERT_LE(host.size(), 10u);
    ASSERT_EQ(std::set<std::uint64_t>(host.begin(), host.end()).size(), host.size());  // no duplicates
    for (int k = 0; k <= static_cast<int>(host.size()) - 2; ++k) ++at_least[static_cast<std::size_t>(k)];
  }
  EXPECT_EQ(at_least[1], n);
  for (int k = 2; k <= 4; ++k) {
    const double p = std::pow(0.7, k * (k - 1) / 2);
    EXPECT_NEAR(static_cast<double>(at_least[static_cast<std::size_t>(k)]) / n, p, 4 * std::sqrt(p * (1 - p) / n));
  }
  // A full host gets nothing.
  std::vector<std::uint64_t> full{1, 2, 3, 4, 5, 6, 7, 8, 9, 10};
  add_members(full, 0.7, 10, pool, rng);
  EXPECT_EQ(full.size(), 10u);
}

TEST(SbbVariation, ModifyClonesAtLeastOneMemberAndRedrawsActionsAtPmn) {
  TestPool tp(5, 5);  // five members with five different actions: a redraw never collapses the host
  auto pool = tp.pool();
  Rng rng(8);
  VariationRates rates = settings(1).defaults().rates;  // p_mm = 0.2, p_mn = 0.1
  const lgp::Shape shape{8, 4, 10};
  constexpr int n = 20000;
  int exactly_one = 0, clones = 0, redrawn = 0;
  for (int i = 0; i < n; ++i) {
    std::vector<std::uint64_t> host(tp.ids.begin(), tp.ids.end());
    modify_members(host, rates, shape, 5, pool, rng);
    int modified = 0;
    for (std::size_t j = 0; j < host.size(); ++j) {
      if (host[j] == tp.ids[j]) continue;
      ++modified;
      ++clones;
      ASSERT_FALSE(tp.programs.at(host[j]) == tp.programs.at(tp.ids[j]));  // the clone's program is mutated
      redrawn += tp.actions.at(host[j]) != tp.actions.at(tp.ids[j]) ? 1 : 0;
    }
    ASSERT_GE(modified, 1);
    exactly_one += modified == 1 ? 1 : 0;
  }
  // P(exactly one) = 5·0.2·0.8⁴ + 0.8⁵ (none chosen → one forced) = 0.73728
  EXPECT_NEAR(static_cast<double>(exactly_one) / n, 0.73728, 0.013);
  EXPECT_NEAR(static_cast<double>(redrawn) / clones, 0.1, 0.01);
}

TEST(SbbVariation, ModifyNeverLeavesASingleAction) {
  TestPool tp(2, 2);  // actions 1 and 0
  auto pool = tp.pool();
  Rng rng(1);
  VariationRates rates = settings(1).defaults().rates;
  rates.p_mm = 1.0;
  rates.p_mn = 1.0;  // always try to redraw: with two actions that would collapse the host
  for (int i = 0; i < 200; ++i) {
    std::vector<std::uint64_t> host{1, 2};
    modify_members(host, rates, {8, 4, 10}, 2, pool, rng);
    ASSERT_NE(tp.actions.at(host[0]), tp.actions.at(host[1]));
  }
}

TEST(HierarchicalSbb, FrozenLevelsStayBitIdenticalAndRouteDecisions) {
  const auto task = swingup(30);
  Evaluator ev(*task, 2);
  RunContext ctx{*task, ev, 3};
  Sbb h = make_sbb({{"generations", {"3", "t"}},
                    {"host_population", {"20", "t"}},
                    {"host_gap", {"10", "t"}},
                    {"point_population", {"16", "t"}},
                    {"point_gap", {"4", "t"}}},
                   "hsbb");
  h.initialize(ctx);
  EXPECT_EQ(h.planned_generations(), 6);
  for (int g = 0; g < 3; ++g) h.run_generation(ctx, g);
  EXPECT_EQ(h.level(), 0);
  std::vector<nlohmann::json> level0;
  for (const auto& host : h.hosts()) level0.push_back(host.policy->to_json());
  h.run_generation(ctx, 3);  // freezes level 0, starts level 1
  EXPECT_EQ(h.level(), 1);
  EXPECT_EQ(h.summary_fields().at("levels"), 2);
  ASSERT_EQ(h.frozen().size(), 1u);
  ASSERT_EQ(h.frozen()[0].size(), level0.size());
  const auto frozen_json = levels_to_json(h.frozen());
  for (std::size_t i = 0; i < level0.size(); ++i) EXPECT_EQ(node_to_json(h.frozen()[0][i]), level0[i].at("root"));
  // Level-1 symbionts' actions are level-0 host indices.
  for (const auto& [id, s] : h.symbionts()) {
    EXPECT_GE(s.action, 0);
    EXPECT_LT(s.action, static_cast<int>(level0.size()));
  }
  h.run_generation(ctx, 4);
  h.run_generation(ctx, 5);
  EXPECT_EQ(levels_to_json(h.frozen()), frozen_json);  // the frozen level did not change while level 1 evolved

  // A level-1 policy's decision is the decision of the level-0 host it routes to, lane by lane.
  Rng rng(4);
  Observations obs(50, 4);
  for (int i = 0; i < 50; ++i) {
    obs(i, 0) = rng.uniform(0, 6.28);
    obs(i, 1) = rng.uniform(-3.14, 3.14);
    obs(i, 2) = rng.normal(0, 2);
    obs(i, 3) = rng.normal(0, 3);
  }
  std::vector<std::uint8_t> active(50, 1);
  for (const auto& host : h.hosts()) {
    std::vector<int> actions(50, -1);
    host.policy->act(obs, active, actions);
    for (int i = 0; i < 50; ++i) {
      const std::vector<double> x{obs(i, 0), obs(i, 1), obs(i, 2), obs(i, 3)};
      std::vector<std::uint64_t> path;
      const int a = host.policy->decide(x, &path);
      ASSERT_EQ(a, actions[static_cast<std::size_t>(i)]);
      ASSERT_EQ(path.size(), 2u);
      ASSERT_EQ(path[0], host.id);
      // the level-0 host on the path, as a policy of its own, takes the same action
      const Node* lower = nullptr;
      std::size_t index = 0;
      for (std::size_t n = 0; n < h.frozen()[0].size(); ++n)
        if (h.frozen()[0][n].id == path[1]) {
          lower = &h.frozen()[0][n];
          index = n;
        }
      ASSERT_NE(lower, nullptr);
      const PolicyTree alone(std::make_shared<FrozenLevels>(), *lower, 4, 3);
      ASSERT_EQ(alone.decide(x), a);
      // The trace names that host by its index in the frozen level (champion.dot's h0_<index>).
      std::vector<double> traced(1, -1.0);
      host.policy->trace(x, traced);
      ASSERT_EQ(traced[0], static_cast<double>(index));
    }
  }
  // A trajectory of a level-1 policy marks the deciding level-0 host at every decision; a level-0 one has no column.
  const auto& tree = *h.hosts().front().policy;
  EXPECT_EQ(tree.trace_names(), std::vector<std::string>{"level0_host"});
  const Point start = *task->success_point();
  const Table t = policy_trajectory(*task, tree, start);
  ASSERT_EQ(t.columns.back(), "level0_host");
  ASSERT_FALSE(t.rows.empty());
  auto batch = task->start(std::span<const Point>(&start, 1));
  for (const auto& row : t.rows) {  // replay: the host the tree routes each observation to
    const Observations& o = batch->observations();
    const std::vector<double> x{o(0, 0), o(0, 1), o(0, 2), o(0, 3)};
    std::vector<std::uint64_t> path;
    const int a = tree.decide(x, &path);
    EXPECT_EQ(h.frozen()[0].at(static_cast<std::size_t>(row.back())).id, path[1]);
    batch->step(test::discrete_actions(task->action_space(), {a}));
  }
  // decided_by: per start, the host that took most of the episode's decisions and how many hosts took one.
  const std::vector<Point> starts{start, Point{{0.5}}, Point{{2.5}}};
  const Table decided = decided_by(*task, tree, starts);
  ASSERT_EQ(decided.columns, (std::vector<std::string>{"level0_host", "level0_hosts"}));
  ASSERT_EQ(decided.rows.size(), starts.size());
  for (std::size_t k = 0; k < starts.size(); ++k) {
    std::map<double, int> taken;
    for (const auto& row : policy_trajectory(*task, tree, starts[k]).rows) ++taken[row.back()];
    const auto most =
        std::max_element(taken.begin(), taken.end(), [](const auto& a, const auto& b) { return a.second < b.second; });
    EXPECT_EQ(decided.rows[k][0], most->first) << k;
    EXPECT_EQ(decided.rows[k][1], static_cast<double>(taken.size())) << k;
  }
  EXPECT_EQ(PolicyTree(std::make_shared<FrozenLevels>(), h.frozen()[0][0], 4, 3).trace_names().size(), 0u);
  EXPECT_TRUE(
      decided_by(*task, PolicyTree(std::make_shared<FrozenLevels>(), h.frozen()[0][0], 4, 3), starts).columns.empty());
  EXPECT_EQ(policy_trajectory(*task, PolicyTree(std::make_shared<FrozenLevels>(), h.frozen()[0][0], 4, 3), start)
                .columns.back(),
            "in_capture_region");
}

TEST(PolicyTree, JsonRoundTripAndDotDrawing) {
  const auto task = swingup(30);
  Evaluator ev(*task, 1);
  RunContext ctx{*task, ev, 5};
  Sbb h = make_sbb({{"generations", {"2", "t"}},
                    {"host_population", {"12", "t"}},
                    {"host_gap", {"6", "t"}},
                    {"point_population", {"10", "t"}},
                    {"point_gap", {"2", "t"}}},
                   "hsbb");
  h.initialize(ctx);
  for (int g = 0; g < 4; ++g) h.run_generation(ctx, g);
  const auto& champion = dynamic_cast<const PolicyTree&>(h.champion());
  EXPECT_EQ(champion.level(), 1);
  const auto reloaded = test::registry().load_policy(nlohmann::json::parse(champion.to_json().dump()));
  EXPECT_EQ(reloaded->to_json(), champion.to_json());
  const auto pts = task->starts()->test_points();
  EXPECT_EQ(run_episodes(*task, *reloaded, pts), run_episodes(*task, champion, pts));
  const std::string dot = champion.to_dot();
  EXPECT_EQ(dot.rfind("digraph policy_tree {", 0), 0u);
  EXPECT_NE(dot.find("root [shape=box"), std::string::npos);
  EXPECT_NE(dot.find("level 1 host"), std::string::npos);
  EXPECT_NE(dot.find("level 0 host"), std::string::npos);  // at least one meta action drawn down to level 0
  EXPECT_NE(dot.find("-> h0_"), std::string::npos);
  // Corrupt trees are refused with a message.
  auto bad = champion.to_json();
  bad["root"]["symbionts"][0]["action"] = 10000;
  EXPECT_THROW(test::registry().load_policy(bad), UsageError);
}

TEST(PolicyTree, AHeldRouteHandsEachEpisodeToOneLevelZeroHost) {
  // The golden quick two-level swing-up champion, its route held for the whole episode and for 5 decisions.
  const auto file = test::source_path("tests/data/golden/quick/acrobot_swingup_hsbb/champion.json");
  const nlohmann::json paper = test::read_json_file(file);
  const auto task = test::make_task("acrobot_swingup", {{"lc", {"0.5", "t"}}});
  // The paper's tree from the hanging start changes host along the way; its states are the starts here.
  const Point hanging = *task->success_point();
  const Table every = policy_trajectory(*task, PolicyTree::load(paper), hanging);
  const std::size_t host = every.columns.size() - 1;
  ASSERT_EQ(every.columns[host], "level0_host");
  ASSERT_EQ(every.columns[1], "theta1");
  std::vector<Point> starts;
  for (std::size_t i = 0; i + 1 < every.rows.size(); i += 3)
    starts.push_back(Point{{every.rows[i][1], every.rows[i][2], every.rows[i][3], every.rows[i][4]}});

  auto held_json = paper;
  held_json["meta_hold"] = 0;
  const PolicyTree held = PolicyTree::load(held_json);
  EXPECT_EQ(held.meta_hold(), 0);
  EXPECT_EQ(held.to_json(), held_json);
  EXPECT_FALSE(PolicyTree::load(paper).to_json().contains("meta_hold"));  // the paper's file, as it always was
  const auto outcomes = run_episodes(*task, held, starts);
  const Table decided = decided_by(*task, held, starts);
  ASSERT_EQ(decided.columns, (std::vector<std::string>{"level0_host", "level0_hosts"}));
  std::set<int> hosts_used;
  for (std::size_t k = 0; k < starts.size(); ++k) {
    EXPECT_EQ(decided.rows[k][1], 1.0) << "start " << k;  // one host takes every decision
    // That host is the one the root picks on the start's first observation, and the episode is that host's alone.
    const auto first = task->start(std::span<const Point>(&starts[k], 1))->observations();
    std::vector<double> obs(first.row(0).data(), first.row(0).data() + first.cols());
    std::vector<int> meta;
    held.decide(obs, nullptr, &meta);
    ASSERT_EQ(meta.size(), 1u);
    EXPECT_EQ(decided.rows[k][0], meta[0]) << "start " << k;
    hosts_used.insert(meta[0]);
    const PolicyTree alone(std::make_shared<const FrozenLevels>(), held.below()[0][static_cast<std::size_t>(meta[0])],
                           held.observation_size(), held.action_count());
    EXPECT_EQ(run_episodes(*task, alone, std::span<const Point>(&starts[k], 1)).front(), outcomes[k]) << k;
  }
  EXPECT_GE(hosts_used.size(), 2u);  // the root routes the starts to different hosts

  // Held for 5 decisions: the deciding host changes only at decisions 1, 6, 11, … of the episode, where the paper's
  // tree changes it between them too.
  auto five_json = paper;
  five_json["meta_hold"] = 5;
  const Table t = policy_trajectory(*task, PolicyTree::load(five_json), hanging);
  int changes = 0;
  for (std::size_t i = 1; i < t.rows.size(); ++i)
    if (t.rows[i][host] != t.rows[i - 1][host]) {
      ++changes;
      EXPECT_EQ(i % 5, 0u) << "decision " << i + 1;
    }
  EXPECT_GT(changes, 0);
  bool between = false;
  for (std::size_t i = 1; i < every.rows.size(); ++i)
    between = between || (every.rows[i][host] != every.rows[i - 1][host] && i % 5 != 0);
  EXPECT_TRUE(between);

  held_json["meta_hold"] = -1;
  EXPECT_THROW(PolicyTree::load(held_json), UsageError);
}

TEST(Sbb, SettingsThatCannotWorkAreRefused) {
  EXPECT_THROW(make_sbb({{"levels", {"2", "t"}}, {"host_population", {"2", "t"}}, {"host_gap", {"1", "t"}}}),
               UsageError);
  EXPECT_THROW(make_sbb({{"host_population", {"10", "t"}}, {"host_gap", {"10", "t"}}}), UsageError);
  EXPECT_THROW(make_sbb({{"point_population", {"10", "t"}}, {"point_gap", {"10", "t"}}}), UsageError);
}

TEST(Sbb, CorruptCheckpointStateIsAUsageError) {
  const auto task = swingup(20);
  Evaluator ev(*task, 1);
  RunContext ctx{*task, ev, 1};
  const auto p = sbb_params({{"host_population", {"8", "t"}},
                             {"host_gap", {"4", "t"}},
                             {"point_population", {"6", "t"}},
                             {"point_gap", {"2", "t"}}});
  Sbb a = sbb_from(p);
  a.initialize(ctx);
  a.run_generation(ctx, 0);
  const auto good = a.save_state();
  auto expect_refused = [&](const nlohmann::json& state, const std::string& what) {
    Sbb b = sbb_from(p);
    try {
      b.load_state(state, ctx);
      ADD_FAILURE() << "accepted: " << what;
    } catch (const UsageError& e) {
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    }
  };
  auto s = good;
  s["symbionts"][0]["action"] = 7;
  expect_refused(s, "outside [0, 3)");
  s = good;
  s["hosts"][0]["members"] = {good["hosts"][0]["members"][0]};
  expect_refused(s, "has 1 members");
  s = good;
  s["hosts"][0]["members"][1] = 999999;
  expect_refused(s, "missing symbiont 999999");
  s = good;
  s["level"] = 1;
  expect_refused(s, "does not match the 0 frozen levels");
  s = good;
  s["hosts"].erase(0);
  expect_refused(s, "3 hosts, expected 4");
  Sbb ok = sbb_from(p);
  EXPECT_NO_THROW(ok.load_state(good, ctx));
  EXPECT_EQ(ok.save_state(), good);
}
