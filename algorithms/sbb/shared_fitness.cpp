#include "sbb/shared_fitness.hpp"

#include <algorithm>
#include <numeric>
#include <utility>

namespace neuroevo::sbb {

std::vector<double> shared_fitness(const OutcomeTable& t) {
  std::vector<double> column_sum(t.num_points, 0.0);
  for (std::size_t i = 0; i < t.num_candidates; ++i)
    for (std::size_t k = 0; k < t.num_points; ++k) column_sum[k] += t.at(i, k).fitness;
  std::vector<double> s(t.num_candidates, 0.0);
  for (std::size_t i = 0; i < t.num_candidates; ++i)
    for (std::size_t k = 0; k < t.num_points; ++k) {
      if (column_sum[k] <= 0.0) continue;
      const double share = t.at(i, k).fitness / column_sum[k];
      s[i] += share * share * share;
    }
  return s;
}

std::vector<double> solved_share(const OutcomeTable& t) {
  std::vector<int> solvers(t.num_points, 0);
  for (std::size_t i = 0; i < t.num_candidates; ++i)
    for (std::size_t k = 0; k < t.num_points; ++k) solvers[k] += t.at(i, k).solved ? 1 : 0;
  std::vector<double> c(t.num_candidates, 0.0);
  for (std::size_t i = 0; i < t.num_candidates; ++i)
    for (std::size_t k = 0; k < t.num_points; ++k)
      if (t.at(i, k).solved) c[i] += 1.0 / static_cast<double>(solvers[k]);
  return c;
}

std::vector<std::size_t> removal_order(const OutcomeTable& t, const std::vector<double>& shared, bool by_solved) {
  std::vector<std::size_t> order(t.num_candidates);
  std::iota(order.begin(), order.end(), std::size_t{0});
  if (by_solved) {
    const std::vector<double> solved = solved_share(t);
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
      return std::make_pair(solved[a], shared[a]) < std::make_pair(solved[b], shared[b]);
    });
  } else {
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return shared[a] < shared[b]; });
  }
  return order;
}

}  // namespace neuroevo::sbb
