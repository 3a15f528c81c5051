#include "acrobot/acrobot_task.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include <fmt/format.h>

#include "acrobot/acrobot_kernel.hpp"
#include "neuroevo/errors.hpp"
#include "neuroevo/lanes.hpp"
#include "neuroevo/policy.hpp"
#include "neuroevo/registry.hpp"
#include "neuroevo/trajectory.hpp"

namespace neuroevo::acrobot {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

State start_state(const Point& p) {
  if (p.values.size() == 4) return {wrap_0_2pi(p.values[0]), wrap_pi(p.values[1]), p.values[2], p.values[3]};
  if (p.values.size() != 1)
    throw UsageError(fmt::format("acrobot: a start point holds θ1 or θ1, θ2, θ̇1, θ̇2, not {} values", p.values.size()));
  return {wrap_0_2pi(p.values[0]), 0.0, 0.0, 0.0};
}

// Episodes from many starts, advanced in lockstep. The state lives structure-of-arrays in columns padded to a whole
// number of vector registers; each step runs the kernel (acrobot_kernel.hpp) over simd::kWidth lanes at a time, skips
// registers whose lanes have all ended and keeps the old values of ended lanes in the others. A lane's values sit in
// its slot of the columns; when lanes end so that the running ones would fit in fewer registers, the running lanes
// move to the first slots (their order kept), so the registers stay full (docs/performance.md, "Lane compaction").
// Where a lane's values sit never changes them.
class AcrobotBatch final : public EpisodeBatch {
 public:
  AcrobotBatch(const Settings& s, std::span<const Point> points)
      : s_(s),
        k_(s.physics),
        n_(static_cast<int>(points.size())),
        padded_((points.size() + simd::kWidth - 1) / simd::kWidth * simd::kWidth),
        obs_(n_, s.observe_energy ? 5 : 4),
        active_(points.size(), 1),
        steps_(points.size(), 0),
        solved_(points.size(), 0),
        slot_(points.size()),
        lanes_(kColumns * padded_, 0.0),
        moved_(kColumns * padded_, 0.0) {
    for (std::size_t i = 0; i < points.size(); ++i) {
      const State x = start_state(points[i]);
      for (std::size_t j = 0; j < 4; ++j) column(j)[i] = x[j];
      column(kLive)[i] = 1.0;
      slot_[i] = i;
    }
    publish();
  }

  int lanes() const override { return n_; }
  const Observations& observations() const override { return obs_; }
  std::span<const std::uint8_t> active() const override { return active_; }

  void step(const ActionBatch& actions) override {
    static constexpr std::array<double, 3> kTorque{-1.0, 0.0, 1.0};
    double* tau = column(kTau);
    double* ts = column(kTs);
    for (std::size_t i = 0; i < active_.size(); ++i) {
      if (active_[i] == 0) continue;
      tau[slot_[i]] = kTorque[static_cast<std::size_t>(std::clamp(actions.index[i], 0, 2))];
      ts[slot_[i]] = static_cast<double>(steps_[i] + 1);
    }
    for (std::size_t b = 0; b < padded_; b += simd::kWidth) advance<simd::Batch>(b);
    const double* capture = column(kCapture);
    std::size_t running = 0;
    for (std::size_t i = 0; i < active_.size(); ++i) {
      if (active_[i] == 0) continue;
      const int t = ++steps_[i];
      if (capture[slot_[i]] != 0.0) {
        solved_[i] = 1;
        active_[i] = 0;
      } else if (t >= s_.max_steps) {
        active_[i] = 0;
      }
      if (active_[i] == 0) column(kLive)[slot_[i]] = 0.0;
      running += active_[i];
    }
    compact(running);
    publish();
  }

  double last_reward(int lane) const override { return column(kReward)[slot_[static_cast<std::size_t>(lane)]]; }

  Outcome outcome(int lane) const override {
    const auto u = static_cast<std::size_t>(lane);
    return {column(kBest)[slot_[u]], solved_[u] != 0, steps_[u]};
  }

  std::vector<std::string> info_names() const override {
    return {"theta1", "theta2", "dtheta1", "dtheta2", "action", "Fp", "Fv", "Fd", "G", "in_capture_region"};
  }

  void info(int lane, std::span<double> out) const override {
    const auto u = slot_[static_cast<std::size_t>(lane)];
    const std::array<double, 10> v{column(0)[u],     column(1)[u],       column(2)[u],   column(3)[u],
                                   column(kTau)[u],  column(kFp)[u],     column(kFv)[u], column(kFd)[u],
                                   column(kBest)[u], column(kCapture)[u]};
    std::copy_n(v.begin(), std::min(out.size(), v.size()), out.begin());
  }

