#pragma once
// The host and symbiont variation operators of SBB (paper §2.3, docs/design.md §4 step 2). A child host starts as a
// copy of its parent's symbiont list; then
//   delete: remove a random member, repeat with probability p_md, p_md², … while size > 2;
//   add:    add a random existing symbiont not yet a member, repeat with p_ma, p_ma², … while size < ω;
//   modify: each member with probability p_mm (at least one) is replaced by a clone with a mutated program, whose
//           action is redrawn with probability p_mn.
// A host always keeps at least two distinct actions. Clones are new symbionts: they enter the population only
// through this child, so no existing host changes behaviour.
#include <cstdint>
#include <functional>
#include <vector>

#include "linear_gp/program.hpp"
#include "neuroevo/random.hpp"

namespace neuroevo::sbb {

// Values and defaults come from SBB's settings (sbb.cpp, the one place they are declared).
struct VariationRates {
  double p_md, p_ma, p_mm, p_mn;
  lgp::Program::MutationRates program;
  int max_host_size;  // ω
};

// What variation needs to know of the symbiont population.
struct SymbiontPool {
  // Ids of every symbiont that may be added to a host, in a fixed order.
  std::function<const std::vector<std::uint64_t>&()> ids;
  std::function<int(std::uint64_t)> action_of;
  // Creates a new symbiont cloned from `parent` with `program` and `action`; returns its id.
  std::function<std::uint64_t(std::uint64_t parent, lgp::Program program, int action)> clone;
  std::function<const lgp::Program&(std::uint64_t)> program_of;
  // Optional (unique_bids): mutates a freshly mutated program further until its bids differ from every symbiont's.
  std::function<void(lgp::Program&, Rng&)> make_unique;
};

// The three operators, in the order vary_host applies them; each changes `members` in place.
void delete_members(std::vector<std::uint64_t>& members, double p_md, const SymbiontPool& pool, Rng& rng);
void add_members(std::vector<std::uint64_t>& members, double p_ma, int max_host_size, const SymbiontPool& pool,
                 Rng& rng);
void modify_members(std::vector<std::uint64_t>& members, const VariationRates& rates, const lgp::Shape& shape,
                    int num_actions, SymbiontPool& pool, Rng& rng);

// Returns the child's member list.
std::vector<std::uint64_t> vary_host(const std::vector<std::uint64_t>& parent, const VariationRates& rates,
                                     const lgp::Shape& shape, int num_actions, SymbiontPool& pool, Rng& rng);

int distinct_actions(const std::vector<std::uint64_t>& members, const SymbiontPool& pool);

}  // namespace neuroevo::sbb
