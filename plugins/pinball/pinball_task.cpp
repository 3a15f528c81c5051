// Pinball (task `pinball`), a plug-in built against the installed SDK only. Physics: pinball_physics.hpp; decisions
// and their sources: README.md.
#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

#include <fmt/format.h>

#include "neuroevo/errors.hpp"
#include "neuroevo/plugin.hpp"
#include "neuroevo/trajectory.hpp"
#include "pinball_kernel.hpp"
#include "pinball_physics.hpp"
#include "pinball_tables.hpp"

namespace pinball {
namespace {

using namespace neuroevo;

enum class StartMode { Table, Random };

struct Settings {
  std::string table;
  Physics physics;
  int max_steps;
  StartMode starts;
  int grid;
};

Table load_table(const std::string& name) {
  try {
    if (name == "simple") return parse_table(tables::kSimple, "table 'simple'");
    if (name == "hard") return parse_table(tables::kHard, "table 'hard'");
    std::ifstream in(name);
    if (!in) throw UsageError(fmt::format("pinball: table '{}' is neither simple, hard nor a readable file", name));
    std::stringstream text;
    text << in.rdbuf();
    return parse_table(text.str(), name);
  } catch (const std::invalid_argument& e) {
    throw UsageError(fmt::format("pinball: {}", e.what()));
  }
}

// Fitness in [0, 1] (the outcome, and the per-decision reward for the decisions so far): the goal at decision t of
// T: 0.5 + 0.5 (1 − t/T); otherwise 0.5 (1 − d/√2), d the closest the ball's centre came to the target's.
double goal_fitness(int t, int max_steps) {
  return 0.5 + 0.5 * (1.0 - static_cast<double>(t) / max_steps);
}
double near_fitness(double closest) {
  return 0.5 * std::max(0.0, 1.0 - closest / std::sqrt(2.0));
}

// Episodes from many starts in lockstep: the balls in structure-of-arrays columns padded to whole vector registers,
// one decision of simd::kWidth lanes at a time by the kernel (pinball_kernel.hpp: the same bits as pinball::decide);
// lanes that have ended keep their values, and a register whose lanes have all ended is skipped.
class PinballBatch final : public EpisodeBatch {
 public:
  PinballBatch(const Settings& s, const kernel::Plan& plan, std::span<const Point> points)
      : s_(s),
        k_(plan),
        padded_((points.size() + simd::kWidth - 1) / simd::kWidth * simd::kWidth),
        obs_(static_cast<Eigen::Index>(points.size()), 4),
        active_(points.size(), 1),
        lanes_(points.size()),
        columns_(kColumns * padded_, 0.0) {
    for (std::size_t i = 0; i < points.size(); ++i) {
      const auto& v = points[i].values;
      column(kX)[i] = v.at(0);
      column(kY)[i] = v.at(1);
      if (v.size() == 4) {
        column(kVx)[i] = v[2];
        column(kVy)[i] = v[3];
      }
      column(kLive)[i] = 1.0;
      Lane& l = lanes_[i];
      l.closest = distance(i);
      l.fitness = near_fitness(l.closest);
      observe(i);
    }
  }

  int lanes() const override { return static_cast<int>(lanes_.size()); }
  const Observations& observations() const override { return obs_; }
  std::span<const std::uint8_t> active() const override { return active_; }

  void step(const ActionBatch& actions) override {
    double* act = column(kAction);
    for (std::size_t i = 0; i < lanes_.size(); ++i) {
      if (active_[i] == 0) continue;
      lanes_[i].action = std::clamp(actions.index[i], 0, kActions - 1);
      act[i] = static_cast<double>(lanes_[i].action);
    }
    // A register with one running lane is cheaper lane by lane (the same bits either way).
    const double* live = column(kLive);
    for (std::size_t b = 0; b < padded_; b += simd::kWidth) {
      const std::size_t running = static_cast<std::size_t>(std::count(live + b, live + b + simd::kWidth, 1.0));
      if (running == 1)
        advance<double>(static_cast<std::size_t>(std::find(live + b, live + b + simd::kWidth, 1.0) - live));
      else if (running > 1)
        advance<simd::Batch>(b);
    }
    const double* goal = column(kGoal);
    for (std::size_t i = 0; i < lanes_.size(); ++i) {
      if (active_[i] == 0) continue;
      Lane& l = lanes_[i];
      const double reward = goal[i] != 0.0 ? kGoalReward : l.action == 4 ? kNoneReward : kThrustReward;
      ++l.steps;
      l.reward = reward;
      l.ret += reward;
      l.closest = std::min(l.closest, distance(i));
      if (goal[i] != 0.0) {
        l.goal = true;
        l.fitness = goal_fitness(l.steps, s_.max_steps);
      } else {
        l.fitness = near_fitness(l.closest);
      }
      if (l.goal || l.steps >= s_.max_steps) {
        active_[i] = 0;
        column(kLive)[i] = 0.0;
      }
      observe(i);
    }
  }

