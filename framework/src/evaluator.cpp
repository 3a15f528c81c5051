#include "neuroevo/evaluator.hpp"
#include "neuroevo/json_int.hpp"
#include "neuroevo/policy.hpp"
#include "neuroevo/simd.hpp"

#include <algorithm>
#include <set>
#include <stdexcept>
#include <string>

#include <oneapi/tbb/blocked_range.h>
#include <oneapi/tbb/parallel_for.h>
#include <oneapi/tbb/task_arena.h>

namespace neuroevo {

double OutcomeTable::mean_fitness(std::size_t c) const {
  double sum = 0.0;
  for (std::size_t k = 0; k < num_points; ++k) sum += at(c, k).fitness;
  return sum / static_cast<double>(std::max<std::size_t>(num_points, 1));
}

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

  // Per candidate: the points it still needs (new ids), and among them the distinct values without a cached outcome,
  // which need episodes. Candidates own disjoint caches, so this bookkeeping runs in parallel like the episodes.
  struct Job {
    PolicyCache* cache = nullptr;
    std::vector<std::size_t> fresh;  // indices k of points new to this candidate, in request order
    std::vector<Point> points;       // values to simulate
    std::vector<Outcome> outcomes;
  };
  std::vector<Job> jobs(candidates.size());
  std::set<std::uint64_t> ids;
  for (std::size_t c = 0; c < candidates.size(); ++c) {
    if (!ids.insert(candidates[c].id).second)
      throw std::invalid_argument("Evaluator::evaluate: candidate id " + std::to_string(candidates[c].id) +
                                  " appears twice in one request");
    jobs[c].cache = &cache_[candidates[c].id];
  }

  arena_->arena.execute([&] {
    tbb::parallel_for(std::size_t{0}, jobs.size(), [&](std::size_t c) {
      Job& job = jobs[c];
      std::set<Point> scheduled;
      for (std::size_t k = 0; k < points.size(); ++k) {
        if (job.cache->by_point_id.contains(points[k].id)) continue;
        job.fresh.push_back(k);
        const Point& value = points[k].point;
        if (!job.cache->by_value.contains(value) && scheduled.insert(value).second) job.points.push_back(value);
      }
      job.outcomes.resize(job.points.size());
    });
  });

  // Episodes in pieces of at most batch_width_ lanes, so that two threads (or processes) share the work of one
  // policy too.
  std::vector<EpisodeWork> work;
  const auto width = static_cast<std::size_t>(batch_width_);
  for (std::size_t c = 0; c < jobs.size(); ++c) {
    const std::span<const Point> all(jobs[c].points);
    const std::span<Outcome> out(jobs[c].outcomes);
    for (std::size_t first = 0; first < all.size(); first += width) {
      const std::size_t lanes = std::min(width, all.size() - first);
      work.push_back({candidates[c].policy, all.subspan(first, lanes), out.subspan(first, lanes), candidates[c].id});
    }
  }
  dispatch(work);

  arena_->arena.execute([&] {
    tbb::parallel_for(std::size_t{0}, jobs.size(), [&](std::size_t c) {
      Job& job = jobs[c];
      for (std::size_t i = 0; i < job.points.size(); ++i) job.cache->by_value.emplace(job.points[i], job.outcomes[i]);
      for (const std::size_t k : job.fresh)
        job.cache->by_point_id.emplace(points[k].id, job.cache->by_value.at(points[k].point));
      for (std::size_t k = 0; k < points.size(); ++k)
        table.outcomes[c * points.size() + k] = job.cache->by_point_id.at(points[k].id);
    });
  });

  // Counters in request order (candidate-major), whatever the thread count.
  for (std::size_t c = 0; c < jobs.size(); ++c) {
    for (const auto& o : jobs[c].outcomes) {
      ++counts_.episodes;
      counts_.simulation_steps += static_cast<std::uint64_t>(o.steps);
    }
    for (const std::size_t k : jobs[c].fresh) {
      ++counts_.evaluations;
      const Outcome& o = table.outcomes[c * points.size() + k];
      if (!counts_.evaluations_to_solve && success_point_ && o.solved && points[k].point == *success_point_)
        counts_.evaluations_to_solve = counts_.evaluations;
    }
  }
  return table;
}

std::vector<Outcome> Evaluator::judge(std::span<const Policy* const> policies, std::span<const Point> points) const {
  return judge(policies, points, {});
}

std::vector<Outcome> Evaluator::judge(std::span<const Policy* const> policies, std::span<const Point> points,
                                      std::span<const std::uint64_t> ids) const {
  if (!ids.empty() && ids.size() != policies.size())
    throw std::invalid_argument("Evaluator::judge: as many ids as policies, or none");
  std::vector<Outcome> outcomes(policies.size() * points.size());
  const auto width = static_cast<std::size_t>(batch_width_);
  std::vector<EpisodeWork> work;
  const std::span<Outcome> out(outcomes);
  // Per policy with a cache: the points it has no outcome for, and where those outcomes go.
  std::vector<std::vector<Point>> missing(policies.size());
  std::vector<std::vector<Outcome>> found(policies.size());
  std::vector<std::vector<std::size_t>> slots(policies.size());
  for (std::size_t i = 0; i < policies.size(); ++i) {
    const auto cached = ids.empty() ? cache_.end() : cache_.find(ids[i]);
    if (cached == cache_.end()) {
      for (std::size_t first = 0; first < points.size(); first += width) {
        const std::size_t lanes = std::min(width, points.size() - first);
        work.push_back(
            {policies[i], points.subspan(first, lanes), out.subspan(i * points.size() + first, lanes), std::nullopt});
      }
      continue;
    }
    for (std::size_t k = 0; k < points.size(); ++k) {
      if (const auto hit = cached->second.by_value.find(points[k]); hit != cached->second.by_value.end()) {
        outcomes[i * points.size() + k] = hit->second;
      } else {
        missing[i].push_back(points[k]);
        slots[i].push_back(i * points.size() + k);
      }
    }
    found[i].resize(missing[i].size());
    const std::span<const Point> all(missing[i]);
    const std::span<Outcome> got(found[i]);
    for (std::size_t first = 0; first < all.size(); first += width) {
      const std::size_t lanes = std::min(width, all.size() - first);
      work.push_back({policies[i], all.subspan(first, lanes), got.subspan(first, lanes), std::nullopt});
    }
  }
  dispatch(work);
  for (std::size_t i = 0; i < policies.size(); ++i)
    for (std::size_t j = 0; j < slots[i].size(); ++j) outcomes[slots[i][j]] = found[i][j];
  return outcomes;
}

