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

namespace {

// The pieces' episodes in one lockstep batch of the task, lanes in piece order, each piece's policy with a controller
// of its own over its own lanes. Lanes never interact (a batch's width never changes a result), and each controller
// sees exactly the observations, active lanes and new trials the piece's own batch would show it, so every outcome
// is the one run_episodes gives for its piece alone.
void play_together(const Task& task, std::span<const EpisodeWork* const> pieces) {
  std::vector<Point> points;
  for (const EpisodeWork* w : pieces) points.insert(points.end(), w->points.begin(), w->points.end());
  const ActionSpace space = task.action_space();
  const auto batch = task.start(points);
  struct Seat {
    std::size_t first, lanes;
    std::unique_ptr<Controller> controller;
    ActionBatch actions;
    Observations observations;
  };
  std::vector<Seat> seats;
  seats.reserve(pieces.size());
  std::size_t first = 0;
  for (const EpisodeWork* w : pieces) {
    const std::size_t lanes = w->points.size();
    seats.push_back({first, lanes, w->policy->controller(static_cast<int>(lanes)),
                     ActionBatch(space, static_cast<int>(lanes)), Observations()});
    first += lanes;
  }
  ActionBatch all(space, batch->lanes());
  std::vector<Seat*> playing;  // seats with a running lane (a finished episode never runs again)
  for (Seat& seat : seats) playing.push_back(&seat);
  while (batch->any_active()) {
    const auto active = batch->active();
    const auto fresh = batch->new_trial();
    const Observations& obs = batch->observations();
    std::erase_if(playing, [&](const Seat* seat) {
      const auto mine = active.subspan(seat->first, seat->lanes);
      return std::none_of(mine.begin(), mine.end(), [](std::uint8_t a) { return a != 0; });  // its batch ended
    });
    for (Seat* p : playing) {
      Seat& seat = *p;
      const auto mine = active.subspan(seat.first, seat.lanes);
      if (!fresh.empty()) seat.controller->flush(fresh.subspan(seat.first, seat.lanes));
      seat.observations = obs.middleRows(static_cast<Eigen::Index>(seat.first), static_cast<Eigen::Index>(seat.lanes));
      seat.controller->act(seat.observations, mine, seat.actions);
      if (space.is_discrete())
        std::copy(seat.actions.index.begin(), seat.actions.index.end(),
                  all.index.begin() + static_cast<std::ptrdiff_t>(seat.first));
      else
        all.values.middleRows(static_cast<Eigen::Index>(seat.first), static_cast<Eigen::Index>(seat.lanes)) =
            seat.actions.values;
    }
    batch->step(all);
  }
  for (std::size_t i = 0; i < pieces.size(); ++i)
    for (std::size_t k = 0; k < seats[i].lanes; ++k)
      pieces[i]->outcomes[k] = batch->outcome(static_cast<int>(seats[i].first + k));
}

}  // namespace

void Evaluator::simulate(std::span<const EpisodeWork> work) const {
  // The widest pieces go first and each piece is a task of its own, so that the threads finish close together.
  // Pieces narrower than a vector register (a policy on one or a few distinct points, as NEAT's on XOR and the
  // pole) share a batch of up to batch_width lanes with their neighbours in that order, so that the task's kernel
  // runs across policies: the same outcomes (play_together).
  for (const EpisodeWork& piece : work)
    if (piece.points.size() != piece.outcomes.size())
      throw std::invalid_argument("Evaluator::simulate: a piece's outcomes differ in size from its points");
  std::vector<std::size_t> order(work.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t x, std::size_t y) { return work[x].points.size() > work[y].points.size(); });
  const auto width = static_cast<std::size_t>(batch_width_);
  std::vector<std::pair<std::size_t, std::size_t>> units;  // [begin, end) in `order`
  std::size_t lanes = 0;
  for (std::size_t p = 0; p < order.size(); ++p) {
    const std::size_t n = work[order[p]].points.size();
    const bool narrow = n < simd::kWidth;
    if (narrow && !units.empty() && lanes > 0 && lanes + n <= width) {
      ++units.back().second;
      lanes += n;
      continue;
    }
    units.emplace_back(p, p + 1);
    lanes = narrow ? n : 0;
  }
  arena_->arena.execute([&] {
    tbb::parallel_for(
        tbb::blocked_range<std::size_t>(0, units.size(), 1),
        [&](const tbb::blocked_range<std::size_t>& range) {
          std::vector<const EpisodeWork*> group;
          for (std::size_t u = range.begin(); u != range.end(); ++u) {
            const auto [begin, end] = units[u];
            if (end - begin == 1) {
              const EpisodeWork& piece = work[order[begin]];
              const auto got = run_episodes(task_, *piece.policy, piece.points, batch_width_);
              std::copy(got.begin(), got.end(), piece.outcomes.begin());
              continue;
            }
            group.clear();
            for (std::size_t p = begin; p < end; ++p) group.push_back(&work[order[p]]);
            play_together(task_, group);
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
