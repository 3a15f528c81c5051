// The truck backer-upper (task `truck_reversal`), a plug-in built against the installed SDK only. Kinematics and
// episode rules: truck_kernel.hpp; decisions and their sources: README.md.
#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <vector>

#include <fmt/format.h>

#include "neuroevo/errors.hpp"
#include "neuroevo/lanes.hpp"
#include "neuroevo/plugin.hpp"
#include "neuroevo/trajectory.hpp"
#include "truck_kernel.hpp"

namespace truck {
namespace {

using namespace neuroevo;
constexpr double kPi = std::numbers::pi;

enum class StartMode { Koza, Uniform };

struct Settings {
  kernel::Geometry geometry;
  kernel::Rules rules;
  double max_steer_deg;
  double jackknife_deg;
  int max_steps;
  StartMode starts;
  double start_x_min, start_x_max, start_y, start_heading_deg;
  bool observe_bearing;  // a fifth observation: the dock's bearing from the trailer's rear / π
};

int observation_count(const Settings& s) {
  return s.observe_bearing ? 5 : 4;
}

// Koza's eight fitness cases (x, y, θt, θc): x ∈ {20, 40}, y ∈ {−50, 50}, θt ∈ {−π/2, π/2}, cab in line (README).
std::vector<Point> koza_cases() {
  std::vector<Point> pts;
  for (const double x : {20.0, 40.0})
    for (const double y : {-50.0, 50.0})
      for (const double t : {-kPi / 2, kPi / 2}) pts.push_back(Point{{x, y, t, t}});
  return pts;
}

// The generalization test grid: x ∈ {25, 50, 75, 100} × y ∈ {−60, −30, 0, 30, 60} × θt ∈ {−90°, −45°, 0, 45°, 90°},
// cab in line: 100 starts, all inside the region random starts come from.
std::vector<Point> test_grid() {
  std::vector<Point> pts;
  for (const double x : {25.0, 50.0, 75.0, 100.0})
    for (const double y : {-60.0, -30.0, 0.0, 30.0, 60.0})
      for (const double t : {-kPi / 2, -kPi / 4, 0.0, kPi / 4, kPi / 2}) pts.push_back(Point{{x, y, t, t}});
  return pts;
}

// Episodes from many starts in lockstep: structure-of-arrays columns padded to whole vector registers; the kernel
// runs simd::kWidth slots at a time and lanes that have ended keep their values. Episodes end anywhere between a few
// decisions (a jackknife) and max_steps, so the running lanes move to the first slots (their order kept) whenever that
// frees a register, as the Acrobot's batch does (docs/performance.md, "Lane compaction").
class TruckBatch final : public EpisodeBatch {
 public:
  TruckBatch(const Settings& s, std::span<const Point> points)
      : s_(s),
        n_(static_cast<int>(points.size())),
        padded_((points.size() + simd::kWidth - 1) / simd::kWidth * simd::kWidth),
        obs_(n_, observation_count(s)),
        active_(points.size(), 1),
        slot_(points.size()),
        steps_(points.size(), 0),
        lanes_(kColumns * padded_, 0.0),
        moved_(lanes_.size(), 0.0) {
    live_.reserve(points.size());
    for (std::size_t i = 0; i < points.size(); ++i) {
      for (std::size_t j = 0; j < 4; ++j) column(j)[i] = points[i].values.at(j);
      column(kLive)[i] = 1.0;
      slot_[i] = i;
      live_.push_back(i);
    }
    // The start's own fitness (an episode that never moves is judged where it stands).
    for (std::size_t b = 0; b < padded_; b += simd::kWidth) judge_start<simd::Batch>(b);
    publish();
  }

  int lanes() const override { return n_; }
  const Observations& observations() const override { return obs_; }
  std::span<const std::uint8_t> active() const override { return active_; }