void Evaluator::dispatch(std::span<const EpisodeWork> work) const {
  if (work.empty()) return;
  if (backend_ != nullptr)
    backend_->run(work, *this);
  else
    simulate(work);
}

void Evaluator::simulate(std::span<const EpisodeWork> work) const {
  for (const auto& piece : work)
    if (piece.points.size() != piece.outcomes.size())
      throw std::invalid_argument("Evaluator::simulate: a piece's outcomes differ in size from its points");
  // Pieces, widest first, packed first-fit into bundles of at most batch_width_ lanes: one lockstep batch holds the
  // episodes of several policies (run_together), so that narrow pieces (a swing-up host sees about 8 distinct points)
  // fill the vector registers. Each bundle is a task of its own, widest first, so that the threads finish close
  // together. Outcomes never depend on the packing.
  std::vector<std::size_t> order(work.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t x, std::size_t y) { return work[x].points.size() > work[y].points.size(); });
  const auto width = static_cast<std::size_t>(batch_width_);
  std::vector<std::vector<std::size_t>> bundles;
  std::vector<std::size_t> room;
  for (const std::size_t i : order) {
    std::size_t b = 0;
    while (b < bundles.size() && room[b] < work[i].points.size()) ++b;
    if (b == bundles.size()) {
      bundles.emplace_back();
      room.push_back(std::max(width, work[i].points.size()));
    }
    bundles[b].push_back(i);
    room[b] -= work[i].points.size();
  }
  arena_->arena.execute([&] {
    tbb::parallel_for(
        tbb::blocked_range<std::size_t>(0, bundles.size(), 1),
        [&](const tbb::blocked_range<std::size_t>& range) {
          for (std::size_t b = range.begin(); b != range.end(); ++b) {
            std::vector<PolicyEpisodes> groups;
            groups.reserve(bundles[b].size());
            for (const std::size_t i : bundles[b]) groups.push_back({work[i].policy, work[i].points});
            const auto got = run_together(task_, groups);
            auto next = got.begin();
            for (const std::size_t i : bundles[b]) {
              std::copy_n(next, work[i].points.size(), work[i].outcomes.begin());
              next += static_cast<std::ptrdiff_t>(work[i].points.size());
            }
          }
        },
        tbb::simple_partitioner());
  });
}

void Evaluator::record_solution() {
  record_solution(counts_.evaluations);
}

void Evaluator::record_solution(std::uint64_t at_evaluations) {
  if (!counts_.evaluations_to_solve) counts_.evaluations_to_solve = std::min(at_evaluations, counts_.evaluations);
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
  if (backend_ != nullptr) backend_->retain(live_policies);
  std::vector<PolicyCache*> caches;
  caches.reserve(cache_.size());
  for (auto& entry : cache_) caches.push_back(&entry.second);
  arena_->arena.execute([&] {
    tbb::parallel_for(std::size_t{0}, caches.size(), [&](std::size_t i) {
      std::erase_if(caches[i]->by_point_id, [&](const auto& e) { return !point_ids.contains(e.first); });
      std::erase_if(caches[i]->by_value, [&](const auto& e) { return !point_values.contains(e.first); });
    });
  });
}

namespace {

nlohmann::json outcome_to_json(const Outcome& o) {
  return nlohmann::json::array({o.fitness, o.solved, o.steps});
}
Outcome outcome_from_json(const nlohmann::json& j) {
  return {j.at(0).get<double>(), j.at(1).get<bool>(), json_int<int>(j.at(2))};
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
  counts_.evaluations = json_int<std::uint64_t>(j.at("evaluations"));
  counts_.episodes = json_int<std::uint64_t>(j.at("episodes"));
  counts_.simulation_steps = json_int<std::uint64_t>(j.at("simulation_steps"));
  if (!j.at("evaluations_to_solve").is_null())
    counts_.evaluations_to_solve = json_int<std::uint64_t>(j.at("evaluations_to_solve"));
  cache_.clear();
  for (const auto& p : j.at("cache")) {
    auto& cache = cache_[json_int<std::uint64_t>(p.at("id"))];
    for (const auto& e : p.at("by_point_id"))
      cache.by_point_id.emplace(json_int<std::uint64_t>(e.at(0)), outcome_from_json(e.at(1)));
    for (const auto& e : p.at("by_value"))
      cache.by_value.emplace(Point{e.at(0).get<std::vector<double>>()}, outcome_from_json(e.at(1)));
  }
}

}  // namespace neuroevo