 private:
  // Columns of lanes_: the state θ1, θ2, θ̇1, θ̇2 (0–3), then the rest of each lane's episode.
  enum Column : std::size_t { kTau = 4, kTs, kLive, kBest, kFp, kFv, kFd, kReward, kCapture, kColumns };
  double* column(std::size_t c) { return lanes_.data() + c * padded_; }
  const double* column(std::size_t c) const { return lanes_.data() + c * padded_; }

  // One decision for the lanes [b, b + width) that are still running.
  template <class V>
  void advance(std::size_t b) {
    const V live = simd::load<V>(column(kLive) + b);
    const auto running = live > V(0.0);
    if (!simd::any(running)) return;
    const kernel::StateV<V> before{simd::load<V>(column(0) + b), simd::load<V>(column(1) + b),
                                   simd::load<V>(column(2) + b), simd::load<V>(column(3) + b)};
    const auto after = kernel::decide(s_.physics, k_, before, simd::load<V>(column(kTau) + b));
    const auto r = kernel::reward_terms(s_.region, s_.duration, after, simd::load<V>(column(kTs) + b), s_.max_steps);
    auto keep = [&](std::size_t c, const V& fresh) {
      simd::store(column(c) + b, simd::select(running, fresh, simd::load<V>(column(c) + b)));
    };
    keep(0, after.th1);
    keep(1, after.th2);
    keep(2, after.w1);
    keep(3, after.w2);
    keep(kFp, r.fp);
    keep(kFv, r.fv);
    keep(kFd, r.fd);
    keep(kReward, r.reward);
    keep(kBest, simd::max(simd::load<V>(column(kBest) + b), r.reward));  // G = max over t (Eq. 5)
    keep(kCapture, simd::select(r.in_capture, V(1.0), V(0.0)));
  }

  // Observations: lane i's row holds the state in its slot (and, with observe_energy, its energy_to_go).
  void publish() {
    for (Eigen::Index j = 0; j < 4; ++j) {
      const double* c = column(static_cast<std::size_t>(j));
      for (Eigen::Index i = 0; i < n_; ++i) obs_(i, j) = c[slot_[static_cast<std::size_t>(i)]];
    }
    if (!s_.observe_energy) return;
    for (Eigen::Index i = 0; i < n_; ++i)
      obs_(i, 4) = AcrobotTask::energy_to_go(s_.physics, {obs_(i, 0), obs_(i, 1), obs_(i, 2), obs_(i, 3)});
  }

  // The running lanes to the first slots when that frees a register (neuroevo/lanes.hpp).
  void compact(std::size_t running) {
    compact_lanes({lanes_, moved_, kColumns, padded_, kLive}, active_, slot_, running);
  }

  const Settings& s_;
  kernel::Coefficients k_;
  int n_;
  std::size_t padded_;
  Observations obs_;
  std::vector<std::uint8_t> active_;
  std::vector<int> steps_;
  std::vector<std::uint8_t> solved_;
  std::vector<std::size_t> slot_;  // lane → its slot in the columns
  std::vector<double> lanes_;
  std::vector<double> moved_;  // the columns' next layout while lanes move
};

}  // namespace

