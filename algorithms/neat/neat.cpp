#include "neat/neat.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <set>

#include <fmt/format.h>

#include "neuroevo/errors.hpp"
#include "neuroevo/json_int.hpp"
#include "neuroevo/registry.hpp"

namespace neuroevo::neat {

SettingsSchema<Settings> settings() {
  using S = Settings;
  using C = CompatibilitySettings;
  using M = MutationSettings;
  SettingsSchema<S> s;
  s.integer("generations", &S::generations, 100, 1, 100000000,
            "Generations to run (the paper's budget: 934 × 150 × 120 ≈ 16.8 M).")
      .integer("population", &S::population, 150, 2, 100000, "Pop size (Table 3).")
      .integer("point_population", &S::point_size, 120, 1, 100000,
               "P_size: points every genome is evaluated on (§4.3); 1 for a task without start points.")
      .integer("point_gap", &S::point_gap, 20, 0, 100000, "P_gap: points replaced per generation (§4.3).")
      .real("survival_threshold", &S::survival_threshold, 0.2, 0.0, 1.0,
            "Survival thres.: fraction of a species that may breed (Table 3).")
      .real("compatibility_threshold", &S::compatibility_threshold, 3.0, 0.0, 1000.0,
            "δ: speciation threshold (Table 3).")
      .real("c1", member(&S::compatibility, &C::c1), 1.0, 0.0, 100.0, "Excess-gene coefficient of δ (Table 3).")
      .real("c2", member(&S::compatibility, &C::c2), 1.0, 0.0, 100.0, "Disjoint-gene coefficient of δ (Table 3).")
      .real("c3", member(&S::compatibility, &C::c3), 0.4, 0.0, 100.0, "Weight-difference coefficient of δ (Table 3).")
      .real("weight_mutation_power", member(&S::mutation, &M::weight_power), 2.5, 0.0, 100.0,
            "Weight mut. power (Table 3).")
      .real("p_weights", &S::p_weights, 0.9, 0.0, 1.0, "p(wt. link): probability of mutating the weights (Table 3).")
      .real("p_toggle", &S::p_toggle, 0.01, 0.0, 1.0,
            "p(toggle): probability of toggling a gene's enable bit (Table 3).")
      .real("p_reenable", &S::p_reenable, 0.001, 0.0, 1.0,
            "p(gene reint.): probability of re-enabling a gene (Table 3).")
      .real("p_add_node", &S::p_add_node, 0.03, 0.0, 1.0, "p(add node) (Table 3).")
      .real("p_add_link", &S::p_add_link, 0.05, 0.0, 1.0, "p(add link) (Table 3).")
      .real("p_recurrent_link", member(&S::mutation, &M::p_add_link_recurrent), 0.1, 0.0, 1.0,
            "p(recur. link): an add-link mutation looks for a recurrent link.")
      .real("p_mate_only", &S::p_mate_only, 0.2, 0.0, 1.0,
            "p(mate only): offspring of mating that skip mutation (Table 3).")
      .real("p_mutate_only", &S::p_mutate_only, 0.25, 0.0, 1.0,
            "p(mutate only): offspring made by mutation alone (Table 3).")
      .real("p_interspecies", &S::p_interspecies, 0.001, 0.0, 1.0, "p(inter.spec.mate) (Table 3).")
      .real("p_mate_multipoint", &S::p_mate_multipoint, 0.6, 0.0, 1.0,
            "Mating by multipoint crossover; else averaging (NEAT 1.2.1).")
      .integer("dropoff_age", &S::dropoff_age, 15, 1, 1000000,
               "Dropoff age: generations without improvement before a species is "
               "penalised (Table 3).")
      .flag("add_node_old_genes", member(&S::mutation, &M::add_node_old_genes), false,
            "Add node favours the oldest genes of genomes under 15 genes (dead code in NEAT 1.2.1).")
      .integer("new_link_tries", member(&S::mutation, &M::new_link_tries), 20, 1, 10000, "New link tries (Table 3).")
      .real("bias", &S::bias, 1.0, -100.0, 100.0,
            "Value of the bias input (NEAT 1.2.1's experiments: 1.0 on XOR, 0.5 on double pole).")
      .flag("stop_when_solved", &S::stop_when_solved, false,
            "Stop at the first genome that solves the task's success point; it becomes the champion.")
      .flag("fresh_points", &S::fresh_points, false,
            "Every generation all points are new draws of the task's start distribution (point_gap 0); not in NEAT "
            "1.2.1 (docs/decisions.md).");
  add_point_rules(s, &S::point_rules);
  add_champion_rule(s, &S::champion);
  s.finish([](const S& x) {
    PointPopulation::check_sizes(x.point_size, x.point_gap, "neat");
    if (x.fresh_points && x.point_gap != 0)
      throw UsageError("neat: fresh_points replaces every point each generation; set point_gap: 0");
    if (x.fresh_points && !x.point_rules.is_default())
      throw UsageError(
          "neat: fresh_points replaces every point each generation, so point_fresh, point_parent and point_removal "
          "do nothing; leave them at their defaults");
  });
  return s;
}

int Neat::speciate(const Genome& g) {
  for (const auto& sp : species_)
    if (Genome::distance(g, sp.representative, s_.compatibility) < s_.compatibility_threshold) return sp.id;
  species_.push_back({next_species_++, 1, 0, 0.0, g, false, breeding_});
  return species_.back().id;
}

void Neat::initialize(RunContext& ctx) {
  check_champion_rule(s_.champion.rule, ctx.task, "neat");
  const ActionSpace space = ctx.task.action_space();
  if (ctx.task.observation_size() < 1 || space.size() < (space.is_discrete() ? 2 : 1))
    throw UsageError("neat needs a task with at least one observation and two actions (or one action value)");
  Rng rng = Rng::stream(ctx.seed, {tag("neat/initial")});
  Rng point_rng = Rng::stream(ctx.seed, {tag("neat/points/initial")});
  if (ctx.task.starts() != nullptr) {
    points_ = PointPopulation(*ctx.task.starts(), s_.point_size, point_rng);
  } else {
    // A task without start points runs one fixed episode per genome.
    if (s_.fresh_points || !s_.point_rules.is_default())
      throw UsageError(
          "neat: fresh_points, point_fresh, point_parent and point_removal act on start points, and this task has "
          "none");
    if (s_.point_size != 1 || s_.point_gap != 0)
      throw UsageError(
          "neat: this task has no start points (every episode is the same): set algorithm.point_population: 1 and "
          "algorithm.point_gap: 0");
    points_ = PointPopulation::single(Point{});
  }
  // Genome::minimal numbers the sensors and outputs 1 … inputs + 1 + outputs; new nodes come after them (NEAT 1.2.1:
  // cur_node_id = the last node id + 1). Numbered from 1, the first splits would collide with the starter's own
  // nodes and do nothing but disable a link.
  tracker_ = InnovationTracker(ctx.task.observation_size() + space.size() + 2, 1);
  population_.clear();
  species_.clear();
  for (int i = 0; i < s_.population; ++i) {
    // NEAT 1.2.1 starts every genome from the same fully connected starter with fresh random weights.
    Genome g = Genome::minimal(ctx.task.observation_size(), space.size(), tracker_, rng);
    const int sp = speciate(g);
    population_.push_back({next_id_++, std::make_shared<NeatPolicy>(std::move(g), s_.bias), 0.0, sp});
  }
}

OutcomeTable Neat::evaluate(RunContext& ctx, std::span<const IdentifiedPoint> points) {
  std::vector<Candidate> candidates;
  candidates.reserve(population_.size());
  for (const auto& o : population_) candidates.push_back({o.id, o.policy.get()});
  OutcomeTable table = ctx.evaluator.evaluate(candidates, points);
  std::vector<std::uint64_t> live;
  for (const auto& o : population_) live.push_back(o.id);
  ctx.evaluator.retain(live, points_.points());  // outcomes on other points (validation starts) go too
  return table;
}

OutcomeTable Neat::evaluate(RunContext& ctx) {
  OutcomeTable table = evaluate(ctx, points_.points());
  for (std::size_t i = 0; i < population_.size(); ++i) population_[i].fitness = table.mean_fitness(i);
  return table;
}

Allocation allocate_offspring(const std::vector<Organism>& population_, const std::vector<Species>& species_,
                              int population_size, int dropoff_age, bool population_stagnant) {
  // Explicit fitness sharing with the stagnation penalty (NEAT 1.2.1 Species::adjust_fitness), then each
  // organism's share of the average, summed per species with the fractional parts carried over (count_offspring).
  std::map<int, std::vector<std::size_t>> members;
  for (std::size_t i = 0; i < population_.size(); ++i) members[population_[i].species].push_back(i);
  std::vector<double> adjusted(population_.size(), 0.0);
  for (const auto& sp : species_) {
    auto it = members.find(sp.id);
    if (it == members.end()) continue;
    int age_debt = (sp.age - sp.age_of_last_improvement + 1) - dropoff_age;
    if (age_debt == 0) age_debt = 1;
    for (auto i : it->second) {
      double f = population_[i].fitness;
      if (age_debt >= 1) f *= 0.01;
      if (f < 0.0) f = 0.0001;
      adjusted[i] = f / static_cast<double>(it->second.size());
    }
  }
  const double total = std::accumulate(adjusted.begin(), adjusted.end(), 0.0);
  const double average = total / static_cast<double>(population_.size());
  std::vector<int> expected(species_.size(), 0);
  double skim = 0.0;
  for (std::size_t s = 0; s < species_.size(); ++s) {
    auto it = members.find(species_[s].id);
    if (it == members.end()) continue;
    for (auto i : it->second) {
      const double e = average > 0.0 ? adjusted[i] / average : 1.0;
      const double whole = std::floor(e);
      expected[s] += static_cast<int>(whole);
      skim += e - whole;
      if (skim > 1.0) {
        const double carry = std::floor(skim);
        expected[s] += static_cast<int>(carry);
        skim -= carry;
      }
    }
  }
  int sum = std::accumulate(expected.begin(), expected.end(), 0);
  if (sum < population_size && !expected.empty()) {
    // Lost precision: one more baby for the species expecting the most; if still short, it gets them all.
    // (the last of the species expecting the most, as 1.2.1's `>=` picks it)
    std::size_t best = 0;
    for (std::size_t s = 0; s < expected.size(); ++s)
      if (expected[s] >= expected[best]) best = s;
    ++expected[best];
    if (++sum < population_size) {
      std::fill(expected.begin(), expected.end(), 0);
      expected[best] = population_size;
    }
  }
  // Population stagnation (NEAT 1.2.1): no new best for dropoff_age + 5 generations → only the two best species
  // reproduce, half the population each.
  Allocation allocation;
  if (population_stagnant && species_.size() >= 2) {
    std::vector<std::size_t> order(species_.size());
    std::iota(order.begin(), order.end(), std::size_t{0});
    auto best_of = [&](std::size_t s) {
      double b = 0.0;
      for (auto i : members[species_[s].id]) b = std::max(b, population_[i].fitness);
      return b;
    };
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return best_of(a) > best_of(b); });
    std::fill(expected.begin(), expected.end(), 0);
    expected[order[0]] = population_size / 2;
    expected[order[1]] = population_size - population_size / 2;
    allocation.stagnation = std::pair(order[0], order[1]);
  }
  allocation.offspring = std::move(expected);
  return allocation;
}

