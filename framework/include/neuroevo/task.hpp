#pragma once
// The task interface: episodes from a start point, a discrete action set, a per-decision reward and an episode
// outcome; the task's point-population routines (initial sample, offspring of surviving points) and its test set.
//
// Episodes run as batches in lockstep (SPEC §8): `Task::start` opens one EpisodeBatch for many start points, whose
// observations are stored structure-of-arrays (one contiguous column per observation feature across lanes), and every
// `step` advances all lanes that are still running. A single episode is a batch of one, so there is one definition of
// each task's dynamics.
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "neuroevo/random.hpp"

namespace neuroevo {

class Policy;

// A start configuration of a task (the paper's "point"): a short vector whose meaning the task defines.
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

class EpisodeBatch {
 public:
  virtual ~EpisodeBatch() = default;
  virtual int lanes() const = 0;
  // Observation of every lane (lanes × observation_size). Rows of finished lanes hold their last observation.
  virtual const Observations& observations() const = 0;
  // 1 while a lane's episode is running, 0 once it has ended (terminated or truncated).
  virtual std::span<const std::uint8_t> active() const = 0;
  bool any_active() const;
  // Advances every active lane by one decision; actions[i] in [0, num_actions) is read for active lanes only.
  virtual void step(std::span<const int> actions) = 0;
  // For tasks with continuous actions (Task::continuous_actions): outputs is lanes × num_actions, each value in
  // [0, 1] (a network's output activations); rows of inactive lanes are ignored.
  virtual void step_continuous(const Observations& outputs);
  // Reward of the last decision of a lane.
  virtual double last_reward(int lane) const = 0;
  virtual Outcome outcome(int lane) const = 0;
  // Per-decision diagnostics for trajectories (`neuroevo simulate`): names, and the values after the last decision.
  virtual std::vector<std::string> info_names() const { return {}; }
  virtual void info(int /*lane*/, std::span<double> /*out*/) const {}
};

class Task {
 public:
  virtual ~Task() = default;

  virtual int observation_size() const = 0;
  virtual std::vector<std::string> observation_names() const;
  // Discrete tasks: the number of actions. Continuous tasks: the number of action values per decision.
  virtual int num_actions() const = 0;
  // True when the task takes num_actions() real values in [0, 1] per decision (EpisodeBatch::step_continuous)
  // instead of one discrete action; such tasks need policies that produce values (Controller::act_continuous).
  virtual bool continuous_actions() const { return false; }
  // What each discrete action means to a user (e.g. the torque -1, 0, +1); action files name actions by these values.
  virtual std::vector<double> action_values() const = 0;
  // Every episode ends after at most this many decisions.
  virtual int max_steps() const = 0;
  // Bounds of the per-decision reward and of the outcome fitness.
  virtual double min_reward() const { return 0.0; }
  virtual double max_reward() const { return 1.0; }

  virtual std::unique_ptr<EpisodeBatch> start(std::span<const Point> points) const = 0;

  // Point population routines (paper §2.2.1): a new point for the initial sample, and a new point given the
  // surviving points (non-empty).
  virtual Point initial_point(Rng& rng) const = 0;
  virtual Point offspring_point(std::span<const Point> survivors, Rng& rng) const = 0;
  // The fixed test set a champion is judged on after training (may be empty).
  virtual std::vector<Point> test_points() const { return {}; }
  // The point whose solved outcome means the task is solved (SPEC §2 `solved`), if the task has such a criterion.
  virtual std::optional<Point> success_point() const { return std::nullopt; }

  // A start point from the command line (`simulate --start`); throws UsageError on bad text.
  virtual Point parse_point(const std::string& text) const;

  // Task-specific results for a champion, merged into summary.json (e.g. swing_up_steps). When `out_dir` is given the
  // task may also write files there (a trajectory). `headline` turns the report into the line printed at the end.
  virtual nlohmann::json report(const Policy& champion, const std::filesystem::path* out_dir) const;
  virtual std::string headline(const nlohmann::json& report) const;
};

// Runs `policy` on each point (a lockstep batch, chunked to `batch_width` lanes) and returns the outcomes in order.
std::vector<Outcome> run_episodes(const Task& task, const Policy& policy, std::span<const Point> points,
                                  int batch_width = 64);

}  // namespace neuroevo
