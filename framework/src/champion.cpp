#include "neuroevo/champion.hpp"

#include <algorithm>
#include <optional>
#include <stdexcept>
#include <tuple>
#include <utility>

#include <fmt/format.h>

#include "neuroevo/errors.hpp"
#include "neuroevo/evaluator.hpp"

namespace neuroevo {

namespace {

// The first of candidates 0 … n−1 with the largest key(c) (keys compare as tuples do).
template <class Key>
std::size_t first_best(std::size_t n, const Key& key) {
  std::size_t best = 0;
  auto best_key = key(0);
  for (std::size_t c = 1; c < n; ++c) {
    auto k = key(c);
    if (k > best_key) {
      best = c;
      best_key = std::move(k);
    }
  }
  return best;
}

std::size_t best_by_mean(std::span<const double> mean) {
  return first_best(mean.size(), [&](std::size_t c) { return mean[c]; });
}

// The first of `points` that is the task's success point.
std::optional<std::size_t> success_column(std::span<const IdentifiedPoint> points, const Task& task) {
  const auto sp = task.success_point();
  if (!sp) return std::nullopt;
  for (std::size_t k = 0; k < points.size(); ++k)
    if (points[k].point == *sp) return k;
  return std::nullopt;
}

}  // namespace

std::size_t choose_champion(ChampionRule rule, const OutcomeTable& table, std::span<const IdentifiedPoint> points,
                            const Task& task, std::span<const double> mean) {
  if (mean.empty()) throw std::invalid_argument("choose_champion: no candidates");
  if ((rule == ChampionRule::SuccessPoint || rule == ChampionRule::Solved) &&
      (table.num_candidates != mean.size() || table.num_points != points.size()))
    throw std::invalid_argument("choose_champion: the outcome table does not match the candidates and points");
  switch (rule) {
    case ChampionRule::Mean:
    case ChampionRule::Validation:  // between validations (choose_on_validation)
      return best_by_mean(mean);
    case ChampionRule::SuccessPoint: {
      const auto k = success_column(points, task);
      if (!k) return best_by_mean(mean);
      // Larger is better in every field: solved, fewer decisions, fitness, mean.
      const auto key = [&](std::size_t c) {
        const Outcome& o = table.at(c, *k);
        return std::make_tuple(o.solved, o.solved ? -o.steps : 0, o.fitness, mean[c]);
      };
      return first_best(mean.size(), key);
    }
    case ChampionRule::Solved: {
      const auto key = [&](std::size_t c) {
        int solved = 0;
        for (std::size_t k = 0; k < table.num_points; ++k) solved += table.at(c, k).solved ? 1 : 0;
        return std::make_pair(solved, mean[c]);
      };
      return first_best(mean.size(), key);
    }
  }
  return best_by_mean(mean);
}

std::vector<IdentifiedPoint> validation_points(const Starts& starts, int count, std::uint64_t seed) {
  // Point populations number their points from 1 up; these ids start far above any count of points a run makes.
  constexpr std::uint64_t first_id = std::uint64_t{1} << 62;
  Rng rng = Rng::stream(seed, {tag("champion/validation")});
  std::vector<IdentifiedPoint> points;
  points.reserve(static_cast<std::size_t>(std::max(count, 0)));
  for (int i = 0; i < count; ++i)
    points.push_back({first_id + static_cast<std::uint64_t>(i), starts.initial_point(rng)});
  return points;
}

std::size_t choose_on_validation(const OutcomeTable& validation, std::span<const IdentifiedPoint> points,
                                 const Starts& starts, std::span<const double> mean) {
  if (mean.empty()) throw std::invalid_argument("choose_on_validation: no candidates");
  if (validation.num_candidates != mean.size() || validation.num_points != points.size())
    throw std::invalid_argument("choose_on_validation: the outcome table does not match the candidates and points");
  std::vector<std::uint8_t> counts(points.size());
  for (std::size_t k = 0; k < points.size(); ++k) counts[k] = starts.test_point_counts(points[k].point) ? 1 : 0;
  const auto key = [&](std::size_t c) {
    int solved = 0;
    for (std::size_t k = 0; k < points.size(); ++k) solved += counts[k] != 0 && validation.at(c, k).solved ? 1 : 0;
    return std::make_tuple(solved, validation.mean_fitness(c), mean[c]);
  };
  return first_best(mean.size(), key);
}

void check_champion_rule(ChampionRule rule, const Task& task, const std::string& owner) {
  if (rule == ChampionRule::SuccessPoint && !task.success_point())
    throw UsageError(fmt::format(
        "{}: champion: success_point names the champion by its episode from the task's success point, and this task "
        "has none",
        owner));
  if (rule == ChampionRule::Validation && task.starts() == nullptr)
    throw UsageError(fmt::format(
        "{}: champion: validation draws its starts from the task's start distribution, and this task has none", owner));
}

}  // namespace neuroevo