void Neat::mutate(Genome& g, Rng& rng) {
  // NEAT 1.2.1 Species::reproduce: a structural mutation, or else the weight / enable mutations.
  if (rng.bernoulli(s_.p_add_node)) {
    g.mutate_add_node(tracker_, rng, s_.mutation.add_node_old_genes);
  } else if (rng.bernoulli(s_.p_add_link)) {
    g.mutate_add_link(s_.mutation, tracker_, rng);
  } else {
    if (rng.bernoulli(s_.p_weights)) g.mutate_weights(s_.mutation, rng);
    if (rng.bernoulli(s_.p_toggle)) g.mutate_toggle_enable(rng);
    if (rng.bernoulli(s_.p_reenable)) g.mutate_reenable();
  }
}

void Neat::breed(Rng& rng) {
  tracker_.new_generation();
  // Species bookkeeping on the evaluated population: members best first, improvement ages, representatives.
  std::map<int, std::vector<std::size_t>> members;
  for (std::size_t i = 0; i < population_.size(); ++i) members[population_[i].species].push_back(i);
  for (auto& [id, list] : members)
    std::stable_sort(list.begin(), list.end(),
                     [&](std::size_t a, std::size_t b) { return population_[a].fitness > population_[b].fitness; });
  std::erase_if(species_, [&](const Species& sp) { return !members.contains(sp.id); });
  // The stagnation penalty looks at the improvement age before this generation's update (NEAT 1.2.1
  // Species::adjust_fitness computes age_debt first).
  const Allocation allocation = allocate_offspring(population_, species_, s_.population, s_.dropoff_age,
                                                   highest_last_changed_ >= s_.dropoff_age + 5);
  for (auto& sp : species_) {
    const auto& list = members[sp.id];
    const double best = population_[list.front()].fitness;
    if (best > sp.max_fitness_ever) {
      sp.max_fitness_ever = best;
      sp.age_of_last_improvement = sp.age;
    }
    sp.representative = population_[list.front()].genome();
  }
  if (allocation.stagnation) {
    highest_last_changed_ = 0;
    for (const std::size_t sp : {allocation.stagnation->first, allocation.stagnation->second})
      species_[sp].age_of_last_improvement = species_[sp].age;
  }
  const std::vector<int>& expected = allocation.offspring;

  std::vector<Organism> next;
  next.reserve(static_cast<std::size_t>(s_.population));
  auto add = [&](Genome g) {
    const int sp = speciate(g);
    next.push_back({next_id_++, std::make_shared<NeatPolicy>(std::move(g), s_.bias), 0.0, sp});
  };
  const std::vector<Species> old_species = species_;  // new species created while speciating do not breed now
  // Species by their champion's fitness, best first (1.2.1's sorted_species), for interspecies mating.
  std::vector<std::size_t> ranked(old_species.size());
  std::iota(ranked.begin(), ranked.end(), std::size_t{0});
  std::stable_sort(ranked.begin(), ranked.end(), [&](std::size_t a, std::size_t b) {
    return population_[members[old_species[a].id].front()].fitness >
           population_[members[old_species[b].id].front()].fitness;
  });
  breeding_ = true;
  for (std::size_t s = 0; s < old_species.size(); ++s) {
    const auto& list = members[old_species[s].id];
    const auto parents =
        static_cast<std::size_t>(std::floor(s_.survival_threshold * static_cast<double>(list.size()) + 1.0));
    const std::size_t pool = std::min(parents, list.size());
    int babies = expected[s];
    if (babies <= 0) continue;
    if (allocation.stagnation && (s == allocation.stagnation->first || s == allocation.stagnation->second)) {
      // Population stagnation (1.2.1's super_champ_offspring): every baby is a copy of the champion, 80 % with their
      // weights mutated and 20 % with a new link, the last one unchanged.
      for (int left = babies; left > 0; --left) {
        Genome child = population_[list.front()].genome();
        if (left > 1) {
          if (rng.uniform() < 0.8 || s_.p_add_link == 0.0)
            child.mutate_weights(s_.mutation, rng);
          else
            child.mutate_add_link(s_.mutation, tracker_, rng);
        }
        add(std::move(child));
      }
      continue;
    }
    if (babies > 5) {  // the champion of a big species goes on unchanged
      add(population_[list.front()].genome());
      --babies;
    }
    for (int b = 0; b < babies; ++b) {
      const Organism& mom = population_[list[rng.below(pool)]];
      if (pool == 1 || rng.bernoulli(s_.p_mutate_only)) {
        Genome child = mom.genome();
        mutate(child, rng);
        add(std::move(child));
        continue;
      }
      const Organism* dad = nullptr;
      if (!rng.bernoulli(s_.p_interspecies)) {
        dad = &population_[list[rng.below(pool)]];
      } else {
        // Another species' champion, drawn from the ranking by a half-normal (NEAT 1.2.1: gaussrand() / 4, at most
        // five tries to leave this species, favouring the best species).
        std::size_t other = s;
        for (int tries = 0; tries < 5 && other == s; ++tries) {
          const double mult = std::min(rng.normal(0.0, 1.0) / 4.0, 1.0);
          const double place = std::floor(mult * (static_cast<double>(ranked.size()) - 1.0) + 0.5);
          other = ranked[static_cast<std::size_t>(std::max(place, 0.0))];
        }
        dad = &population_[members[old_species[other].id].front()];
      }
      // The fitter parent gives the disjoint and excess genes; on a tie the smaller genome counts as fitter (the
      // father's when they are the same size, NEAT 1.2.1's mate_multipoint).
      const bool mom_fitter =
          mom.fitness > dad->fitness ||
          (mom.fitness == dad->fitness && mom.genome().connections().size() < dad->genome().connections().size());
      Genome child = rng.bernoulli(s_.p_mate_multipoint)
                         ? Genome::crossover_multipoint(mom.genome(), dad->genome(), mom_fitter, rng)
                         : Genome::crossover_average(mom.genome(), dad->genome(), mom_fitter, rng);
      if (!rng.bernoulli(s_.p_mate_only) || dad == &mom ||
          Genome::distance(mom.genome(), dad->genome(), s_.compatibility) == 0.0)
        mutate(child, rng);
      add(std::move(child));
    }
  }
  population_ = std::move(next);
  // Species without members are gone; the others grow older.
  std::map<int, int> count;
  for (const auto& o : population_) ++count[o.species];
  std::erase_if(species_, [&](const Species& sp) { return !count.contains(sp.id); });
  // Species founded by this generation's offspring do not age in their first generation (NEAT 1.2.1's `novel`).
  breeding_ = false;
  for (auto& sp : species_) {
    if (sp.novel)
      sp.novel = false;
    else
      ++sp.age;
  }
}