SettingsSchema<Settings> settings(Variant v) {
  using S = Settings;
  using P = Physics;
  using C = CaptureRegion;
  SettingsSchema<S> s;
  s.real("m1", member(&S::physics, &P::m1), 1.0, 0.01, 100.0, "Mass of link 1 (kg).")
      .real("m2", member(&S::physics, &P::m2), 1.0, 0.01, 100.0, "Mass of link 2 (kg).")
      .real("l1", member(&S::physics, &P::l1), 1.0, 0.01, 100.0, "Length of link 1 (m), Table 1.")
      .real("l2", member(&S::physics, &P::l2), 1.0, 0.01, 100.0, "Length of link 2 (m), Table 1.")
      .real("lc", member(&S::physics, &P::lc1), 0.5, 0.01, 100.0,
            "Distance to each link's centre of mass (m); Table 1 prints 1.0 (docs/design.md §3).")
      .real("i1", member(&S::physics, &P::i1), 1.0, 0.001, 100.0, "Moment of inertia of link 1, Table 1.")
      .real("i2", member(&S::physics, &P::i2), 1.0, 0.001, 100.0, "Moment of inertia of link 2, Table 1.")
      .real("g", member(&S::physics, &P::g), 9.8, 0.0, 100.0, "Gravitational acceleration, Table 1.")
      .real("dt", member(&S::physics, &P::dt), 0.05, 1e-5, 1.0, "RK4 integration step (s), Table 1.")
      .integer("substeps", member(&S::physics, &P::substeps), 4, 1, 1000,
               "Integration steps per decision (5 Hz control at dt = 0.05).")
      .integer("max_steps", &S::max_steps, 200, 1, 100000, "D_max: decisions per episode at most, Table 1.")
      .flag("clip_velocity", member(&S::physics, &P::clip_velocity), false,
            "Clip velocities to Gymnasium's 4π and 9π rad/s (docs/design.md §3: off).")
      .real("position_tolerance", member(&S::region, &C::position_tolerance), 0.3, 0.0, 3.2,
            "Capture region: θ1 and θ1+θ2 within π/2 ± this (rad).")
      .real("velocity_tolerance", member(&S::region, &C::velocity_tolerance), 0.3, 0.0, 100.0,
            "Capture region: velocities below this are small (rad/s).")
      .real("velocity_limit", member(&S::region, &C::velocity_limit), 2.0, 0.0, 100.0,
            "Eq. 3: F_v = 0 when a velocity exceeds this (rad/s).")
      .choice("velocity_rule", member(&S::region, &C::velocity_rule), "any",
              std::vector<std::pair<std::string, VelocityRule>>{{"any", VelocityRule::Any}, {"all", VelocityRule::All}},
              "Eq. 3 'small': any = |θ̇1|<tol or |θ̇2|<tol as printed; all = both (docs/design.md §3).")
      .choice("duration_reward", &S::duration, "faster",
              std::vector<std::pair<std::string, DurationReward>>{{"faster", DurationReward::Faster},
                                                                  {"as_printed", DurationReward::AsPrinted}},
              "Eq. 4: faster = (D_max − t_s)/D_max (docs/design.md §3); as_printed = t_s/D_max.")
      .real("p_pf", &S::p_pf, 0.5, 0.0, 1.0, "Probability a new point is the swing-up start (§3.5).")
      .real("offset", &S::offset, 0.05, 0.0, 3.2, "Offspring point: parent θ1 ± this (rad), sign at random (§3.5).")
      .real("start_theta1", &S::start_theta1, kHanging, 0.0, kTwoPi,
            "The swing-up start θ1 (rad); 3π/2 hangs straight down.")
      .integer("test_points", &S::test_points, 200, 1, 100000, "Test set: starts θ1 = k·2π/N, k = 0…N−1 (§3.4).")
      .flag("observe_energy", &S::observe_energy, false,
            "A fifth observation, energy_to_go = E_upright − E: the mechanical energy the Acrobot lacks to stand "
            "upright at rest (not in the paper; docs/decisions.md).")
      .finish([](S& x) {
        x.physics.lc2 = x.physics.lc1;  // one key, both links
        if (x.physics.lc1 > x.physics.l1)
          throw UsageError(
              fmt::format("acrobot: lc ({}) must not exceed the link length l1 ({})", x.physics.lc1, x.physics.l1));
      });
  if (v == Variant::Generalization) s.set_default("p_pf", 0.0);
  if (v == Variant::Handstand) s.set_default("p_pf", 1.0);
  return s;
}

Settings defaults() {
  return settings(Variant::SwingUp).defaults();
}

std::vector<std::string> AcrobotTask::observation_names() const {
  std::vector<std::string> names{"theta1", "theta2", "dtheta1", "dtheta2"};
  if (s_.observe_energy) names.emplace_back("energy_to_go");
  return names;
}

ObservationBounds AcrobotTask::observation_bounds() const {
  const double v1 = s_.physics.clip_velocity ? 4 * std::numbers::pi : std::numeric_limits<double>::infinity();
  const double v2 = s_.physics.clip_velocity ? 9 * std::numbers::pi : std::numeric_limits<double>::infinity();
  ObservationBounds b{{0.0, -std::numbers::pi, -v1, -v2}, {kTwoPi, std::numbers::pi, v1, v2}};
  if (s_.observe_energy) {
    b.low.push_back(-std::numeric_limits<double>::infinity());
    b.high.push_back(energy_to_go(s_.physics, {kHanging, 0.0, 0.0, 0.0}));  // the least energy there is
  }
  return b;
}

double AcrobotTask::energy_to_go(const Physics& p, const State& s) {
  const double upright = p.g * (p.m1 * p.lc1 + p.m2 * (p.l1 + p.lc2));
  return upright - energy(p, s);
}

