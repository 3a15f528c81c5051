#pragma once
// The task interface, in the shape of Gymnasium's environments: a task declares its observation size and its action
// space (discrete n, or a box of bounded real values), and runs episodes from start points with one `step`.
//
// Required of every task: observation_size, action_space, max_steps, start. Optional capabilities, which only the
// tasks that have them implement:
//   starts()         a start distribution (initial points, offspring of surviving points, a test set): what a point
//                    population draws from (SBB, NEAT). A task without one runs every episode from its own start.
//   success_point()  the start whose solved outcome means the task is solved (docs/design.md §2 `solved`).
//   has_goal(), solves()  the goal as a test of its own, for a task whose training episodes never say "solved" (the
//                    non-Markov double pole); by default the goal is the success point's episode.
//   report()         values for a champion after training: metrics for summary.json, named tables (the runner writes
//                    each as <name>.csv) and a headline. A task never writes files itself.
//
// Episodes run as batches in lockstep (docs/design.md §8): `Task::start` opens one EpisodeBatch for many start points,
// whose observations are stored structure-of-arrays (one contiguous column per observation feature across lanes), and
// every `step` advances all lanes that are still running. A single episode is a batch of one, so there is one
// definition of each task's dynamics.
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "neuroevo/random.hpp"

namespace neuroevo {

class Policy;

// A start configuration of a task (the paper's "point"): a short vector whose meaning the task defines. The empty
// point is the start of a task without a start distribution.
struct Point {
  std::vector<double> values;
  friend bool operator==(const Point&, const Point&) = default;
  friend auto operator<=>(const Point&, const Point&) = default;  // NOLINT(modernize-use-nullptr): clang-tidy 14 bug
};

// What an episode amounted to: the task's outcome G(policy, point), whether it reached the task's goal, and the
// number of decisions taken.
struct Outcome {
  double fitness = 0.0;
  bool solved = false;
  int steps = 0;
  friend bool operator==(const Outcome&, const Outcome&) = default;
};

// lanes × features; column j holds feature j of every lane contiguously.
using Observations = Eigen::Array<double, Eigen::Dynamic, Eigen::Dynamic>;

// What a task accepts per decision (Gymnasium's Discrete and Box spaces).
struct ActionSpace {
  enum class Kind { Discrete, Box };
  Kind kind = Kind::Discrete;
  // Discrete: what each of the n actions means to a user (e.g. the torques -1, 0, +1); action files name actions by
  // these values. Box: empty.
  std::vector<double> labels;
  // Box: the bounds of each dimension (low[i] ≤ high[i]). Discrete: empty.
  std::vector<double> low, high;

  static ActionSpace discrete(std::vector<double> labels);
  static ActionSpace box(std::vector<double> low, std::vector<double> high);
  bool is_discrete() const { return kind == Kind::Discrete; }
  // Discrete: the number of actions n. Box: the dimension.
  int size() const;
  // "discrete(3): -1, 0, 1" or "box(1): [0, 1]".
  std::string describe() const;
  friend bool operator==(const ActionSpace&, const ActionSpace&) = default;
};

// The actions of every lane of a batch for one decision: `index` for a discrete space, `values` (lanes × dimension)
// for a box. Only the rows of active lanes are read.
struct ActionBatch {
  ActionBatch(ActionSpace space, int lanes);
  ActionSpace space;
  std::vector<int> index;
  Observations values;
};

class EpisodeBatch {
 public:
  virtual ~EpisodeBatch() = default;
  virtual int lanes() const = 0;
  // Observation of every lane (lanes × observation_size). Rows of finished lanes hold their last observation.
  virtual const Observations& observations() const = 0;
  // 1 while a lane's episode is running, 0 once it has ended (terminated or truncated).
  virtual std::span<const std::uint8_t> active() const = 0;
  bool any_active() const;
  // Advances every active lane by one decision.
  virtual void step(const ActionBatch& actions) = 0;
  // Lanes whose next decision begins a new trial of the episode (XOR's next pattern): a stateful policy forgets what it
  // carried for them (NEAT flushes its network), as at the start of an episode. Empty, the default: an episode is
  // one trial.
  virtual std::span<const std::uint8_t> new_trial() const { return {}; }
  // Reward of the last decision of a lane.
  virtual double last_reward(int lane) const = 0;
  virtual Outcome outcome(int lane) const = 0;
  // Per-decision diagnostics for trajectories (`neuroevo simulate`): names, and the values after the last decision.
  virtual std::vector<std::string> info_names() const { return {}; }
  virtual void info(int /*lane*/, std::span<double> /*out*/) const {}
};

// The start-distribution capability (paper §2.2.1): what a point population draws its points from.
class Starts {
 public:
  virtual ~Starts() = default;
  // A new point for the initial sample, and a new point given the surviving points (non-empty).
  virtual Point initial_point(Rng& rng) const = 0;
  virtual Point offspring_point(std::span<const Point> survivors, Rng& rng) const = 0;
  // The fixed test set a champion is judged on after training (may be empty).
  virtual std::vector<Point> test_points() const { return {}; }
  // Whether a test point counts in the generalization score (the Acrobot leaves out the starts a policy solves by
  // doing nothing). Every test point counts by default.
  virtual bool test_point_counts(const Point& /*p*/) const { return true; }
  // A start point from the command line (`simulate --start`): comma-separated numbers by default; throws UsageError.
  virtual Point parse_point(const std::string& text) const;
  // Throws UsageError unless `p` is a point this distribution could have made (a checkpoint's points are checked
  // before a run uses them). Accepts any point by default.
  virtual void check_point(const Point& /*p*/) const {}