// The genome a task's goal test (Task::solves) examines this generation, as NEAT 1.2.1's non-Markov pole2_epoch
// chooses it: species in order of their best fitness now; a species that beat its best fitness ever is unchecked
// again; the champion of the first unchecked species (of the first species if all are checked), which is then checked.
std::size_t Neat::goal_candidate() {
  std::map<int, std::size_t> champion;  // species id → index of its best member
  for (std::size_t i = 0; i < population_.size(); ++i) {
    auto [it, fresh] = champion.try_emplace(population_[i].species, i);
    if (!fresh && population_[i].fitness > population_[it->second].fitness) it->second = i;
  }
  std::vector<Species*> order;
  for (auto& sp : species_)
    if (champion.contains(sp.id)) order.push_back(&sp);
  std::stable_sort(order.begin(), order.end(), [&](const Species* a, const Species* b) {
    return population_[champion.at(a->id)].fitness > population_[champion.at(b->id)].fitness;
  });
  for (Species* sp : order)
    if (population_[champion.at(sp->id)].fitness > sp->max_fitness_ever) sp->checked = false;
  auto first = std::find_if(order.begin(), order.end(), [](const Species* sp) { return !sp->checked; });
  Species* chosen = first != order.end() ? *first : order.front();
  chosen->checked = true;
  return champion.at(chosen->id);
}

