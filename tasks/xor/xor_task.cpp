// xor: the classic NEAT sanity task (Stanley & Miikkulainen 2002, §4.1). One episode presents the four patterns
// (0,0) (0,1) (1,0) (1,1); the network's single output is read for each, and the outcome is NEAT's fitness
// (4 − Σ|target − output|)², 16 at best. Solved when every output is on the right side of 0.5.
//
// NEAT 1.2.1 (experiments.cpp, xor_evaluate) flushes the network before each pattern and relaxes it to its depth
// before reading the output. Here each pattern is a trial of the episode: with `flush` (the default) the policy
// forgets its state when the next pattern begins (EpisodeBatch::new_trial), and each pattern is held for `hold`
// decisions (one synchronous pass each) whose last output counts, the relaxed output of every network not deeper than
// `hold`. Without `flush`, state runs on from one pattern into the next. The action is a box of
// one value in [0, 1] (the network's output); XOR has no start distribution: every episode is the same four patterns.
#include <algorithm>
#include <array>
#include <cmath>

#include "neuroevo/registry.hpp"

namespace neuroevo::xor_task {
namespace {

constexpr std::array<std::array<double, 2>, 4> kPatterns{{{0, 0}, {0, 1}, {1, 0}, {1, 1}}};
constexpr std::array<double, 4> kTargets{0, 1, 1, 0};

class XorBatch final : public EpisodeBatch {
 public:
  XorBatch(int hold, bool flush, std::size_t lanes)
      : hold_(hold),
        flush_(flush),
        obs_(static_cast<Eigen::Index>(lanes), 2),
        active_(lanes, 1),
        steps_(lanes, 0),
        error_(lanes, 0.0),
        correct_(lanes, 0),
        last_(lanes, 0.0),
        fresh_(lanes, 0) {
    for (std::size_t i = 0; i < lanes; ++i) show(i);
  }

  int lanes() const override { return static_cast<int>(active_.size()); }
  const Observations& observations() const override { return obs_; }
  std::span<const std::uint8_t> active() const override { return active_; }
  std::span<const std::uint8_t> new_trial() const override { return fresh_; }
  void step(const ActionBatch& actions) override {
    const Observations& outputs = actions.values;
    for (std::size_t i = 0; i < active_.size(); ++i) {
      fresh_[i] = 0;
      if (active_[i] == 0) continue;
      const int t = steps_[i]++;
      last_[i] = 0.0;
      if ((t + 1) % hold_ == 0) {  // the last decision of a pattern: its output counts
        const auto k = static_cast<std::size_t>(t / hold_);
        const double out = outputs(static_cast<Eigen::Index>(i), 0);
        const double err = std::abs(kTargets[k] - out);
        error_[i] += err;
        correct_[i] += (out >= 0.5) == (kTargets[k] == 1.0) ? 1 : 0;
        last_[i] = 1.0 - err;
        fresh_[i] = flush_ ? 1 : 0;  // the next pattern starts afresh
      }
      if (steps_[i] == 4 * hold_)
        active_[i] = 0;
      else
        show(i);
    }
  }

  double last_reward(int lane) const override { return last_[static_cast<std::size_t>(lane)]; }
  Outcome outcome(int lane) const override {
    const auto i = static_cast<std::size_t>(lane);
    const double f = active_[i] == 0 ? (4.0 - error_[i]) * (4.0 - error_[i]) : 0.0;
    return {f, active_[i] == 0 && correct_[i] == 4, steps_[i]};
  }

 private:
  void show(std::size_t i) {
    const auto& p = kPatterns[static_cast<std::size_t>(std::min(steps_[i] / hold_, 3))];
    obs_(static_cast<Eigen::Index>(i), 0) = p[0];
    obs_(static_cast<Eigen::Index>(i), 1) = p[1];
  }
  int hold_;
  bool flush_;
  Observations obs_;
  std::vector<std::uint8_t> active_;
  std::vector<int> steps_;
  std::vector<double> error_;
  std::vector<int> correct_;
  std::vector<double> last_;
  std::vector<std::uint8_t> fresh_;
};

class XorTask final : public Task {
 public:
  XorTask(int hold, bool flush) : hold_(hold), flush_(flush) {}
  int observation_size() const override { return 2; }
  std::vector<std::string> observation_names() const override { return {"x1", "x2"}; }
  ActionSpace action_space() const override { return ActionSpace::box({0.0}, {1.0}); }
  int max_steps() const override { return 4 * hold_; }
  std::pair<double, double> fitness_range() const override { return {0.0, 16.0}; }
  std::unique_ptr<EpisodeBatch> start(std::span<const Point> points) const override {
    return std::make_unique<XorBatch>(hold_, flush_, points.size());
  }
  // Solved: all four patterns right in the one episode there is.
  std::optional<Point> success_point() const override { return Point{}; }

 private:
  int hold_;
  bool flush_;
};

struct Settings {
  int hold;
  bool flush;
};

}  // namespace

void register_xor(Registrar& r) {
  SettingsSchema<Settings> s;
  s.integer("hold", &Settings::hold, 10, 1, 1000,
            "Decisions each pattern is shown; the last one's output counts (NEAT relaxes).")
      .flag("flush", &Settings::flush, true,
            "The policy forgets its state before each pattern (NEAT 1.2.1 flushes the network); false: state runs on.");
  r.add_task("xor", "XOR, NEAT's sanity task: fitness (4 − Σ|error|)², solved when all four are right", s,
             [](const Settings& x) { return std::make_unique<XorTask>(x.hold, x.flush); });
}

}  // namespace neuroevo::xor_task