  void step(const ActionBatch& actions) override {
    double* u = column(kSteer);
    double* ts = column(kTs);
    for (const std::size_t i : live_) {
      u[slot_[i]] = actions.values(static_cast<Eigen::Index>(i), 0);
      ts[slot_[i]] = static_cast<double>(steps_[i] + 1);
    }
    for (std::size_t b = 0; b < padded_; b += simd::kWidth) advance<simd::Batch>(b);
    // The lanes that moved get their new observation (a lane that ends here keeps it as its last), then leave the
    // live list if they ended: late in a batch only a few lanes of the many still run.
    publish();
    const double* end = column(kEnd);
    std::erase_if(live_, [&](const std::size_t i) {
      const int t = ++steps_[i];
      if (end[slot_[i]] == 0.0 && t < s_.max_steps) return false;
      active_[i] = 0;
      column(kLive)[slot_[i]] = 0.0;
      return true;
    });
    compact();
  }

  double last_reward(int lane) const override { return column(kFitness)[slot_[static_cast<std::size_t>(lane)]]; }

  Outcome outcome(int lane) const override {
    const auto u = slot_[static_cast<std::size_t>(lane)];
    return {column(kFitness)[u], column(kEnd)[u] == 1.0, steps_[static_cast<std::size_t>(lane)]};
  }

  std::vector<std::string> info_names() const override {
    return {"x", "y", "theta_trailer", "theta_cab", "action", "error", "fitness", "end"};
  }

  void info(int lane, std::span<double> out) const override {
    const auto u = slot_[static_cast<std::size_t>(lane)];
    const std::array<double, 8> v{column(0)[u],      column(1)[u],      column(2)[u],        column(3)[u],
                                  column(kSteer)[u], column(kError)[u], column(kFitness)[u], column(kEnd)[u]};
    std::copy_n(v.begin(), std::min(out.size(), v.size()), out.begin());
  }

 private:
  // Columns: x, y, θt, θc (0–3), then the steering, the decision number, liveness, the error and fitness after the
  // last decision, and how the episode ended (0 running, 1 docked, 2 jackknifed, 3 left the yard).
  enum Column : std::size_t { kSteer = 4, kTs, kLive, kError, kFitness, kEnd, kColumns };
  double* column(std::size_t c) { return lanes_.data() + c * padded_; }
  const double* column(std::size_t c) const { return lanes_.data() + c * padded_; }

  template <class V>
  kernel::StateV<V> load_state(std::size_t b) const {
    return {simd::load<V>(column(0) + b), simd::load<V>(column(1) + b), simd::load<V>(column(2) + b),
            simd::load<V>(column(3) + b)};
  }

  template <class V>
  void judge_start(std::size_t b) {
    const auto v = kernel::judge(s_.rules, load_state<V>(b));
    simd::store(column(kError) + b, v.error);
    simd::store(column(kFitness) + b, kernel::closeness(v.error));
  }

  template <class V>
  void advance(std::size_t b) {
    const auto running = simd::load<V>(column(kLive) + b) > V(0.0);
    if (!simd::any(running)) return;
    const auto after = kernel::back_up(s_.geometry, load_state<V>(b), simd::load<V>(column(kSteer) + b));
    const auto v = kernel::judge(s_.rules, after);
    const V fitness = select(v.docked, kernel::docked_fitness(simd::load<V>(column(kTs) + b), s_.max_steps),
                             kernel::closeness(v.error));
    const V end = select(v.docked, V(1.0), select(v.jackknifed, V(2.0), select(v.outside, V(3.0), V(0.0))));
    auto keep = [&](std::size_t c, const V& fresh) {
      simd::store(column(c) + b, select(running, fresh, simd::load<V>(column(c) + b)));
    };
    keep(0, after.x);
    keep(1, after.y);
    keep(2, after.tt);
    keep(3, after.tc);
    keep(kError, v.error);
    keep(kFitness, fitness);
    keep(kEnd, end);
  }

  // Observations (Koza's x, y, θt, θc − θt), scaled to about [−1, 1]: x / 100, y / 100, θt / π, (θc − θt) / (π/2);
  // with observe_bearing also the dock's bearing from the trailer's rear / π (kernel::dock_bearing).
  void publish() {
    for (const std::size_t lane : live_) {
      const auto i = static_cast<Eigen::Index>(lane);
      const std::size_t u = slot_[lane];
      obs_(i, 0) = column(0)[u] / 100.0;
      obs_(i, 1) = column(1)[u] / 100.0;
      obs_(i, 2) = column(2)[u] / kPi;
      obs_(i, 3) = kernel::angle_difference(column(3)[u], column(2)[u]) / (kPi / 2);
      if (s_.observe_bearing)
        obs_(i, 4) =
            kernel::dock_bearing(kernel::StateV<double>{column(0)[u], column(1)[u], column(2)[u], column(3)[u]}) / kPi;
    }
  }

