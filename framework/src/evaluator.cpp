#include "neuroevo/evaluator.hpp"

#include <algorithm>
#include <set>

#include <oneapi/tbb/parallel_for.h>
#include <oneapi/tbb/task_arena.h>

namespace neuroevo {

struct Evaluator::Arena {
  tbb::task_arena arena;
  explicit Arena(int threads) : arena(threads) {}
};

Evaluator::Evaluator(const Task& task, int threads, int batch_width)
    : task_(task),
      threads_(threads > 0 ? threads : tbb::this_task_arena::max_concurrency()),
      batch_width_(std::max(batch_width, 1)),
      arena_(std::make_unique<Arena>(threads_)),
      success_point_(task.success_point()) {}

Evaluator::~Evaluator() = default;

OutcomeTable Evaluator::evaluate(std::span<const Candidate> candidates, std::span<const IdentifiedPoint> points) {
  OutcomeTable table{candidates.size(), points.size(), std::vector<Outcome>(candidates.size() * points.size())};

  // One job = the episodes one policy still needs, run as lockstep batches of at most batch_width_ lanes.
  struct Job {
    std::size_t candidate;
    std::vector<Point> points;
    std::vector<Outcome> outcomes;
  };
  std::vector<Job> jobs;
  // Pairs computed in this call, in request order, for `evaluations` and `evaluations_to_solve`.
  std::vector<std::pair<std::size_t, std::size_t>> fresh;

  for (std::size_t c = 0; c < candidates.size(); ++c) {
    auto& cache = cache_[candidates[c].id];
    std::set<Point> scheduled;
    Job job{c, {}, {}};
    for (std::size_t k = 0; k < points.size(); ++k) {
      if (cache.by_point_id.contains(points[k].id)) continue;
      fresh.emplace_back(c, k);
      const Point& value = points[k].point;
      if (!cache.by_value.contains(value) && scheduled.insert(value).second) job.points.push_back(value);
    }
    if (!job.points.empty()) jobs.push_back(std::move(job));
  }

  // Split big jobs so that two threads share the work of a single policy on many points too.
  std::vector<std::pair<std::size_t, std::size_t>> pieces;  // (job, first point)
  for (std::size_t j = 0; j < jobs.size(); ++j) {
    jobs[j].outcomes.resize(jobs[j].points.size());
    for (std::size_t first = 0; first < jobs[j].points.size(); first += static_cast<std::size_t>(batch_width_))
      pieces.emplace_back(j, first);
  }
  arena_->arena.execute([&] {
    tbb::parallel_for(std::size_t{0}, pieces.size(), [&](std::size_t p) {
      auto& job = jobs[pieces[p].first];
      const std::size_t first = pieces[p].second;
      const std::size_t n = std::min(static_cast<std::size_t>(batch_width_), job.points.size() - first);
      const auto outcomes = run_episodes(task_, *candidates[job.candidate].policy,
                                         std::span<const Point>(job.points).subspan(first, n), batch_width_);
      std::copy(outcomes.begin(), outcomes.end(), job.outcomes.begin() + static_cast<std::ptrdiff_t>(first));
    });
  });

  for (const auto& job : jobs) {
    auto& cache = cache_[candidates[job.candidate].id];
    for (std::size_t i = 0; i < job.points.size(); ++i) {
      cache.by_value.emplace(job.points[i], job.outcomes[i]);
      ++counts_.episodes;
      counts_.simulation_steps += static_cast<std::uint64_t>(job.outcomes[i].steps);
    }
  }
  for (const auto& [c, k] : fresh) {
    auto& cache = cache_[candidates[c].id];
    const Outcome& o = cache.by_value.at(points[k].point);
    cache.by_point_id.emplace(points[k].id, o);
    ++counts_.evaluations;
    if (!counts_.evaluations_to_solve && success_point_ && o.solved && points[k].point == *success_point_)
      counts_.evaluations_to_solve = counts_.evaluations;
  }
  for (std::size_t c = 0; c < candidates.size(); ++c) {
    const auto& cache = cache_.at(candidates[c].id);
    for (std::size_t k = 0; k < points.size(); ++k)
      table.outcomes[c * points.size() + k] = cache.by_point_id.at(points[k].id);
  }
  return table;
}

void Evaluator::record_solution() {
  if (!counts_.evaluations_to_solve) counts_.evaluations_to_solve = counts_.evaluations;
}

void Evaluator::retain(std::span<const std::uint64_t> live_policies, std::span<const IdentifiedPoint> live_points) {
  const std::set<std::uint64_t> policies(live_policies.begin(), live_policies.end());
  std::set<std::uint64_t> point_ids;
  std::set<Point> point_values;
  for (const auto& p : live_points) {
    point_ids.insert(p.id);
    point_values.insert(p.point);
  }
  std::erase_if(cache_, [&](const auto& entry) { return !policies.contains(entry.first); });
  for (auto& [id, cache] : cache_) {
    std::erase_if(cache.by_point_id, [&](const auto& e) { return !point_ids.contains(e.first); });
    std::erase_if(cache.by_value, [&](const auto& e) { return !point_values.contains(e.first); });
  }
}

namespace {

nlohmann::json outcome_to_json(const Outcome& o) {
  return nlohmann::json::array({o.fitness, o.solved, o.steps});
}
Outcome outcome_from_json(const nlohmann::json& j) {
  return {j.at(0).get<double>(), j.at(1).get<bool>(), j.at(2).get<int>()};
}

}  // namespace

nlohmann::json Evaluator::save() const {
  // Sorted by policy id so the checkpoint is the same bytes whatever the hash map's order.
  std::map<std::uint64_t, const PolicyCache*> sorted;
  for (const auto& [id, cache] : cache_) sorted.emplace(id, &cache);
  nlohmann::json policies = nlohmann::json::array();
  for (const auto& [id, cache] : sorted) {
    nlohmann::json by_id = nlohmann::json::array();
    for (const auto& [pid, o] : cache->by_point_id) by_id.push_back({pid, outcome_to_json(o)});
    nlohmann::json by_value = nlohmann::json::array();
    for (const auto& [p, o] : cache->by_value) by_value.push_back({p.values, outcome_to_json(o)});
    policies.push_back({{"id", id}, {"by_point_id", by_id}, {"by_value", by_value}});
  }
  nlohmann::json j = {{"evaluations", counts_.evaluations},
                      {"episodes", counts_.episodes},
                      {"simulation_steps", counts_.simulation_steps},
                      {"evaluations_to_solve", nullptr},
                      {"cache", policies}};
  if (counts_.evaluations_to_solve) j["evaluations_to_solve"] = *counts_.evaluations_to_solve;
  return j;
}

void Evaluator::load(const nlohmann::json& j) {
  counts_ = {};
  counts_.evaluations = j.at("evaluations").get<std::uint64_t>();
  counts_.episodes = j.at("episodes").get<std::uint64_t>();
  counts_.simulation_steps = j.at("simulation_steps").get<std::uint64_t>();
  if (!j.at("evaluations_to_solve").is_null())
    counts_.evaluations_to_solve = j.at("evaluations_to_solve").get<std::uint64_t>();
  cache_.clear();
  for (const auto& p : j.at("cache")) {
    auto& cache = cache_[p.at("id").get<std::uint64_t>()];
    for (const auto& e : p.at("by_point_id"))
      cache.by_point_id.emplace(e.at(0).get<std::uint64_t>(), outcome_from_json(e.at(1)));
    for (const auto& e : p.at("by_value"))
      cache.by_value.emplace(Point{e.at(0).get<std::vector<double>>()}, outcome_from_json(e.at(1)));
  }
}

}  // namespace neuroevo
