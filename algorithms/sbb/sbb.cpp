#include "sbb/sbb.hpp"

#include <algorithm>
#include <numeric>
#include <set>

#include <fmt/format.h>

#include "neuroevo/errors.hpp"
#include "neuroevo/json_int.hpp"
#include "neuroevo/registry.hpp"
#include "sbb/shared_fitness.hpp"

namespace neuroevo::sbb {

SettingsSchema<Settings> settings(int default_levels) {
  using S = Settings;
  using R = VariationRates;
  using M = lgp::Program::MutationRates;
  SettingsSchema<S> s;
  s.integer("generations", &S::generations, 1000, 1, 100000000, "t_max: generations per level (Table 2).")
      .integer("levels", &S::levels, default_levels, 1, 16,
               "Levels of the policy tree; each level runs t_max generations (§2.4).")
      .flag("stop_when_solved", &S::stop_when_solved, false,
            "Stop at the end of a level whose champion already solves the task.")
      .integer("host_population", &S::host_size, 120, 2, 100000, "H_size: hosts after breeding (Table 2).")
      .integer("host_gap", &S::host_gap, 60, 1, 100000, "H_gap: hosts replaced per generation (Table 2).")
      .integer("point_population", &S::point_size, 120, 1, 100000, "P_size: points (Table 2).")
      .integer("point_gap", &S::point_gap, 20, 0, 100000, "P_gap: points replaced per generation (Table 2).")
      .integer("max_host_size", member(&S::rates, &R::max_host_size), 10, 2, 1000,
               "ω: most symbionts per host (Table 2).")
      .integer("registers", member(&S::shape, &lgp::Shape::registers), 8, 1, 64,
               "numRegisters of every program (Table 2).")
      .integer("max_program_size", member(&S::shape, &lgp::Shape::max_length), 48, 1, 10000,
               "maxProgSize: most instructions per program (Table 2).")
      .real("p_md", member(&S::rates, &R::p_md), 0.7, 0.0, 0.999,
            "Repeat probability of symbiont deletion from a child host (Table 2).")
      .real("p_ma", member(&S::rates, &R::p_ma), 0.7, 0.0, 0.999,
            "Repeat probability of symbiont addition to a child host (Table 2).")
      .real("p_mm", member(&S::rates, &R::p_mm), 0.2, 0.0, 1.0,
            "Probability each member of a child host is cloned and mutated (Table 2).")
      .real("p_mn", member(&S::rates, &R::p_mn), 0.1, 0.0, 1.0,
            "Probability a cloned symbiont's action is redrawn (Table 2).")
      .real("p_delete", member(&S::rates, &R::program, &M::p_delete), 0.5, 0.0, 1.0,
            "Program mutation: probability of deleting an instruction (Table 2).")
      .real("p_add", member(&S::rates, &R::program, &M::p_add), 0.5, 0.0, 1.0,
            "Program mutation: probability of inserting an instruction (Table 2).")
      .real("p_mutate", member(&S::rates, &R::program, &M::p_mutate), 1.0, 0.0, 1.0,
            "Program mutation: probability of changing one field (Table 2).")
      .real("p_swap", member(&S::rates, &R::program, &M::p_swap), 1.0, 0.0, 1.0,
            "Program mutation: probability of swapping two instructions (Table 2).")
      .flag("points_per_level", &S::points_per_level, false,
            "A fresh point population at the start of every level after the first (SCM's go()); off, the paper's "
            "reading: the points carry on.")
      .flag("unique_bids", &S::unique_bids, false,
            "A new or mutated symbiont is mutated again until its bids on the profile states differ from every "
            "symbiont's (SCM's genUniqueLearner).")
      .integer("bid_profile_size", &S::bid_profile_size, 50, 1, 10000,
               "unique_bids: profile states, the start observations of points of the task's initial routine (SCM: "
               "50).")
      .real("bid_epsilon", &S::bid_epsilon, 1e-5, 0.0, 1.0,
            "unique_bids: two profiles are equal when every bid is within this of the other's (SCM: 1e-5).")
      .flag("prune", &S::prune, false,
            "Members that never won a bid in their host's training episodes leave it (at least two members and two "
            "actions stay): every generation from hosts of ω members, at a level's last generation from every host "
            "(SCM's pruneLearners).")
      .flag("freeze_champion", &S::freeze_champion, false,
            "When the level's champion is not among the hosts that survive its last selection, it joins the frozen "
            "hosts as one more meta action.");
  add_point_rules(s, &S::point_rules);
  add_champion_rule(s, &S::champion);
  s.choice("host_fitness", &S::host_fitness, "shared",
           std::vector<std::pair<std::string, S::HostFitness>>{{"shared", S::HostFitness::Shared},
                                                               {"solved", S::HostFitness::Solved}},
           "What selection ranks hosts by: shared (Eq. 1, the paper), or solved (competitive sharing of the points "
           "each host solves, Rosin & Belew; ties by Eq. 1).");
  s.integer("meta_hold", &S::meta_hold, 1, 0, 1000000,
            "Decisions a policy tree's route through its meta levels holds once chosen (levels > 1): 1 chooses it at "
            "every decision (the paper), 0 once per episode, at its first decision, so the levels above 0 hand each "
            "start to one level-0 host.");
  s.finish([](S& x) {
    if (x.host_gap >= x.host_size)
      throw UsageError(
          fmt::format("sbb: host_gap ({}) must be smaller than host_population ({})", x.host_gap, x.host_size));
    PointPopulation::check_sizes(x.point_size, x.point_gap, "sbb");
    if (x.levels > 1 && x.host_size - x.host_gap < 2)
      throw UsageError(
          fmt::format("sbb: with levels > 1, host_population − host_gap ({}) is the next level's action "
                      "count and must be at least 2",
                      x.host_size - x.host_gap));
  });
  return s;
}

int Sbb::level_actions() const {
  return level_ == 0 ? num_actions_ : static_cast<int>(frozen_->back().size());
}

SymbiontPool Sbb::pool() {
  SymbiontPool p;
  p.ids = [this]() -> const std::vector<std::uint64_t>& { return symbiont_ids_; };
  p.action_of = [this](std::uint64_t id) { return symbionts_.at(id).action; };
  p.program_of = [this](std::uint64_t id) -> const lgp::Program& { return symbionts_.at(id).program; };
  p.clone = [this](std::uint64_t /*parent*/, lgp::Program program, int action) {
    const std::uint64_t id = next_symbiont_id_++;
    if (s_.unique_bids) profiles_[id] = profile_of(program);
    symbionts_.emplace(id, Symbiont{id, action, std::move(program)});
    symbiont_ids_.push_back(id);  // ids only grow, so the list stays sorted
    return id;
  };
  if (s_.unique_bids) p.make_unique = [this](lgp::Program& program, Rng& rng) { make_unique(program, rng); };
  return p;
}

void Sbb::draw_profile_states(const RunContext& ctx) {
  // The start observations of bid_profile_size points of the task's initial routine (SCM's _profilePoints, drawn
  // with initUniformPoint), or of the task's one start when it has no start distribution.
  std::vector<Point> points;
  if (const Starts* starts = ctx.task.starts()) {
    Rng rng = Rng::stream(ctx.seed, {tag("sbb/profile")});
    for (int i = 0; i < s_.bid_profile_size; ++i) points.push_back(starts->initial_point(rng));
  } else {
    points.push_back(Point{});
  }
  const auto batch = ctx.task.start(points);
  const Observations& obs = batch->observations();
  profile_states_.clear();
  for (Eigen::Index i = 0; i < obs.rows(); ++i) {
    std::vector<double> row(static_cast<std::size_t>(obs.cols()));
    for (Eigen::Index c = 0; c < obs.cols(); ++c) row[static_cast<std::size_t>(c)] = obs(i, c);
    profile_states_.push_back(std::move(row));
  }
}

std::vector<double> Sbb::profile_of(const lgp::Program& program) const {
  std::vector<double> bids;
  bids.reserve(profile_states_.size());
  for (const auto& state : profile_states_) bids.push_back(lgp::execute(program, state));
  return bids;
}

bool Sbb::duplicate(const std::vector<double>& profile) const {
  return std::any_of(profiles_.begin(), profiles_.end(), [&](const auto& entry) {
    const auto& other = entry.second;
    for (std::size_t i = 0; i < profile.size(); ++i)
      if (!(std::abs(profile[i] - other[i]) <= s_.bid_epsilon)) return false;
    return true;
  });
}

void Sbb::make_unique(lgp::Program& program, Rng& rng) {
  // SCM mutates until the profile is unique, without a limit; a limit keeps a degenerate case (every program of
  // this shape bidding alike) from looping for ever. Mutation changes the program every time (Program::mutate).
  constexpr int kUniqueTries = 1000;
  for (int tries = 0; tries < kUniqueTries && duplicate(profile_of(program)); ++tries)
    program.mutate(s_.shape, s_.rates.program, rng);
}

Sbb::Host Sbb::make_host(std::vector<std::uint64_t> members) {
  return make_host(next_host_id_++, std::move(members));
}

Sbb::Host Sbb::make_host(std::uint64_t id, std::vector<std::uint64_t> members) {
  Node node;
  node.id = id;
  for (auto m : members) node.members.push_back(symbionts_.at(m));
  Host h{node.id, std::move(members), nullptr, nullptr};
  if (s_.prune) h.wins = std::make_shared<WinLog>(h.members.size());
  h.policy =
      std::make_shared<PolicyTree>(frozen_, std::move(node), observation_size_, num_actions_, h.wins, s_.meta_hold);
  return h;
}

void Sbb::start_level(Rng& rng) {
  // Hosts of two new symbionts with different actions and random programs, grown to a random size ≤ ω with
  // existing symbionts (docs/design.md §4 initialisation).
  const int actions = level_actions();
  auto p = pool();
  hosts_.clear();
  for (int i = 0; i < s_.host_size - s_.host_gap; ++i) {
    const int a = static_cast<int>(rng.below(static_cast<std::uint64_t>(actions)));
    int b = static_cast<int>(rng.below(static_cast<std::uint64_t>(actions - 1)));
    if (b >= a) ++b;
    auto program = [&] {
      lgp::Program random = lgp::Program::random(s_.shape, rng);
      if (s_.unique_bids) make_unique(random, rng);  // SCM's initTeams
      return random;
    };
    std::vector<std::uint64_t> members{p.clone(0, program(), a), p.clone(0, program(), b)};
    const auto target = static_cast<std::size_t>(rng.between(2, s_.rates.max_host_size));
    while (members.size() < target) {
      std::vector<std::uint64_t> candidates;
      for (auto id : symbiont_ids_)
        if (std::find(members.begin(), members.end(), id) == members.end()) candidates.push_back(id);
      if (candidates.empty()) break;
      members.push_back(candidates[rng.below(candidates.size())]);
    }
    hosts_.push_back(make_host(std::move(members)));
  }
}

void Sbb::adopt_task(const Task& task) {
  check_champion_rule(s_.champion.rule, task, "sbb");
  const ActionSpace space = task.action_space();
  if (!space.is_discrete())
    throw UsageError(fmt::format(
        "sbb: symbionts choose discrete actions; this task's action space is {} (put it behind the discretization "
        "adapter with task.action_levels: K)",
        space.describe()));
  observation_size_ = task.observation_size();
  num_actions_ = space.size();
  if (observation_size_ < 1 || num_actions_ < 2)
    throw UsageError(
        fmt::format("sbb needs a task with at least one observation and two actions (this one has {} "
                    "and {})",
                    observation_size_, num_actions_));
  s_.shape.inputs = observation_size_;
}

void Sbb::initialize(RunContext& ctx) {
  adopt_task(ctx.task);
  level_ = 0;
  frozen_ = std::make_shared<FrozenLevels>();
  Rng point_rng = Rng::stream(ctx.seed, {tag("sbb/points/initial")});
  points_ = PointPopulation(starts_of(ctx.task, "sbb"), s_.point_size, point_rng);
  profiles_.clear();
  if (s_.unique_bids) draw_profile_states(ctx);
  Rng rng = Rng::stream(ctx.seed, {tag("sbb/level"), 0});
  start_level(rng);
}

void Sbb::freeze_level() {
  // docs/design.md §5: the whole host population becomes the next level's action set; host index = meta action.
  auto levels = std::make_shared<FrozenLevels>(*frozen_);
  std::vector<Node> nodes;
  for (const auto& h : hosts_) nodes.push_back(h.policy->root());
  const bool kept = std::any_of(hosts_.begin(), hosts_.end(), [&](const Host& h) { return is_champion(h); });
  if (!kept && s_.freeze_champion && champion_) nodes.push_back(champion_->root());
  champion_frozen_.push_back(kept || s_.freeze_champion);
  levels->push_back(std::move(nodes));
  frozen_ = std::move(levels);
  ++level_;
  symbionts_.clear();
  symbiont_ids_.clear();
  profiles_.clear();
}

void Sbb::collect_garbage() {
  std::set<std::uint64_t> referenced;
  for (const auto& h : hosts_) referenced.insert(h.members.begin(), h.members.end());
  std::erase_if(symbionts_, [&](const auto& e) { return !referenced.contains(e.first); });
  std::erase_if(symbiont_ids_, [&](std::uint64_t id) { return !referenced.contains(id); });
  std::erase_if(profiles_, [&](const auto& e) { return !referenced.contains(e.first); });
}

void Sbb::prune_hosts(bool every_host) {
  // SCM's pruneLearners: the members that never won leave, in the host's order, while more than two stay; here also
  // while two distinct actions stay (a host is never a constant policy). A member that never won a bid never chose
  // an action in the host's episodes, so its outcomes, cached under the same host id, stay what they were.
  for (auto& h : hosts_) {
    if (!every_host && static_cast<int>(h.members.size()) != s_.rates.max_host_size) continue;
    std::vector<std::uint64_t> members = h.members;
    std::vector<std::uint8_t> won;
    for (std::size_t m = 0; m < h.members.size(); ++m) won.push_back(h.wins->won(m) ? 1 : 0);
    for (std::size_t m = 0; m < members.size() && members.size() > 2;) {
      auto rest = members;
      rest.erase(rest.begin() + static_cast<std::ptrdiff_t>(m));
      std::set<int> actions;
      for (auto id : rest) actions.insert(symbionts_.at(id).action);
      if (won[m] == 0 && actions.size() >= 2) {
        members = std::move(rest);
        won.erase(won.begin() + static_cast<std::ptrdiff_t>(m));
      } else {
        ++m;
      }
    }
    if (members.size() == h.members.size()) continue;
    const bool was_champion = is_champion(h);
    Host pruned = make_host(h.id, std::move(members));
    for (std::size_t m = 0; m < won.size(); ++m)
      if (won[m] != 0) pruned.wins->mark(m);
    if (was_champion) champion_ = pruned.policy;
    h = std::move(pruned);
  }
}

GenerationReport Sbb::run_generation(RunContext& ctx, int generation) {
  const auto g = static_cast<std::uint64_t>(generation);
  if (s_.prune && ctx.evaluator.has_backend())
    throw UsageError(
        "sbb: prune records which symbionts win bids in this process's episodes; it cannot run with "
        "episodes on other processes (MPI)");
  bool new_points = false;
  if (generation / s_.generations > level_) {
    freeze_level();
    Rng level_rng = Rng::stream(ctx.seed, {tag("sbb/level"), static_cast<std::uint64_t>(level_)});
    start_level(level_rng);
    if (s_.points_per_level) {
      Rng point_rng = Rng::stream(ctx.seed, {tag("sbb/points/level"), static_cast<std::uint64_t>(level_)});
      points_.renew(starts_of(ctx.task, "sbb"), point_rng);
      new_points = true;
    }
  }
  // 1. points
  if (generation > 0 && !new_points) {
    Rng point_rng = Rng::stream(ctx.seed, {tag("sbb/points"), g});
    points_.replace(starts_of(ctx.task, "sbb"), s_.point_gap, point_rng, s_.point_rules);
  }
  // 2. breed H_gap children from the surviving hosts
  Rng rng = Rng::stream(ctx.seed, {tag("sbb/breed"), g});
  const std::size_t survivors = hosts_.size();
  auto p = pool();
  for (int i = 0; i < s_.host_gap; ++i) {
    const auto& parent = hosts_[rng.below(survivors)];
    auto child = vary_host(parent.members, s_.rates, s_.shape, level_actions(), p, rng);
    hosts_.push_back(make_host(std::move(child)));
  }
  // 3. evaluate (cached pairs are not replayed)
  std::vector<Candidate> candidates;
  candidates.reserve(hosts_.size());
  for (const auto& h : hosts_) candidates.push_back({h.id, h.policy.get()});
  if (s_.prune)
    for (const auto& h : hosts_) h.wins->recording = true;
  const OutcomeTable table = ctx.evaluator.evaluate(candidates, points_.points());
  if (s_.prune)
    for (const auto& h : hosts_) h.wins->recording = false;
  if (s_.point_rules.needs_keys()) points_.score(table, starts_of(ctx.task, "sbb"));
  // 4. shared fitness (Eq. 1) and raw mean outcome
  const std::vector<double> shared = shared_fitness(table);
  std::vector<double> mean(hosts_.size(), 0.0);
  for (std::size_t i = 0; i < hosts_.size(); ++i) mean[i] = table.mean_fitness(i);
  // The champion: by default the best mean outcome on the current points (ties to the older host).
  std::size_t best = choose_champion(s_.champion.rule, table, points_.points(), ctx.task, mean);
  if (s_.champion.rule == ChampionRule::Validation && (generation + 1) % s_.generations == 0) {
    const Starts& starts = starts_of(ctx.task, "sbb");
    const auto validation = validation_points(starts, s_.champion.validation_points, ctx.seed);
    best = choose_on_validation(ctx.evaluator.evaluate(candidates, validation), validation, starts, mean);
  }
  champion_ = hosts_[best].policy;
  champion_fitness_ = mean[best];
  const double mean_all = std::accumulate(mean.begin(), mean.end(), 0.0) / static_cast<double>(mean.size());
  // 5. remove the H_gap hosts of lowest shared fitness (ties: the older host goes first), then orphaned symbionts;
  // host_fitness: solved ranks by the solved share first
  const std::vector<std::size_t> order = removal_order(table, shared, s_.host_fitness == Settings::HostFitness::Solved);
  std::vector<std::uint8_t> removed(hosts_.size(), 0);
  for (int i = 0; i < s_.host_gap; ++i) removed[order[static_cast<std::size_t>(i)]] = 1;
  std::vector<Host> kept;
  kept.reserve(hosts_.size());
  for (std::size_t i = 0; i < hosts_.size(); ++i)
    if (removed[i] == 0) kept.push_back(std::move(hosts_[i]));
  hosts_ = std::move(kept);
  if (s_.prune) prune_hosts((generation + 1) % s_.generations == 0);
  collect_garbage();
  std::vector<std::uint64_t> live;
  for (const auto& h : hosts_) live.push_back(h.id);
  ctx.evaluator.retain(live, points_.points());

  // A level that ends with a solving champion can end the run (docs/design.md §5).
  if (s_.stop_when_solved && (generation + 1) % s_.generations == 0)
    finished_early_ = ctx.task.has_goal() && ctx.task.solves(*champion_);
  double host_size = 0.0;
  for (const auto& h : hosts_) host_size += static_cast<double>(h.members.size());
  return {*std::max_element(mean.begin(), mean.end()),
          mean_all,
          {{"level", level_},
           {"symbionts", static_cast<double>(symbionts_.size())},
           {"mean_host_size", host_size / static_cast<double>(hosts_.size())}}};
}

std::vector<std::shared_ptr<const Policy>> Sbb::population() const {
  std::vector<std::shared_ptr<const Policy>> policies;
  policies.reserve(hosts_.size());
  for (const auto& h : hosts_) policies.push_back(h.policy);
  return policies;
}

nlohmann::json Sbb::save_state() const {
  nlohmann::json hosts = nlohmann::json::array();
  for (const auto& h : hosts_) {
    nlohmann::json host = {{"id", h.id}, {"members", h.members}};
    if (h.wins) {
      std::vector<std::size_t> won;
      for (std::size_t m = 0; m < h.wins->size(); ++m)
        if (h.wins->won(m)) won.push_back(m);
      host["won"] = won;
    }
    hosts.push_back(std::move(host));
  }
  nlohmann::json syms = nlohmann::json::array();
  for (const auto& [id, s] : symbionts_)
    syms.push_back({{"id", id}, {"action", s.action}, {"program", s.program.to_json()}});
  return {{"points", points_.to_json()},
          {"hosts", hosts},
          {"symbionts", syms},
          {"level", level_},
          {"next_host_id", next_host_id_},
          {"next_symbiont_id", next_symbiont_id_},
          {"champion", champion_ ? champion_->to_json() : nlohmann::json(nullptr)},
          {"champion_fitness", champion_fitness_},
          {"finished_early", finished_early_},
          {"frozen", levels_to_json(*frozen_)},
          {"champion_frozen", champion_frozen_}};
}

void Sbb::load_state(const nlohmann::json& state, RunContext& ctx) {
  // A checkpoint is user input: everything that indexes something is checked (UsageError, never a crash).
  adopt_task(ctx.task);
  auto bad = [](const std::string& what) { return UsageError("sbb checkpoint: " + what); };
  points_ = PointPopulation::from_json(state.at("points"), ctx.task);
  level_ = json_int<int>(state.at("level"));
  next_host_id_ = json_int<std::uint64_t>(state.at("next_host_id"));
  next_symbiont_id_ = json_int<std::uint64_t>(state.at("next_symbiont_id"));
  finished_early_ = state.at("finished_early").get<bool>();
  champion_fitness_ = state.at("champion_fitness").get<double>();
  frozen_ = std::make_shared<FrozenLevels>(levels_from_json(state.at("frozen"), s_.shape.registers, num_actions_));
  if (level_ < 0 || static_cast<std::size_t>(level_) != frozen_->size())
    throw bad(fmt::format("level {} does not match the {} frozen levels", level_, frozen_->size()));
  const int actions = level_actions();
  symbionts_.clear();
  symbiont_ids_.clear();
  for (const auto& s : state.at("symbionts")) {
    const auto id = json_int<std::uint64_t>(s.at("id"));
    const int action = json_int<int>(s.at("action"));
    if (action < 0 || action >= actions || id >= next_symbiont_id_)
      throw bad(
          fmt::format("symbiont {} has action {} outside [0, {}) or an id beyond the counter", id, action, actions));
    symbionts_.emplace(id, Symbiont{id, action, lgp::Program::from_json(s.at("program"), s_.shape.registers)});
    symbiont_ids_.push_back(id);
  }
  if (symbionts_.size() != symbiont_ids_.size()) throw bad("two symbionts share an id");
  std::sort(symbiont_ids_.begin(), symbiont_ids_.end());  // the pool's order (a checkpoint lists them sorted)
  hosts_.clear();
  std::set<std::uint64_t> host_ids;
  for (const auto& h : state.at("hosts")) {
    Node node;
    node.id = json_int<std::uint64_t>(h.at("id"));
    if (node.id >= next_host_id_ || !host_ids.insert(node.id).second)
      throw bad(fmt::format("host id {} is repeated or not below next_host_id", node.id));
    std::vector<std::uint64_t> members;
    for (const auto& m : h.at("members")) members.push_back(json_int<std::uint64_t>(m));
    if (members.size() < 2 || static_cast<int>(members.size()) > s_.rates.max_host_size)
      throw bad(fmt::format("host {} has {} members", node.id, members.size()));
    std::set<int> actions_used;
    for (auto id : members) {
      auto it = symbionts_.find(id);
      if (it == symbionts_.end()) throw bad(fmt::format("host {} references a missing symbiont {}", node.id, id));
      node.members.push_back(it->second);
      actions_used.insert(it->second.action);
    }
    if (std::set<std::uint64_t>(members.begin(), members.end()).size() != members.size() || actions_used.size() < 2)
      throw bad(fmt::format("host {} repeats a symbiont or has fewer than two distinct actions", node.id));
    Host host = make_host(node.id, members);
    if (host.wins && h.contains("won"))
      for (const auto& m : h.at("won")) {
        const auto index = json_int<std::size_t>(m);
        if (index >= members.size()) throw bad(fmt::format("host {} marks a win of member {}", node.id, index));
        host.wins->mark(index);
      }
    hosts_.push_back(std::move(host));
  }
  if (static_cast<int>(hosts_.size()) != s_.host_size - s_.host_gap)
    throw bad(fmt::format("{} hosts, expected {}", hosts_.size(), s_.host_size - s_.host_gap));
  if (static_cast<int>(points_.size()) != s_.point_size) throw bad(fmt::format("{} points", points_.size()));
  champion_frozen_.clear();
  if (state.contains("champion_frozen")) champion_frozen_ = state.at("champion_frozen").get<std::vector<bool>>();
  profiles_.clear();
  if (s_.unique_bids) {
    draw_profile_states(ctx);
    for (const auto& [id, sym] : symbionts_) profiles_[id] = profile_of(sym.program);
  }
  champion_.reset();
  // A checkpoint is written after a generation, so it always names a champion.
  champion_ = std::make_shared<const PolicyTree>(PolicyTree::load(state.at("champion")));
  if (champion_->observation_size() != observation_size_ || !champion_->supports(ctx.task.action_space()))
    throw bad("the champion does not fit the task");
}

bool Sbb::continue_from(const Params& previous) {
  // Keys that act only when a level begins may differ when the run goes on with more levels (meta_hold acts on the
  // trees of the levels to come); the champion rule only names the champion.
  const bool more_levels = params_.get_int("levels") > previous.get_int("levels");
  for (const auto& [key, value] : params_.values()) {
    if (key == "levels" || key == "stop_when_solved" || key == "champion" || key == "validation_points") continue;
    if (more_levels && (key == "points_per_level" || key == "freeze_champion" || key == "meta_hold")) continue;
    if (previous.values().at(key) != value) return false;
  }
  if (params_.get_int("levels") < previous.get_int("levels")) return false;
  finished_early_ = false;  // a run stopped at a solved level goes on when asked for more
  return true;
}

nlohmann::json Sbb::summary_fields() const {
  nlohmann::json j = {{"levels", level_ + 1}};
  if (!champion_frozen_.empty()) j["level_champions_frozen"] = champion_frozen_;
  return j;
}

std::vector<std::pair<std::string, std::string>> Sbb::artifacts() const {
  if (!champion_) return {};
  return {{"champion.dot", champion_->to_dot()}};
}

void register_sbb(Registrar& r) {
  auto make = [](const Settings& s, const Params& p) { return std::make_unique<Sbb>(s, p); };
  r.add_algorithm("sbb", "Symbiotic bid-based GP (Lichodzijewski & Heywood; Doucette et al. 2012)", settings(1), make);
  r.add_algorithm("hsbb", "Hierarchical SBB: policy trees built level by level (levels = 2 by default)", settings(2),
                  make);
  r.add_policy_kind({"sbb_policy_tree",
                     [](const nlohmann::json& j) -> std::unique_ptr<Policy> {
                       return std::make_unique<PolicyTree>(PolicyTree::load(j));
                     },
                     {}});
}

}  // namespace neuroevo::sbb