  // The running lanes to the first slots when that frees a register (neuroevo/lanes.hpp).
  void compact() { compact_lanes({lanes_, moved_, kColumns, padded_, kLive}, active_, slot_, live_.size()); }

  const Settings& s_;
  int n_;
  std::size_t padded_;
  Observations obs_;
  std::vector<std::uint8_t> active_;
  std::vector<std::size_t> live_;  // the lanes still running, in lane order
  std::vector<std::size_t> slot_;  // lane → its slot in the columns
  std::vector<int> steps_;
  std::vector<double> lanes_;
  std::vector<double> moved_;  // compact()'s scratch columns
};

class TruckTask final : public Task, public Starts {
 public:
  explicit TruckTask(Settings s) : s_(s) {}

  int observation_size() const override { return observation_count(s_); }
  std::vector<std::string> observation_names() const override {
    std::vector<std::string> names{"x/100", "y/100", "theta_trailer/pi", "(theta_cab-theta_trailer)/(pi/2)"};
    if (s_.observe_bearing) names.emplace_back("dock_bearing/pi");
    return names;
  }
  ActionSpace action_space() const override {
    return ActionSpace::box({-s_.geometry.max_steer}, {s_.geometry.max_steer});
  }
  int max_steps() const override { return s_.max_steps; }
  std::unique_ptr<EpisodeBatch> start(std::span<const Point> points) const override {
    for (const auto& p : points) check_point(p);
    return std::make_unique<TruckBatch>(s_, points);
  }

  const Starts* starts() const override { return this; }
  Point initial_point(Rng& rng) const override {
    if (s_.starts == StartMode::Koza) {
      const auto cases = koza_cases();
      return cases[rng.below(cases.size())];
    }
    const double h = s_.start_heading_deg * kPi / 180.0;
    const double x = rng.uniform(s_.start_x_min, s_.start_x_max);
    const double y = rng.uniform(-s_.start_y, s_.start_y);
    const double t = rng.uniform(-h, h);
    return Point{{x, y, t, t}};
  }
  Point offspring_point(std::span<const Point> /*survivors*/, Rng& rng) const override { return initial_point(rng); }
  std::vector<Point> test_points() const override { return s_.starts == StartMode::Koza ? koza_cases() : test_grid(); }
  // In steps of the test grid: x / 25 m, y / 30 m, θt / 45°, and the cab's angle to the trailer / 45° (0 for every
  // start the task draws: the cab in line).
  double distance(const Point& a, const Point& b) const override {
    const double dx = (a.values.at(0) - b.values.at(0)) / 25.0;
    const double dy = (a.values.at(1) - b.values.at(1)) / 30.0;
    const double dt = (a.values.at(2) - b.values.at(2)) / (kPi / 4);
    const double dc = ((a.values.at(3) - a.values.at(2)) - (b.values.at(3) - b.values.at(2))) / (kPi / 4);
    return std::sqrt(dx * dx + dy * dy + dt * dt + dc * dc);
  }
  // Half a grid step: a test start is covered when a training start lies nearer to it than to its neighbours.
  std::optional<double> coverage_radius() const override { return 0.5; }
  Point parse_point(const std::string& text) const override {
    Point p = Starts::parse_point(text);
    if (p.values.size() == 3) p.values.push_back(p.values[2]);  // the cab in line with the trailer
    check_point(p);
    return p;
  }
  void check_point(const Point& p) const override {
    if (p.values.size() != 4)
      throw UsageError(
          fmt::format("truck_reversal: a start is x, y, θt and θc (or x, y, θt), not {} values", p.values.size()));
    for (const double v : p.values)
      if (!std::isfinite(v)) throw UsageError("truck_reversal: a start value is not a finite number");
  }