std::unique_ptr<EpisodeBatch> AcrobotTask::start(std::span<const Point> points) const {
  return std::make_unique<AcrobotBatch>(s_, points);
}

Point AcrobotTask::initial_point(Rng& rng) const {
  if (rng.bernoulli(s_.p_pf)) return Point{{s_.start_theta1}};
  return Point{{rng.uniform(0.0, kTwoPi)}};
}

Point AcrobotTask::offspring_point(std::span<const Point> survivors, Rng& rng) const {
  if (rng.bernoulli(s_.p_pf) || survivors.empty()) return Point{{s_.start_theta1}};
  const Point& parent = survivors[rng.below(survivors.size())];
  const double sign = rng.bernoulli(0.5) ? 1.0 : -1.0;
  return Point{{wrap_0_2pi(parent.values.at(0) + sign * s_.offset)}};
}

std::vector<Point> AcrobotTask::test_points() const {
  std::vector<Point> pts;
  pts.reserve(static_cast<std::size_t>(s_.test_points));
  for (int k = 0; k < s_.test_points; ++k) pts.push_back(Point{{k * kTwoPi / s_.test_points}});
  return pts;
}

bool AcrobotTask::is_trivial(const Point& p) const {
  return angular_distance(p.values.at(0), kUpright) <= s_.region.position_tolerance;
}

double AcrobotTask::distance(const Point& a, const Point& b) const {
  const double d1 = angular_distance(a.values.at(0), b.values.at(0));
  double sum = d1 * d1;
  for (std::size_t i = 1; i < std::max(a.values.size(), b.values.size()); ++i) {
    const double d = (i < a.values.size() ? a.values[i] : 0.0) - (i < b.values.size() ? b.values[i] : 0.0);
    sum += d * d;
  }
  return std::sqrt(sum);
}

std::vector<std::pair<std::string, double>> AcrobotTask::spread(std::span<const Point> points) const {
  if (points.empty()) return {};
  double c = 0.0;
  double s = 0.0;
  for (const Point& p : points) {
    c += std::cos(p.values.at(0));
    s += std::sin(p.values.at(0));
  }
  const double n = static_cast<double>(points.size());
  const double r = std::clamp(std::hypot(c, s) / n, 1e-12, 1.0);
  return {{"points_theta1_sd", std::sqrt(-2.0 * std::log(r))}};
}

void AcrobotTask::check_point(const Point& p) const {
  if (p.values.size() != 1 && p.values.size() != 4)
    throw UsageError(fmt::format("acrobot: a start point holds θ1 or θ1, θ2, θ̇1, θ̇2, not {} values", p.values.size()));
}

Point AcrobotTask::parse_point(const std::string& text) const {
  Point p = Starts::parse_point(text);
  if (p.values.size() != 1 && p.values.size() != 4)
    throw UsageError(fmt::format("acrobot start '{}': give θ1, or θ1,θ2,θ̇1,θ̇2", text));
  return p;
}

TaskReport AcrobotTask::report(const Policy& champion) const {
  TaskReport r;
  const Point start = *success_point();
  const std::vector<Point> one{start};
  const Outcome swing = run_episodes(*this, champion, one).front();
  r.metrics["swing_up_steps"] = swing.solved ? nlohmann::json(swing.steps) : nlohmann::json(nullptr);
  r.metrics["swing_up_fitness"] = swing.fitness;

  r.tables.emplace_back("champion_trajectory", policy_trajectory(*this, champion, start));

  r.headline = swing.solved
                   ? fmt::format("swing-up: the champion reaches the capture region in {} decisions", swing.steps)
                   : fmt::format(
                         "swing-up: the champion does not reach the capture region from θ1 = {:.4f} within {} "
                         "decisions (G = {:.4f})",
                         s_.start_theta1, s_.max_steps, swing.fitness);
  return r;
}

void register_acrobot(Registrar& r) {
  auto add = [&r](const char* name, const char* summary, Variant v) {
    r.add_task(name, summary, settings(v), [](const Settings& s) { return std::make_unique<AcrobotTask>(s); });
  };
  add("acrobot_handstand", "Acrobot handstand (Spong, RK4): dynamics and reward from a chosen start",
      Variant::Handstand);
  add("acrobot_swingup", "Acrobot handstand from the hanging start; points biased to it (p_pf = 0.5)",
      Variant::SwingUp);
  add("acrobot_generalization", "Acrobot handstand from uniform starts; judged on 200 test starts",
      Variant::Generalization);
}

}  // namespace neuroevo::acrobot
