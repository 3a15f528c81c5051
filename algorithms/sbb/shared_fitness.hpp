#pragma once
// Competitive fitness sharing (paper Eq. 1): s_i = Σ_k ( G(h_i, p_k) / Σ_j G(h_j, p_k) )³.
// A point no host scores on (Σ_j G = 0) contributes nothing.
#include <vector>

#include "neuroevo/evaluator.hpp"

namespace neuroevo::sbb {

std::vector<double> shared_fitness(const OutcomeTable& outcomes);

}  // namespace neuroevo::sbb
