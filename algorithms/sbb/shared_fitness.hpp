#pragma once
// Competitive fitness sharing (paper Eq. 1): s_i = Σ_k ( G(h_i, p_k) / Σ_j G(h_j, p_k) )³.
// A point no host scores on (Σ_j G = 0) contributes nothing.
#include <cstddef>
#include <vector>

#include "neuroevo/evaluator.hpp"

namespace neuroevo::sbb {

std::vector<double> shared_fitness(const OutcomeTable& outcomes);

// Competitive fitness sharing on solved outcomes (Rosin & Belew 1997), `host_fitness: solved` (beyond the paper):
// c_i = Σ_k solved(h_i, p_k) / n_k, where n_k hosts solve p_k. A host earns a share of every point it solves, so one
// that solves many points, rare ones most of all, ranks high. A point no host solves contributes nothing.
std::vector<double> solved_share(const OutcomeTable& outcomes);

// The candidates from the first to go to the last (selection removes a prefix): by `shared` (Eq. 1) ascending, or,
// with `by_solved`, by the solved share first and `shared` among equal shares; ties keep the candidates' order (the
// older host goes first).
std::vector<std::size_t> removal_order(const OutcomeTable& outcomes, const std::vector<double>& shared, bool by_solved);

}  // namespace neuroevo::sbb