  // Names of a point's values, the first columns of champion_test.csv (v0, v1, … when empty, the default).
  virtual std::vector<std::string> point_names() const { return {}; }
  // The distance between two points, for the point-selection key (PointRules: the nearest-neighbour term of SCM's
  // point key) and the test-set coverage below. Euclidean over the values by default (a missing value counts as 0).
  virtual double distance(const Point& a, const Point& b) const;
  // A test point is "covered" by a set of training points when one of them lies within this distance of it. No
  // radius (the default) means the task reports no coverage.
  virtual std::optional<double> coverage_radius() const { return std::nullopt; }
  // Measures of how a set of training points spreads over the task's starts, as (column name, value) pairs logged
  // in generations.csv every generation (the runner adds `points_distinct` and, with a coverage radius,
  // `points_test_coverage` itself). None by default.
  virtual std::vector<std::pair<std::string, double>> spread(std::span<const Point> /*points*/) const { return {}; }
};

// The share of the counted test points (test_point_counts) within coverage_radius of one of `points`; nullopt
// without a radius or counted test points.
std::optional<double> test_coverage(const Starts& starts, std::span<const Point> points);
// How many different value vectors `points` holds.
std::size_t distinct_points(std::span<const Point> points);

// A table a report hands to the runner, written as CSV (a header, then one row per entry; numbers as the shortest
// text that reads back the same).
struct Table {
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;
};

// A picture of a finished run that the task knows how to draw: `script` is a Python file with
//     def draw(run_dir: pathlib.Path, out: pathlib.Path, task: dict) -> None
// (task: the task section of the run's config), found next to the plug-in's file (a built-in task's, in the
// pictures folder of neuroevo's scripts). The runner lists them in pictures.json; `neuroevo.analysis.run` (and
// scripts/plot_run.py) draws them.
struct Picture {
  std::string file;    // e.g. "truck_path.png", written into the run folder
  std::string script;  // e.g. "truck_pictures.py"
};

struct TaskReport {
  nlohmann::json metrics = nlohmann::json::object();  // merged into summary.json
  std::vector<std::pair<std::string, Table>> tables;  // written as <name>.csv next to summary.json
  std::string headline;                               // printed at the end of a run (may be several lines)
};

// The bounds of the observations, as Gymnasium's Box declares them: every observation of an episode from the task's
// own starts lies in [low[j], high[j]] (±infinity: unbounded). The conformance test checks them.
struct ObservationBounds {
  std::vector<double> low, high;
};

class Task {
 public:
  virtual ~Task() = default;

  virtual int observation_size() const = 0;
  virtual std::vector<std::string> observation_names() const;
  // Unbounded in every dimension by default.
  virtual ObservationBounds observation_bounds() const;
  virtual ActionSpace action_space() const = 0;
  // Every episode ends after at most this many decisions.
  virtual int max_steps() const = 0;
  // Bounds of the per-decision reward and of the outcome fitness.
  virtual std::pair<double, double> fitness_range() const { return {0.0, 1.0}; }

  virtual std::unique_ptr<EpisodeBatch> start(std::span<const Point> points) const = 0;

  // Optional capabilities (see the top of this file).
  virtual const Starts* starts() const { return nullptr; }
  virtual std::optional<Point> success_point() const { return std::nullopt; }
  // Whether the task has a goal, and whether `policy` reaches it: by default the success point's episode is solved.
  // A task whose goal is a test of its own overrides both; its episodes are diagnostics, never evaluations.
  virtual bool has_goal() const { return success_point().has_value(); }
  virtual bool solves(const Policy& policy) const;
  // Whether solves() is the default test, the success point's episode (true when there is a success point). The runner
  // then takes the outcome its evaluator already holds for the champion on that point instead of replaying the
  // episode. A task that overrides solves() overrides this to return false (or its inner task's answer).
  virtual bool goal_is_success_point() const { return success_point().has_value(); }
  virtual TaskReport report(const Policy& /*champion*/) const { return {}; }
  virtual std::vector<Picture> pictures() const { return {}; }
};

// Plays an open batch to its end with a fresh controller of `policy` acting in `space`; the outcomes of its lanes.
std::vector<Outcome> play_batch(const Policy& policy, EpisodeBatch& batch, const ActionSpace& space);

// The episodes of one policy within a batch shared with other policies (run_together).
struct PolicyEpisodes {
  const Policy* policy = nullptr;
  std::span<const Point> points;
};

// Plays the episodes of several policies in one lockstep batch (their points one after another): each policy's
// controller sees only its own lanes, so every outcome is the one a batch of that policy alone gives (tasks never let
// lanes interact), while the vector registers fill with the lanes of all of them. The outcomes in order.
std::vector<Outcome> run_together(const Task& task, std::span<const PolicyEpisodes> groups);

// Runs `policy` on each point (a lockstep batch, chunked to `batch_width` lanes) and returns the outcomes in order.
std::vector<Outcome> run_episodes(const Task& task, const Policy& policy, std::span<const Point> points,
                                  int batch_width = 64);

// Whether `policy` solves the task's success point (false for a task without one): Task::solves by default.
bool solves_success_point(const Task& task, const Policy& policy);

// The points a task's episodes start from when no point population chooses them: its test set, or the task's own
// start (the empty point) when it has no start distribution.
std::vector<Point> default_points(const Task& task);

}  // namespace neuroevo