  std::vector<std::string> point_names() const override { return {"x", "y", "theta_trailer", "theta_cab"}; }
  // truck_path.png: the trailer's path with the truck drawn along it (truck_pictures.py, beside the plug-in).
  std::vector<Picture> pictures() const override { return {{"truck_path.png", "truck_pictures.py"}}; }
  // The champion's path from the test start farthest from the dock (the runner judges the whole test set).
  TaskReport report(const Policy& champion) const override {
    TaskReport r;
    const auto tests = test_points();
    std::size_t far = 0;
    for (std::size_t k = 1; k < tests.size(); ++k)
      if (std::hypot(tests[k].values[0], tests[k].values[1]) > std::hypot(tests[far].values[0], tests[far].values[1]))
        far = k;
    r.tables.emplace_back("champion_trajectory", policy_trajectory(*this, champion, tests[far]));
    r.headline =
        fmt::format("truck: test starts are {}", s_.starts == StartMode::Koza ? "Koza's eight cases" : "the test grid");
    return r;
  }

 private:
  Settings s_;
};

void register_truck(Registrar& r) {
  using S = Settings;
  using G = kernel::Geometry;
  using R = kernel::Rules;
  SettingsSchema<S> s;
  s.real("step", member(&S::geometry, &G::r), 0.2, 1e-3, 10.0, "Distance backed per decision (Koza: 0.2).")
      .real("cab_length", member(&S::geometry, &G::cab), 6.0, 0.1, 100.0, "Cab length dc.")
      .real("trailer_length", member(&S::geometry, &G::trailer), 14.0, 0.1, 100.0, "Trailer length ds.")
      .real("max_steer", &S::max_steer_deg, 70.0, 1.0, 89.0, "Steering limit |u| (degrees); the action is clipped.")
      .real("dock_tolerance", member(&S::rules, &R::dock_tolerance), 0.1, 1e-6, 1e4,
            "Docked when x² + y² + θt² is below this (Koza's criterion; see README).")
      .real("jackknife", &S::jackknife_deg, 90.0, 1.0, 180.0,
            "Jackknife (episode over) when |θc − θt| exceeds this (degrees).")
      .real("yard_x", member(&S::rules, &R::x_max), 200.0, 1.0, 1e4, "The yard: 0 ≤ x ≤ yard_x.")
      .real("yard_y", member(&S::rules, &R::y_max), 100.0, 1.0, 1e4, "The yard: |y| ≤ yard_y.")
      .integer("max_steps", &S::max_steps, 3000, 1, 1000000, "Decisions per episode at most.")
      .choice(
          "starts", &S::starts, "koza",
          std::vector<std::pair<std::string, StartMode>>{{"koza", StartMode::Koza}, {"uniform", StartMode::Uniform}},
          "koza: Koza's eight fitness cases (also the test set); uniform: random starts in the start region, "
          "judged on the 100-start test grid.")
      .real("start_x_min", &S::start_x_min, 20.0, 0.0, 1e4, "Uniform starts: x from start_x_min ...")
      .real("start_x_max", &S::start_x_max, 100.0, 0.0, 1e4, "... to start_x_max.")
      .real("start_y", &S::start_y, 60.0, 0.0, 1e4, "Uniform starts: |y| up to this.")
      .real("start_heading", &S::start_heading_deg, 90.0, 0.0, 180.0,
            "Uniform starts: |θt| up to this (degrees), the cab in line.")
      .flag("observe_bearing", &S::observe_bearing, false,
            "A fifth observation: the dock's bearing from the trailer's rear relative to its backing direction, "
            "wrap(atan2(y, x) − θt) / π (0 backing straight at the dock). Not Koza's; off by default.")
      .finish([](S& x) {
        x.geometry.max_steer = x.max_steer_deg * kPi / 180.0;
        x.rules.jackknife = x.jackknife_deg * kPi / 180.0;
        if (x.start_x_min > x.start_x_max)
          throw UsageError(
              fmt::format("start_x_min ({}) must not exceed start_x_max ({})", x.start_x_min, x.start_x_max));
        if (x.start_x_max > x.rules.x_max || x.start_y > x.rules.y_max)
          throw UsageError("the start region must lie inside the yard (start_x_max ≤ yard_x, start_y ≤ yard_y)");
      });
  r.add_task("truck_reversal", "Truck backer-upper (Nguyen & Widrow; Koza 1992): back a cab and trailer to the dock", s,
             [](const S& x) { return std::make_unique<TruckTask>(x); });
}

}  // namespace
}  // namespace truck

NEUROEVO_PLUGIN(truck::register_truck)