  double last_reward(int lane) const override { return lanes_[static_cast<std::size_t>(lane)].fitness; }
  Outcome outcome(int lane) const override {
    const Lane& l = lanes_[static_cast<std::size_t>(lane)];
    return {l.fitness, l.goal, l.steps};
  }
  std::vector<std::string> info_names() const override {
    return {"x", "y", "xdot", "ydot", "action", "reward", "return", "fitness", "goal"};
  }
  void info(int lane, std::span<double> out) const override {
    const auto u = static_cast<std::size_t>(lane);
    const Lane& l = lanes_[u];
    const std::array<double, 9> v{
        column(kX)[u], column(kY)[u], column(kVx)[u], column(kVy)[u],    static_cast<double>(l.action),
        l.reward,      l.ret,         l.fitness,      l.goal ? 1.0 : 0.0};
    std::copy_n(v.begin(), std::min(out.size(), v.size()), out.begin());
  }

 private:
  struct Lane {
    int steps = 0, action = 4;
    double reward = 0.0, ret = 0.0, closest = 0.0, fitness = 0.0;
    bool goal = false;
  };
  // Columns: the ball (x, y, ẋ, ẏ), the action as a number, liveness, and whether the last decision reached the
  // target.
  enum Column : std::size_t { kX, kY, kVx, kVy, kAction, kLive, kGoal, kColumns };
  double* column(std::size_t c) { return columns_.data() + c * padded_; }
  const double* column(std::size_t c) const { return columns_.data() + c * padded_; }

  // One decision of the register at lane b (V = simd::Batch) or of lane b alone (V = double). Out of line: with both
  // kernels inlined into step() the 64-lane benchmark ran about a quarter slower (code layout).
  template <class V>
  [[gnu::noinline]] void advance(std::size_t b) {
    const auto live = simd::load<V>(column(kLive) + b) > V(0.0);
    if (!simd::any(live)) return;
    kernel::Balls<V> balls{simd::load<V>(column(kX) + b), simd::load<V>(column(kY) + b), simd::load<V>(column(kVx) + b),
                           simd::load<V>(column(kVy) + b)};
    const auto goal = kernel::decide_lanes(k_, balls, simd::load<V>(column(kAction) + b), live, near_);
    simd::store(column(kX) + b, balls.px);
    simd::store(column(kY) + b, balls.py);
    simd::store(column(kVx) + b, balls.vx);
    simd::store(column(kVy) + b, balls.vy);
    simd::store(column(kGoal) + b, simd::select(goal, V(1.0), V(0.0)));
  }

  double distance(std::size_t i) const {
    const Vec d = Vec{column(kX)[i], column(kY)[i]} - k_.table.target;
    return std::sqrt(dot(d, d));
  }
  // PinBallState.getDescriptor: x, y and the velocities mapped from [−1, 1] to [0, 1].
  void observe(std::size_t i) {
    const auto r = static_cast<Eigen::Index>(i);
    obs_(r, 0) = column(kX)[i];
    obs_(r, 1) = column(kY)[i];
    obs_(r, 2) = (column(kVx)[i] + 1.0) / 2.0;
    obs_(r, 3) = (column(kVy)[i] + 1.0) / 2.0;
  }

  const Settings& s_;
  const kernel::Plan& k_;
  std::size_t padded_;
  Observations obs_;
  std::vector<std::uint8_t> active_;
  std::vector<Lane> lanes_;
  std::vector<double> columns_;
  std::vector<kernel::Near> near_;  // the kernel's scratch
};

class PinballTask final : public Task, public Starts {
 public:
  explicit PinballTask(Settings s)
      : s_(std::move(s)), table_(load_table(s_.table)), plan_(kernel::make_plan(table_, s_.physics)) {
    for (const Vec& p : table_.starts)
      if (!is_free(table_, p))
        throw UsageError(fmt::format("pinball: the table's start ({}, {}) is not in free space", p.x, p.y));
    // The test set of the random-start setting: the free points of a grid × grid lattice (cell centres).
    for (int i = 0; i < s_.grid; ++i)
      for (int j = 0; j < s_.grid; ++j) {
        const Vec p{(i + 0.5) / s_.grid, (j + 0.5) / s_.grid};
        if (is_free(table_, p)) grid_.push_back(Point{{p.x, p.y}});
      }
    if (s_.starts == StartMode::Random && grid_.empty())
      throw UsageError("pinball: no point of the test grid is in free space (raise grid)");
  }

  int observation_size() const override { return 4; }
  std::vector<std::string> observation_names() const override { return {"x", "y", "(xdot+1)/2", "(ydot+1)/2"}; }
  ActionSpace action_space() const override { return ActionSpace::discrete({0, 1, 2, 3, 4}); }
  int max_steps() const override { return s_.max_steps; }
  std::unique_ptr<EpisodeBatch> start(std::span<const Point> points) const override {
    for (const auto& p : points) check_point(p);
    return std::make_unique<PinballBatch>(s_, plan_, points);
  }

