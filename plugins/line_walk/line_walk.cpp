// A small task plug-in, written exactly as an outside user writes one: only the SDK headers, one entry point.
// line_walk: a walker on a line starts at x0 and moves by -step, 0 or +step per decision; the reward is its
// closeness to the origin, and reaching |x| <= tolerance ends the episode as solved.
#include <algorithm>
#include <cmath>

#include "neuroevo/episode.hpp"
#include "neuroevo/errors.hpp"
#include "neuroevo/plugin.hpp"

namespace {

using namespace neuroevo;

struct LineSettings {
  double step;
  double tolerance;
  int max_steps;
};

// One episode (neuroevo/episode.hpp): the framework runs many of them in a batch, counts the decisions and ends an
// episode after max_steps.
struct LineEpisode {
  LineSettings s;
  double x = 0.0, best = 0.0, last = 0.0;
  bool solved = false;

  void reset(const Point& start, Rng& /*rng*/) { x = start.values.at(0); }
  StepResult step(const Action& a) {
    x += (a.index - 1) * s.step;
    last = 1.0 - std::min(std::abs(x), 10.0) / 10.0;
    best = std::max(best, last);
    solved = std::abs(x) <= s.tolerance;
    return {last, solved, false};
  }
  void observe(std::span<double> out) const { out[0] = x; }
  EpisodeResult outcome() const { return {best, solved}; }
  std::vector<std::string> info_names() const { return {"x", "reward"}; }
  void info(std::span<double> out) const {
    out[0] = x;
    out[1] = last;
  }
};

// The required part (observations, action space, the episode) and the start-distribution capability.
class LineTask final : public EpisodicTask<LineEpisode>, public Starts {
 public:
  explicit LineTask(LineSettings s) : s_(s) {}
  int observation_size() const override { return 1; }
  ActionSpace action_space() const override { return ActionSpace::discrete({-1.0, 0.0, 1.0}); }
  int max_steps() const override { return s_.max_steps; }
  LineEpisode episode() const override { return {s_}; }

  const Starts* starts() const override { return this; }
  Point initial_point(Rng& rng) const override { return {{rng.uniform(-5.0, 5.0)}}; }
  Point offspring_point(std::span<const Point> survivors, Rng& rng) const override {
    const auto& parent = survivors[rng.below(survivors.size())];
    return {{parent.values[0] + rng.uniform(-0.5, 0.5)}};
  }
  std::vector<Point> test_points() const override { return {{{-4.0}}, {{-2.0}}, {{2.0}}, {{4.0}}}; }
  void check_point(const Point& p) const override {
    if (p.values.size() != 1) throw UsageError("line_walk: a start point is one position x0");
  }
  std::optional<Point> success_point() const override { return Point{{3.0}}; }

 private:
  LineSettings s_;
};

void register_line_task(Registrar& r) {
  SettingsSchema<LineSettings> s;
  s.real("step", &LineSettings::step, 0.5, 0.01, 10.0, "Distance moved per decision.")
      .real("tolerance", &LineSettings::tolerance, 0.25, 0.0, 10.0, "Solved within this distance of the origin.")
      .integer("max_steps", &LineSettings::max_steps, 30, 1, 10000, "Decisions per episode at most.");
  r.add_task("line_walk", "Plug-in fixture: walk to the origin of a line", s,
             [](const LineSettings& ls) { return std::make_unique<LineTask>(ls); });
}

}  // namespace

NEUROEVO_PLUGIN(register_line_task)