GenerationReport Neat::run_generation(RunContext& ctx, int generation) {
  const auto g = static_cast<std::uint64_t>(generation);
  if (generation > 0) {
    Rng rng = Rng::stream(ctx.seed, {tag("neat/breed"), g});
    breed(rng);
    Rng point_rng = Rng::stream(ctx.seed, {tag("neat/points"), g});
    if (s_.fresh_points)
      points_.renew(starts_of(ctx.task, "neat"), point_rng);
    else if (s_.point_gap > 0)
      points_.replace(starts_of(ctx.task, "neat"), s_.point_gap, point_rng, s_.point_rules);
  }
  const std::uint64_t evaluations_before = ctx.evaluator.counts().evaluations;
  const OutcomeTable table = evaluate(ctx);
  if (s_.point_rules.needs_keys()) points_.score(table, starts_of(ctx.task, "neat"));
  // The champion rule names the champion; by default it is the fittest genome.
  std::size_t fittest = 0;
  double mean = 0.0;
  std::vector<double> fitness(population_.size());
  for (std::size_t i = 0; i < population_.size(); ++i) {
    fitness[i] = population_[i].fitness;
    mean += population_[i].fitness / static_cast<double>(population_.size());
    if (population_[i].fitness > population_[fittest].fitness) fittest = i;
  }
  std::size_t best = choose_champion(s_.champion.rule, table, points_.points(), ctx.task, fitness);
  if (s_.champion.rule == ChampionRule::Validation && generation + 1 == s_.generations) {
    const Starts& starts = starts_of(ctx.task, "neat");
    const auto validation = validation_points(starts, s_.champion.validation_points, ctx.seed);
    best = choose_on_validation(evaluate(ctx, validation), validation, starts, fitness);
  }
  if (s_.stop_when_solved) {
    // The first genome (in population order) with a solved outcome on the success point.
    const auto sp = ctx.task.success_point();
    for (std::size_t i = 0; sp && i < population_.size() && !solved_; ++i)
      for (std::size_t k = 0; k < table.num_points; ++k)
        if (points_.points()[k].point == *sp && table.at(i, k).solved) {
          best = i;
          solved_ = true;
          break;
        }
    // A goal that is a test of its own (the non-Markov double pole): one candidate a generation, counted as solved
    // at its own evaluation (NEAT 1.2.1: pop_size · (gen − 1) + the winner's number).
    if (!sp && !solved_ && ctx.task.has_goal()) {
      const std::size_t c = goal_candidate();
      if (ctx.task.solves(*population_[c].policy)) {
        best = c;
        solved_ = true;
        ctx.evaluator.record_solution(evaluations_before + (c + 1) * table.num_points);
      }
    }
  }
  champion_ = population_[best].policy;
  champion_id_ = population_[best].id;
  champion_fitness_ = population_[best].fitness;
  // The generation's best fitness: the champion's under the mean rule (where a solver named by stop_when_solved counts
  // as the best, as it always did), the fittest genome's under another rule.
  const double top = s_.champion.rule == ChampionRule::Mean ? champion_fitness_ : population_[fittest].fitness;
  if (top > highest_fitness_) {
    highest_fitness_ = top;
    highest_last_changed_ = 0;
  } else {
    ++highest_last_changed_;
  }
  double hidden = 0.0;
  for (const auto& o : population_) hidden += o.genome().hidden();
  return {top,
          mean,
          {{"species", static_cast<double>(species_.size())},
           {"mean_hidden_nodes", hidden / static_cast<double>(population_.size())},
           {"champion_hidden_nodes", static_cast<double>(champion_->genome().hidden())}}};
}