  const Starts* starts() const override { return this; }
  Point initial_point(Rng& rng) const override {
    if (s_.starts == StartMode::Table) {
      const Vec& p = table_.starts[rng.below(table_.starts.size())];  // PinBall.resetBall: uniform over the list
      return Point{{p.x, p.y}};
    }
    while (true) {  // uniform over free space (rejection)
      const Vec p{rng.uniform(0.0, 1.0), rng.uniform(0.0, 1.0)};
      if (is_free(table_, p)) return Point{{p.x, p.y}};
    }
  }
  Point offspring_point(std::span<const Point> /*survivors*/, Rng& rng) const override { return initial_point(rng); }
  std::vector<Point> test_points() const override {
    if (s_.starts == StartMode::Random) return grid_;
    std::vector<Point> pts;
    for (const Vec& p : table_.starts) pts.push_back(Point{{p.x, p.y}});
    return pts;
  }
  std::vector<std::string> point_names() const override { return {"x", "y", "xdot", "ydot"}; }
  // pinball_path.png: the table and the ball's path (pinball_pictures.py, beside the plug-in).
  std::vector<Picture> pictures() const override { return {{"pinball_path.png", "pinball_pictures.py"}}; }
  // The position in the unit square. The velocity columns, (v + 1) / 2, are unbounded: a bounce or a thrust can take
  // a component past ±1 (nothing clamps it).
  ObservationBounds observation_bounds() const override {
    const double inf = std::numeric_limits<double>::infinity();
    return {{0.0, 0.0, -inf, -inf}, {1.0, 1.0, inf, inf}};
  }
  // Euclidean in the plane (a start's velocity, when given, is left out).
  double distance(const Point& a, const Point& b) const override {
    return std::hypot(a.values.at(0) - b.values.at(0), a.values.at(1) - b.values.at(1));
  }
  // Half a cell of the random-start test grid.
  std::optional<double> coverage_radius() const override { return 0.5 / s_.grid; }
  void check_point(const Point& p) const override {
    if (p.values.size() != 2 && p.values.size() != 4)
      throw UsageError(fmt::format("pinball: a start is x, y (at rest) or x, y, ẋ, ẏ, not {} values", p.values.size()));
    for (const double v : p.values)
      if (!std::isfinite(v)) throw UsageError("pinball: a start value is not a finite number");
  }
  std::optional<Point> success_point() const override {
    return Point{{table_.starts.front().x, table_.starts.front().y}};
  }

  TaskReport report(const Policy& champion) const override {
    TaskReport r;
    const Point start = *success_point();
    const std::vector<Point> one{start};
    const Outcome o = run_episodes(*this, champion, one).front();
    r.metrics["start_steps"] = o.solved ? nlohmann::json(o.steps) : nlohmann::json(nullptr);
    r.metrics["start_fitness"] = o.fitness;
    r.tables.emplace_back("champion_trajectory", policy_trajectory(*this, champion, start));
    r.headline = o.solved
                     ? fmt::format("pinball ({}): the champion reaches the target in {} decisions", s_.table, o.steps)
                     : fmt::format("pinball ({}): the champion does not reach the target within {} decisions", s_.table,
                                   s_.max_steps);
    return r;
  }

 private:
  Settings s_;
  pinball::Table table_;
  kernel::Plan plan_;
  std::vector<Point> grid_;
};

void register_pinball(Registrar& r) {
  using S = Settings;
  using P = Physics;
  SettingsSchema<S> s;
  s.text("table", &S::table, "simple", "simple, hard (the standard single-start tables) or the path of a table file.")
      .integer("substeps", member(&S::physics, &P::substeps), 20, 1, 1000,
               "Collision sub-steps per decision, each moving v·r/20 (Java 20; dotRL 19).")
      .real("velocity_clip", member(&S::physics, &P::velocity_clip), 1.0, 0.01, 100.0,
            "Each velocity component clipped to ±this after the thrust (Java 1; rlpy 2).")
      .flag("bounds_stop", member(&S::physics, &P::bounds_stop), true,
            "A ball put back into the unit square stops (Java, dotRL); false keeps its velocity (rlpy).")
      .real("thrust", member(&S::physics, &P::thrust), 0.2, 0.0, 10.0, "Velocity added by a thrust action.")
      .real("drag", member(&S::physics, &P::drag), 0.995, 0.0, 1.0, "Velocity factor per decision (not on the goal).")
      .integer("max_steps", &S::max_steps, 1000, 1, 1000000, "Decisions per episode at most (rlpy's cap).")
      .choice(
          "starts", &S::starts, "table",
          std::vector<std::pair<std::string, StartMode>>{{"table", StartMode::Table}, {"random", StartMode::Random}},
          "table: the table's start(s), also the test set; random: uniform free-space starts, judged on the "
          "free points of a grid.")
      .integer("grid", &S::grid, 10, 2, 100, "Random starts: the test set is the free cell centres of grid × grid.");
  r.add_task("pinball", "Pinball (Konidaris & Barto 2009): steer a ball around obstacles to the target", s,
             [](const S& x) { return std::make_unique<PinballTask>(x); });
}

}  // namespace
}  // namespace pinball

NEUROEVO_PLUGIN(pinball::register_pinball)
