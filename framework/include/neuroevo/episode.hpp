#pragma once
// A task written as one episode, in Gymnasium's shape; the framework runs many of them as one EpisodeBatch.
//
// The task author writes an episode type E (a plain value: one lane's state) with four members,
//
//     void reset(const neuroevo::Point& start, neuroevo::Rng& rng);   // the episode from `start`
//     neuroevo::StepResult step(const neuroevo::Action& action);       // reward, terminated, truncated
//     void observe(std::span<double> out) const;                       // the observation (observation_size values)
//     neuroevo::EpisodeResult outcome() const;                         // fitness and solved, read when it ended
//
// and a task deriving from EpisodicTask<E> with the spaces, its two members beside Task's max_steps:
//
//     int observation_size() const;  ActionSpace action_space() const;   (and optionally observation_bounds())
//     E episode() const;             // a fresh episode carrying the task's settings (reset is called next)
//
// The framework keeps the lanes: which are running, their decision counts, the cut-off at max_steps() (an episode
// ends when step says terminated or truncated, or after max_steps decisions), the last rewards, and the outcomes
// (`steps` is the framework's count of decisions). Optional members of E, found when present:
//     bool new_trial() const;                       // the next decision starts a new trial (XOR's next pattern)
//     std::vector<std::string> info_names() const;  void info(std::span<double> out) const;   // trajectory columns
// `rng` is seeded from the start point's values alone, so an episode is the same on any lane, thread or process.
//
// Raw EpisodeBatch implementations stay for tasks whose episodes run as SIMD kernels across lanes (the Acrobot, the
// truck, the double pole, pinball).
#include <bit>
#include <concepts>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "neuroevo/random.hpp"
#include "neuroevo/task.hpp"

namespace neuroevo {

struct StepResult {
  double reward = 0.0;
  bool terminated = false;  // the episode reached an end of its own (a goal, a failure)
  bool truncated = false;   // the episode was cut off by the task (a limit other than max_steps)
};

struct EpisodeResult {
  double fitness = 0.0;
  bool solved = false;
};

// One lane's action: `index` for a discrete space, `values` (the space's dimension) for a box.
struct Action {
  int index = 0;
  std::span<const double> values;
};

template <class E>
concept EpisodeType = std::copy_constructible<E> &&
    requires(E e, const E c, const Point& p, Rng& rng, const Action& a, std::span<double> out) {
  {e.reset(p, rng)};
  { e.step(a) } -> std::same_as<StepResult>;
  {c.observe(out)};
  { c.outcome() } -> std::same_as<EpisodeResult>;
};

// The random stream of the episode from `start`: a function of its values only.
inline Rng episode_rng(const Point& start) {
  std::uint64_t h = 0xcbf29ce484222325ULL;  // FNV-1a over the values' bits
  for (const double v : start.values) {
    h ^= std::bit_cast<std::uint64_t>(v);
    h *= 0x100000001b3ULL;
  }
  return Rng::stream(h, {tag("episode")});
}

template <EpisodeType E>
class EpisodesBatch final : public EpisodeBatch {
 public:
  EpisodesBatch(E prototype, std::span<const Point> points, int observation_size, int max_steps)
      : max_steps_(max_steps),
        obs_(static_cast<Eigen::Index>(points.size()), observation_size),
        active_(points.size(), 1),
        fresh_(points.size(), 0),
        steps_(points.size(), 0),
        last_(points.size(), 0.0),
        row_(static_cast<std::size_t>(observation_size), 0.0) {
    episodes_.reserve(points.size());
    for (std::size_t i = 0; i < points.size(); ++i) {
      episodes_.push_back(prototype);
      Rng rng = episode_rng(points[i]);
      episodes_.back().reset(points[i], rng);
      observe(i);
    }
  }

  int lanes() const override { return static_cast<int>(episodes_.size()); }
  const Observations& observations() const override { return obs_; }
  std::span<const std::uint8_t> active() const override { return active_; }
  std::span<const std::uint8_t> new_trial() const override {
    if constexpr (requires(const E c) {
                    { c.new_trial() } -> std::convertible_to<bool>;
                  })
      return fresh_;
    else
      return {};
  }
  void step(const ActionBatch& actions) override {
    const bool discrete = actions.space.is_discrete();
    std::vector<double> values(discrete ? 0 : static_cast<std::size_t>(actions.values.cols()));
    for (std::size_t i = 0; i < episodes_.size(); ++i) {
      fresh_[i] = 0;
      if (active_[i] == 0) continue;
      Action a;
      if (discrete) {
        a.index = actions.index[i];
      } else {
        for (std::size_t j = 0; j < values.size(); ++j)
          values[j] = actions.values(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j));
        a.values = values;
      }
      const StepResult r = episodes_[i].step(a);
      ++steps_[i];
      last_[i] = r.reward;
      if (r.terminated || r.truncated || steps_[i] >= max_steps_) active_[i] = 0;
      if constexpr (requires(const E c) {
                      { c.new_trial() } -> std::convertible_to<bool>;
                    })
        fresh_[i] = episodes_[i].new_trial() ? 1 : 0;
      observe(i);
    }
  }
  double last_reward(int lane) const override { return last_[static_cast<std::size_t>(lane)]; }
  Outcome outcome(int lane) const override {
    const auto i = static_cast<std::size_t>(lane);
    const EpisodeResult r = episodes_[i].outcome();
    return {r.fitness, r.solved, steps_[i]};
  }
  std::vector<std::string> info_names() const override {
    if constexpr (requires(const E c) {
                    { c.info_names() } -> std::convertible_to<std::vector<std::string>>;
                  })
      return episodes_.empty() ? std::vector<std::string>{} : episodes_.front().info_names();
    else
      return {};
  }
  void info(int lane, std::span<double> out) const override {
    if constexpr (requires(const E c, std::span<double> o) { c.info(o); })
      episodes_[static_cast<std::size_t>(lane)].info(out);
  }

 private:
  void observe(std::size_t i) {
    episodes_[i].observe(row_);
    for (std::size_t j = 0; j < row_.size(); ++j)
      obs_(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = row_[j];
  }
  int max_steps_;
  std::vector<E> episodes_;
  Observations obs_;
  std::vector<std::uint8_t> active_, fresh_;
  std::vector<int> steps_;
  std::vector<double> last_;
  std::vector<double> row_;
};

// A task made of episodes of type E: start() runs one E per point.
template <EpisodeType E>
class EpisodicTask : public Task {
 public:
  // A fresh episode with the task's settings; reset(start, rng) is called on it before its first decision.
  virtual E episode() const = 0;
  std::unique_ptr<EpisodeBatch> start(std::span<const Point> points) const final {
    return std::make_unique<EpisodesBatch<E>>(episode(), points, observation_size(), max_steps());
  }
};

}  // namespace neuroevo