std::vector<std::shared_ptr<const Policy>> Neat::population() const {
  std::vector<std::shared_ptr<const Policy>> policies;
  policies.reserve(population_.size());
  for (const auto& o : population_) policies.push_back(o.policy);
  return policies;
}

std::vector<std::uint64_t> Neat::population_ids() const {
  std::vector<std::uint64_t> ids;
  ids.reserve(population_.size());
  for (const auto& o : population_) ids.push_back(o.id);
  return ids;
}

nlohmann::json Neat::save_state() const {
  nlohmann::json pop = nlohmann::json::array(), species = nlohmann::json::array();
  for (const auto& o : population_)
    pop.push_back({{"id", o.id}, {"species", o.species}, {"fitness", o.fitness}, {"genome", o.genome().to_json()}});
  for (const auto& sp : species_)
    species.push_back({{"id", sp.id},
                       {"age", sp.age},
                       {"age_of_last_improvement", sp.age_of_last_improvement},
                       {"max_fitness_ever", sp.max_fitness_ever},
                       {"representative", sp.representative.to_json()},
                       {"checked", sp.checked}});
  return {{"points", points_.to_json()},
          {"population", pop},
          {"species", species},
          {"tracker", tracker_.to_json()},
          {"next_id", next_id_},
          {"next_species", next_species_},
          {"highest_fitness", highest_fitness_},
          {"highest_last_changed", highest_last_changed_},
          {"champion", champion_ ? champion_->to_json() : nlohmann::json(nullptr)},
          {"champion_fitness", champion_fitness_},
          {"solved", solved_}};
}

