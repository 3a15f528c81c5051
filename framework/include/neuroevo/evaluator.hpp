#pragma once
// The evaluator: outcomes G(policy, point) for many (policy, point) pairs, computed in parallel with TBB.
//
//  - Caching: an outcome is kept per (policy id, point id), so a pair that has not changed is never replayed; a pair
//    counts once in `evaluations` (the paper's count of outcomes computed).
//  - Identical points (e.g. several copies of the swing-up start) share one simulated episode per policy: episodes
//    are also cached per (policy id, point value); `episodes` counts the episodes actually simulated.
//  - Determinism: each episode batch writes to its own slots, counters are summed after the parallel section, and
//    every order-dependent quantity (evaluations_to_solve) is defined by the (policy, point) order of the request.
//    The result never depends on the thread count.
//  - Where the episodes run: on this process's TBB threads, unless an EpisodeBackend is set (the host's MPI backend
//    sends shares of every request to other processes). A piece of work gives the same outcomes wherever it runs, so
//    a backend never changes a result.
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <span>
#include <unordered_map>
#include <vector>

#include <nlohmann/json.hpp>

#include "neuroevo/point_population.hpp"
#include "neuroevo/policy.hpp"
#include "neuroevo/task.hpp"

namespace neuroevo {

// A policy to evaluate and the id its outcomes are cached under (ids are never reused within a run).
struct Candidate {
  std::uint64_t id = 0;
  const Policy* policy = nullptr;
};

struct EvaluationCounts {
  std::uint64_t evaluations = 0;                      // (policy, point) outcomes computed
  std::uint64_t episodes = 0;                         // episodes simulated
  std::uint64_t simulation_steps = 0;                 // decisions simulated
  std::optional<std::uint64_t> evaluations_to_solve;  // `evaluations` when the first solving outcome appeared
};

// outcomes[c * num_points + k] for candidate c and point k.
struct OutcomeTable {
  std::size_t num_candidates = 0;
  std::size_t num_points = 0;
  std::vector<Outcome> outcomes;
  const Outcome& at(std::size_t c, std::size_t k) const { return outcomes[c * num_points + k]; }
  // The mean outcome fitness of candidate c over the points (0 without points).
  double mean_fitness(std::size_t c) const;
};

// One piece of episode work: `policy` on every point of `points`, the outcomes written to `outcomes` (same size).
// `policy_id` is the candidate's id when the policy came from `evaluate` (an id always names the same policy within
// a run, so a backend may keep the policy under it); empty for `judge`'s diagnostic episodes.
struct EpisodeWork {
  const Policy* policy = nullptr;
  std::span<const Point> points;
  std::span<Outcome> outcomes;
  std::optional<std::uint64_t> policy_id;
};

class Evaluator;

// Runs an evaluator's episode work somewhere: a backend may send pieces to other processes and run the rest with
// `local.simulate`. It must fill every piece's outcomes before it returns. Called from the thread that called
// Evaluator::evaluate or judge, between parallel phases.
class EpisodeBackend {
 public:
  virtual ~EpisodeBackend() = default;
  virtual void run(std::span<const EpisodeWork> work, const Evaluator& local) = 0;
  // The evaluator dropped every policy id not in `live` (Evaluator::retain): a backend keeping policies by id may too.
  virtual void retain(std::span<const std::uint64_t> /*live*/) {}
};

class Evaluator {
 public:
  // threads = 0: all cores. batch_width: lanes per lockstep batch.
  Evaluator(const Task& task, int threads, int batch_width = 64);
  ~Evaluator();
  Evaluator(const Evaluator&) = delete;
  Evaluator& operator=(const Evaluator&) = delete;

  // Outcomes of every candidate on every point (candidate-major). Candidate ids must be distinct within one call
  // (std::invalid_argument otherwise); the per-candidate bookkeeping runs in parallel as the episodes do.
  OutcomeTable evaluate(std::span<const Candidate> candidates, std::span<const IdentifiedPoint> points);

  // Drops cached outcomes of every policy not in `live_policies` and of every point not in `live_points`.
  void retain(std::span<const std::uint64_t> live_policies, std::span<const IdentifiedPoint> live_points);

  // Diagnostic episodes (a test set after training, a champion every N generations): every policy on every point,
  // in parallel within this evaluator's threads, in lockstep batches. Never counted and never cached; the result is
  // policy-major (outcomes[i * points.size() + k] for policy i on point k) and the same at any thread count.
  std::vector<Outcome> judge(std::span<const Policy* const> policies, std::span<const Point> points) const;
  // The same, where policy i was evaluated under ids[i] (ids empty: none was): an outcome this evaluator holds for
  // that id and point value is taken instead of replaying its episode, which would give the same outcome (an episode
  // depends only on the policy, the point and the task). Still never counted.
  std::vector<Outcome> judge(std::span<const Policy* const> policies, std::span<const Point> points,
                             std::span<const std::uint64_t> ids) const;

  // Runs the pieces on this evaluator's threads (widest first, one task per piece), whatever the backend.
  void simulate(std::span<const EpisodeWork> work) const;
  // Sends the episode work of later requests through `backend` (nullptr: this process's threads). Not owned.
  void set_backend(EpisodeBackend* backend) { backend_ = backend; }
  bool has_backend() const { return backend_ != nullptr; }
  int batch_width() const { return batch_width_; }

  const EvaluationCounts& counts() const { return counts_; }
  // Records that a solving policy exists now (found outside `evaluate`, e.g. the champion checked on the task's
  // success point): sets evaluations_to_solve to the current count unless it is already set.
  void record_solution();
  // The same at a given count (≤ the current one): an algorithm that knows which of its evaluations found the
  // solver (NEAT 1.2.1 counts up to the winner within its generation).
  void record_solution(std::uint64_t at_evaluations);
  int threads() const { return threads_; }
  const Task& task() const { return task_; }

  // Cache and counters, for checkpoints: a resumed run computes exactly what an uninterrupted one would.
  nlohmann::json save() const;
  void load(const nlohmann::json& j);

 private:
  struct PolicyCache {
    std::map<std::uint64_t, Outcome> by_point_id;
    std::map<Point, Outcome> by_value;
  };
  const Task& task_;
  int threads_;
  int batch_width_;
  struct Arena;  // the TBB arena limiting parallelism to `threads`
  std::unique_ptr<Arena> arena_;
  std::unordered_map<std::uint64_t, PolicyCache> cache_;
  EvaluationCounts counts_;
  std::optional<Point> success_point_;
  EpisodeBackend* backend_ = nullptr;

  void dispatch(std::span<const EpisodeWork> work) const;
};

}  // namespace neuroevo
