#include "sbb/variation.hpp"

#include <algorithm>
#include <set>

namespace neuroevo::sbb {

int distinct_actions(const std::vector<std::uint64_t>& members, const SymbiontPool& pool) {
  std::set<int> actions;
  for (auto id : members) actions.insert(pool.action_of(id));
  return static_cast<int>(actions.size());
}

void delete_members(std::vector<std::uint64_t>& child, double p_md, const SymbiontPool& pool, Rng& rng) {
  // Remove a random member, then again with probability p_md, p_md², …, while size > 2 and never leaving fewer
  // than two distinct actions.
  double b = 1.0;
  while (child.size() > 2 && rng.uniform() < b) {
    std::vector<std::size_t> removable;
    for (std::size_t i = 0; i < child.size(); ++i) {
      auto rest = child;
      rest.erase(rest.begin() + static_cast<std::ptrdiff_t>(i));
      if (distinct_actions(rest, pool) >= 2) removable.push_back(i);
    }
    if (removable.empty()) break;
    child.erase(child.begin() + static_cast<std::ptrdiff_t>(removable[rng.below(removable.size())]));
    b *= p_md;
  }
}

void add_members(std::vector<std::uint64_t>& child, double p_ma, int max_host_size, const SymbiontPool& pool,
                 Rng& rng) {
  // Add a random existing symbiont not yet a member, then again with probability p_ma, p_ma², …, while size < ω.
  double b = 1.0;
  while (static_cast<int>(child.size()) < max_host_size && rng.uniform() < b) {
    std::vector<std::uint64_t> candidates;
    for (auto id : pool.ids())
      if (std::find(child.begin(), child.end(), id) == child.end()) candidates.push_back(id);
    if (candidates.empty()) break;
    child.push_back(candidates[rng.below(candidates.size())]);
    b *= p_ma;
  }
}

void modify_members(std::vector<std::uint64_t>& child, const VariationRates& rates, const lgp::Shape& shape,
                    int num_actions, SymbiontPool& pool, Rng& rng) {
  // Each member with probability p_mm (at least one) is replaced by a clone with a mutated program; with
  // probability p_mn the clone gets another action, unless that would leave the host with a single action.
  std::vector<std::size_t> chosen;
  for (std::size_t i = 0; i < child.size(); ++i)
    if (rng.bernoulli(rates.p_mm)) chosen.push_back(i);
  if (chosen.empty()) chosen.push_back(rng.below(child.size()));
  for (std::size_t i : chosen) {
    const std::uint64_t parent_id = child[i];
    lgp::Program program = pool.program_of(parent_id);
    program.mutate(shape, rates.program, rng);
    if (pool.make_unique) pool.make_unique(program, rng);  // SCM's genTeams: before the action is redrawn
    int action = pool.action_of(parent_id);
    if (num_actions > 1 && rng.bernoulli(rates.p_mn)) {
      const int old = action;
      action = static_cast<int>(rng.below(static_cast<std::uint64_t>(num_actions - 1)));
      if (action >= old) ++action;  // uniformly among the other actions
      std::set<int> actions{action};
      for (std::size_t j = 0; j < child.size(); ++j)
        if (j != i) actions.insert(pool.action_of(child[j]));
      if (actions.size() < 2) action = old;
    }
    child[i] = pool.clone(parent_id, std::move(program), action);
  }
}

std::vector<std::uint64_t> vary_host(const std::vector<std::uint64_t>& parent, const VariationRates& rates,
                                     const lgp::Shape& shape, int num_actions, SymbiontPool& pool, Rng& rng) {
  std::vector<std::uint64_t> child = parent;
  delete_members(child, rates.p_md, pool, rng);
  add_members(child, rates.p_ma, rates.max_host_size, pool, rng);
  modify_members(child, rates, shape, num_actions, pool, rng);
  return child;
}

}  // namespace neuroevo::sbb