void Neat::load_state(const nlohmann::json& state, RunContext& ctx) {
  check_champion_rule(s_.champion.rule, ctx.task, "neat");
  points_ = PointPopulation::from_json(state.at("points"), ctx.task);
  tracker_ = InnovationTracker::from_json(state.at("tracker"));
  next_id_ = json_int<std::uint64_t>(state.at("next_id"));
  next_species_ = json_int<int>(state.at("next_species"));
  highest_fitness_ = state.at("highest_fitness").get<double>();
  highest_last_changed_ = json_int<int>(state.at("highest_last_changed"));
  champion_fitness_ = state.at("champion_fitness").get<double>();
  solved_ = state.at("solved").get<bool>();
  species_.clear();
  for (const auto& sp : state.at("species"))
    species_.push_back({json_int<int>(sp.at("id")), json_int<int>(sp.at("age")),
                        json_int<int>(sp.at("age_of_last_improvement")), sp.at("max_fitness_ever").get<double>(),
                        Genome::from_json(sp.at("representative")),
                        sp.contains("checked") && sp.at("checked").get<bool>()});
  population_.clear();
  std::set<std::uint64_t> ids;
  for (const auto& o : state.at("population")) {
    const auto id = json_int<std::uint64_t>(o.at("id"));
    if (id >= next_id_ || !ids.insert(id).second)
      throw UsageError(fmt::format("neat checkpoint: organism id {} is repeated or not below next_id", id));
    Genome g = Genome::from_json(o.at("genome"));
    if (g.inputs() != ctx.task.observation_size() || g.outputs() != ctx.task.action_space().size())
      throw UsageError("neat checkpoint: a genome does not fit the task");
    const int sp = json_int<int>(o.at("species"));
    if (std::none_of(species_.begin(), species_.end(), [&](const Species& s) { return s.id == sp; }))
      throw UsageError(fmt::format("neat checkpoint: organism in unknown species {}", sp));
    population_.push_back({id, std::make_shared<NeatPolicy>(std::move(g), s_.bias), o.at("fitness").get<double>(), sp});
  }
  if (static_cast<int>(population_.size()) != s_.population) throw UsageError("neat checkpoint: wrong population size");
  champion_.reset();
  champion_id_.reset();
  // A checkpoint is written after a generation, so it always names a champion.
  champion_ = std::make_shared<const NeatPolicy>(NeatPolicy::load(state.at("champion")));
  if (champion_->observation_size() != ctx.task.observation_size() || !champion_->supports(ctx.task.action_space()))
    throw UsageError("neat checkpoint: the champion does not fit the task");
}

nlohmann::json Neat::summary_fields() const {
  int enabled = 0;
  for (const auto& c : champion_->genome().connections()) enabled += c.enabled ? 1 : 0;
  return {{"champion_hidden_nodes", champion_->genome().hidden()},
          {"champion_enabled_connections", enabled},
          {"species", species_.size()}};
}

std::vector<std::pair<std::string, std::string>> Neat::artifacts() const {
  if (!champion_) return {};
  return {{"champion.dot", champion_->genome().to_dot()}};
}

void register_neat(Registrar& r) {
  r.add_algorithm("neat", "NEAT (Stanley & Miikkulainen), as the C++ distribution 1.2.1, Table 3 parameters",
                  settings(), [](const Settings& s) { return std::make_unique<Neat>(s); });
  r.add_policy_kind({"neat_genome",
                     [](const nlohmann::json& j) -> std::unique_ptr<Policy> {
                       return std::make_unique<NeatPolicy>(NeatPolicy::load(j));
                     },
                     {}});
}

}  // namespace neuroevo::neat
