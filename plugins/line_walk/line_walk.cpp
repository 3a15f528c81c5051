// A small task plug-in, written exactly as an outside user writes one: only the SDK headers, one entry point.
// line_walk: a walker on a line starts at x0 and moves by -step, 0 or +step per decision; the reward is its
// closeness to the origin, and reaching |x| <= tolerance ends the episode as solved.
#include <algorithm>
#include <cmath>

#include "neuroevo/plugin.hpp"

namespace {

struct LineSettings {
  double step = 0.5;
  double tolerance = 0.25;
  int max_steps = 30;
};

class LineBatch final : public neuroevo::EpisodeBatch {
 public:
  LineBatch(const LineSettings& s, std::span<const neuroevo::Point> points)
      : s_(s),
        obs_(static_cast<Eigen::Index>(points.size()), 1),
        active_(points.size(), 1),
        steps_(points.size(), 0),
        best_(points.size(), 0.0),
        last_(points.size(), 0.0),
        solved_(points.size(), 0) {
    for (std::size_t i = 0; i < points.size(); ++i) obs_(static_cast<Eigen::Index>(i), 0) = points[i].values.at(0);
  }
  int lanes() const override { return static_cast<int>(active_.size()); }
  const neuroevo::Observations& observations() const override { return obs_; }
  std::span<const std::uint8_t> active() const override { return active_; }
  void step(std::span<const int> actions) override {
    for (std::size_t i = 0; i < active_.size(); ++i) {
      if (active_[i] == 0) continue;
      const auto row = static_cast<Eigen::Index>(i);
      obs_(row, 0) += (actions[i] - 1) * s_.step;
      ++steps_[i];
      last_[i] = 1.0 - std::min(std::abs(obs_(row, 0)), 10.0) / 10.0;
      best_[i] = std::max(best_[i], last_[i]);
      if (std::abs(obs_(row, 0)) <= s_.tolerance) {
        solved_[i] = 1;
        active_[i] = 0;
      } else if (steps_[i] >= s_.max_steps) {
        active_[i] = 0;
      }
    }
  }
  double last_reward(int lane) const override { return last_[static_cast<std::size_t>(lane)]; }
  neuroevo::Outcome outcome(int lane) const override {
    const auto i = static_cast<std::size_t>(lane);
    return {best_[i], solved_[i] != 0, steps_[i]};
  }
  std::vector<std::string> info_names() const override { return {"x", "reward"}; }
  void info(int lane, std::span<double> out) const override {
    out[0] = obs_(lane, 0);
    out[1] = last_[static_cast<std::size_t>(lane)];
  }

 private:
  LineSettings s_;
  neuroevo::Observations obs_;
  std::vector<std::uint8_t> active_;
  std::vector<int> steps_;
  std::vector<double> best_, last_;
  std::vector<std::uint8_t> solved_;
};

class LineTask final : public neuroevo::Task {
 public:
  explicit LineTask(LineSettings s) : s_(s) {}
  int observation_size() const override { return 1; }
  int num_actions() const override { return 3; }
  std::vector<double> action_values() const override { return {-1.0, 0.0, 1.0}; }
  int max_steps() const override { return s_.max_steps; }
  std::unique_ptr<neuroevo::EpisodeBatch> start(std::span<const neuroevo::Point> points) const override {
    return std::make_unique<LineBatch>(s_, points);
  }
  neuroevo::Point initial_point(neuroevo::Rng& rng) const override { return {{rng.uniform(-5.0, 5.0)}}; }
  neuroevo::Point offspring_point(std::span<const neuroevo::Point> survivors, neuroevo::Rng& rng) const override {
    const auto& parent = survivors[rng.below(survivors.size())];
    return {{parent.values[0] + rng.uniform(-0.5, 0.5)}};
  }
  std::vector<neuroevo::Point> test_points() const override { return {{{-4.0}}, {{-2.0}}, {{2.0}}, {{4.0}}}; }
  std::optional<neuroevo::Point> success_point() const override { return neuroevo::Point{{3.0}}; }

 private:
  LineSettings s_;
};

void register_line_task(neuroevo::Registry& r) {
  neuroevo::ParamSchema schema;
  schema.add_double("step", 0.5, 0.01, 10.0, "Distance moved per decision.")
      .add_double("tolerance", 0.25, 0.0, 10.0, "Solved within this distance of the origin.")
      .add_int("max_steps", 30, 1, 10000, "Decisions per episode at most.");
  r.add_task({"line_walk", "Plug-in fixture: walk to the origin of a line", schema,
              [](const neuroevo::Params& p) -> std::unique_ptr<neuroevo::Task> {
                return std::make_unique<LineTask>(
                    LineSettings{p.get_double("step"), p.get_double("tolerance"), p.get_int32("max_steps")});
              },
              ""});
}

}  // namespace

NEUROEVO_PLUGIN(register_line_task)
