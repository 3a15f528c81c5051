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

#include "neuroevo/episode.hpp"
#include "neuroevo/registry.hpp"

namespace neuroevo::xor_task {
namespace {

constexpr std::array<std::array<double, 2>, 4> kPatterns{{{0, 0}, {0, 1}, {1, 0}, {1, 1}}};
constexpr std::array<double, 4> kTargets{0, 1, 1, 0};

// One episode (neuroevo/episode.hpp): the four patterns, each held for `hold` decisions.
struct XorEpisode {
  int hold = 10;
  bool flush = true;
  int t = 0;  // decisions so far
  double error = 0.0;
  int correct = 0;
  bool fresh = false;

  void reset(const Point& /*start*/, Rng& /*rng*/) {}
  StepResult step(const Action& a) {
    const int decision = t++;
    double reward = 0.0;
    fresh = false;
    if ((decision + 1) % hold == 0) {  // the last decision of a pattern: its output counts
      const auto k = static_cast<std::size_t>(decision / hold);
      const double out = a.values[0];
      const double err = std::abs(kTargets[k] - out);
      error += err;
      correct += (out >= 0.5) == (kTargets[k] == 1.0) ? 1 : 0;
      reward = 1.0 - err;
      fresh = flush;  // the next pattern starts afresh
    }
    return {reward, t == 4 * hold, false};
  }
  bool new_trial() const { return fresh; }
  void observe(std::span<double> out) const {
    const auto& p = kPatterns[static_cast<std::size_t>(std::min(t / hold, 3))];
    out[0] = p[0];
    out[1] = p[1];
  }
  EpisodeResult outcome() const {
    const bool done = t == 4 * hold;
    return {done ? (4.0 - error) * (4.0 - error) : 0.0, done && correct == 4};
  }
};

class XorTask final : public EpisodicTask<XorEpisode> {
 public:
  XorTask(int hold, bool flush) : hold_(hold), flush_(flush) {}
  int observation_size() const override { return 2; }
  std::vector<std::string> observation_names() const override { return {"x1", "x2"}; }
  ObservationBounds observation_bounds() const override { return {{0.0, 0.0}, {1.0, 1.0}}; }
  ActionSpace action_space() const override { return ActionSpace::box({0.0}, {1.0}); }
  int max_steps() const override { return 4 * hold_; }
  std::pair<double, double> fitness_range() const override { return {0.0, 16.0}; }
  XorEpisode episode() const override { return {hold_, flush_}; }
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
