#include "double_pole/double_pole.hpp"
#include "double_pole/double_pole_kernel.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

#include <fmt/format.h>

#include "neuroevo/policy.hpp"
#include "neuroevo/registry.hpp"

namespace neuroevo::double_pole {

namespace {

kernel::StateV<double> lanes_of(const State& s) {
  return {s[0], s[1], s[2], s[3], s[4], s[5]};
}
State state_of(const kernel::StateV<double>& s) {
  return {s.x, s.dx, s.th1, s.dth1, s.th2, s.dth2};
}

}  // namespace

State derivatives(const Physics& p, const State& s, double force) {
  return state_of(kernel::derivatives(kernel::Coefficients(p), lanes_of(s), force));
}

State decide(const Physics& p, const State& s, double output) {
  return state_of(kernel::decide(kernel::Coefficients(p), lanes_of(s), output));
}

bool failed(const State& s) {
  return kernel::failed(lanes_of(s));
}

namespace {

// How an episode is scored.
enum class Scoring : std::uint8_t {
  Steps,  // decisions balanced / max_steps (Markov training; solved after max_steps)
  Gruau,  // the damping fitness of Gruau et al. (1996) as NEAT 1.2.1 computes it (non-Markov training)
};

// The damping fitness (NEAT 1.2.1 CartPole::evalNet, non-Markov case): 0.1 · balanced / 1000, plus, once more than
// 100 decisions were balanced, 0.9 · 0.75 / J, where J sums |x| + |ẋ| + |θ1| + |θ̇1| over the states after the
// last 100 balanced decisions (the state of a failing decision is left out). A policy that keeps the cart and the
// long pole still scores high; one that balances by jiggling scores low.
double gruau_fitness(int balanced, double jiggle) {
  const double time = 0.1 * (static_cast<double>(balanced) / 1000.0);
  return balanced > 100 ? time + 0.9 * (0.75 / jiggle) : time;
}

constexpr std::size_t kJiggleWindow = 100;

// The lanes' states are kept structure-of-arrays (one column per quantity, padded to whole vector registers), and a
// decision runs the kernel across simd::kWidth lanes at a time; a chunk of a few running lanes takes a narrower
// register, a single one the scalar kernel (the same bits either way). Finished lanes keep their last state.
class PoleBatch final : public EpisodeBatch {
 public:
  PoleBatch(const Physics& p, bool velocities, Scoring scoring, int max_steps, std::span<const Point> points)
      : k_(p),
        velocities_(velocities),
        scoring_(scoring),
        max_steps_(max_steps),
        lanes_(points.size()),
        padded_((points.size() + simd::kWidth - 1) / simd::kWidth * simd::kWidth),
        columns_(6 * padded_, 0.0),
        output_(padded_, 0.0),
        obs_(static_cast<Eigen::Index>(points.size()), velocities ? 6 : 3),
        active_(points.size(), 1),
        steps_(points.size(), 0),
        last_(points.size(), 0.0),
        jiggle_(scoring == Scoring::Gruau ? points.size() : 0) {
    for (std::size_t i = 0; i < points.size(); ++i) {
      const auto& v = points[i].values;
      for (std::size_t j = 0; j < std::min<std::size_t>(v.size(), 6); ++j) column(j)[i] = v[j];
      observe(i);
    }
    running_.resize(lanes_);
    for (std::size_t i = 0; i < lanes_; ++i) running_[i] = i;
  }
  int lanes() const override { return static_cast<int>(lanes_); }
  const Observations& observations() const override { return obs_; }
  std::span<const std::uint8_t> active() const override { return active_; }
  void step(const ActionBatch& actions) override {
    const Observations& outputs = actions.values;
    for (const std::size_t i : running_) output_[i] = std::clamp(outputs(static_cast<Eigen::Index>(i), 0), 0.0, 1.0);
    // The running lanes, simd::kWidth at a time wherever they sit (gathered into one register: the kernel's lanes do
    // not interact). A chunk of a few lanes takes the narrowest register that holds it, a single one the scalar kernel.
    for (std::size_t r = 0; r < running_.size(); r += simd::kWidth) {
      const std::size_t n = std::min(simd::kWidth, running_.size() - r);
      if (n == 1) {
        const std::size_t one = running_[r];
        store(one, kernel::decide(k_, load<double>(one), output_[one]));
      } else if (n <= simd::Batch2::size) {
        decide_chunk<simd::Batch2>(r, n);
      } else if (n <= simd::Batch4::size) {
        decide_chunk<simd::Batch4>(r, n);
      } else {
        decide_chunk<simd::Batch>(r, n);
      }
    }
    for (const std::size_t i : running_) {
      observe(i);
      if (kernel::failed(load<double>(i))) {
        active_[i] = 0;
        last_[i] = 0.0;
        continue;
      }
      if (scoring_ == Scoring::Gruau)
        jiggle_[i][static_cast<std::size_t>(steps_[i]) % kJiggleWindow] =
            std::abs(column(0)[i]) + std::abs(column(1)[i]) + std::abs(column(2)[i]) + std::abs(column(3)[i]);
      ++steps_[i];
      last_[i] = 1.0 / max_steps_;
      if (steps_[i] >= max_steps_) active_[i] = 0;
    }
    std::erase_if(running_, [&](std::size_t i) { return active_[i] == 0; });
  }
  double last_reward(int lane) const override { return last_[static_cast<std::size_t>(lane)]; }
  Outcome outcome(int lane) const override {
    const auto i = static_cast<std::size_t>(lane);
    const int balanced = steps_[i];
    if (scoring_ == Scoring::Steps)
      return {static_cast<double>(balanced) / max_steps_, balanced >= max_steps_, std::max(balanced, 1)};
    // NEAT 1.2.1 counts a test start as balanced at 999 of its 1 000 decisions (a failure on the last one passes).
    return {gruau_fitness(balanced, jiggle(i)), balanced >= max_steps_ - 1, std::max(balanced, 1)};
  }
  std::vector<std::string> info_names() const override { return {"x", "dx", "theta1", "dtheta1", "theta2", "dtheta2"}; }
  void info(int lane, std::span<double> out) const override {
    for (std::size_t j = 0; j < std::min<std::size_t>(out.size(), 6); ++j)
      out[j] = column(j)[static_cast<std::size_t>(lane)];
  }

 private:
  // One decision of the n running lanes from running_[r] on, gathered into one register of type B.
  template <class B>
  void decide_chunk(std::size_t r, std::size_t n) {
    alignas(B::arch_type::alignment()) double lanes[7][B::size] = {};
    for (std::size_t q = 0; q < n; ++q) {
      for (std::size_t j = 0; j < 6; ++j) lanes[j][q] = column(j)[running_[r + q]];
      lanes[6][q] = output_[running_[r + q]];
    }
    const kernel::StateV<B> x{B::load_aligned(lanes[0]), B::load_aligned(lanes[1]), B::load_aligned(lanes[2]),
                              B::load_aligned(lanes[3]), B::load_aligned(lanes[4]), B::load_aligned(lanes[5])};
    const kernel::Live live = (kernel::Live{1} << n) - 1;
    const auto next = kernel::decide(k_, x, B::load_aligned(lanes[6]), live);
    const B* parts[6] = {&next.x, &next.dx, &next.th1, &next.dth1, &next.th2, &next.dth2};
    for (std::size_t j = 0; j < 6; ++j) parts[j]->store_aligned(lanes[j]);
    for (std::size_t q = 0; q < n; ++q)
      for (std::size_t j = 0; j < 6; ++j) column(j)[running_[r + q]] = lanes[j][q];
  }
  double* column(std::size_t j) { return columns_.data() + j * padded_; }
  const double* column(std::size_t j) const { return columns_.data() + j * padded_; }
  // Lanes i … i + width_of<V> − 1 of the state columns.
  template <class V>
  kernel::StateV<V> load(std::size_t i) const {
    return {simd::load<V>(column(0) + i), simd::load<V>(column(1) + i), simd::load<V>(column(2) + i),
            simd::load<V>(column(3) + i), simd::load<V>(column(4) + i), simd::load<V>(column(5) + i)};
  }
  void store(std::size_t i, const kernel::StateV<double>& s) {
    column(0)[i] = s.x;
    column(1)[i] = s.dx;
    column(2)[i] = s.th1;
    column(3)[i] = s.dth1;
    column(4)[i] = s.th2;
    column(5)[i] = s.dth2;
  }
  void observe(std::size_t i) {
    const auto r = static_cast<Eigen::Index>(i);
    if (!velocities_) {  // NEAT 1.2.1's non-Markov inputs: positions only
      obs_(r, 0) = column(0)[i] / 4.8;
      obs_(r, 1) = column(2)[i] / 0.52;
      obs_(r, 2) = column(4)[i] / 0.52;
      return;
    }
    obs_(r, 0) = column(0)[i] / 4.8;
    obs_(r, 1) = column(1)[i] / 2.0;
    obs_(r, 2) = column(2)[i] / 0.52;
    obs_(r, 3) = column(3)[i] / 2.0;
    obs_(r, 4) = column(4)[i] / 0.52;
    obs_(r, 5) = column(5)[i] / 2.0;
  }
  // J over the last (up to) 100 balanced states, oldest first.
  double jiggle(std::size_t i) const {
    const auto n = static_cast<std::size_t>(steps_[i]);
    const std::size_t count = std::min(n, kJiggleWindow);
    double sum = 0.0;
    for (std::size_t k = n - count; k < n; ++k) sum += jiggle_[i][k % kJiggleWindow];
    return sum;
  }
  kernel::Coefficients k_;
  bool velocities_;
  Scoring scoring_;
  int max_steps_;
  std::size_t lanes_, padded_;
  std::vector<double> columns_;  // x, ẋ, θ1, θ̇1, θ2, θ̇2: 6 columns of padded_ lanes
  std::vector<double> output_;   // this decision's clamped outputs, padded_
  Observations obs_;
  std::vector<std::uint8_t> active_;
  std::vector<std::size_t> running_;  // the lanes with active_ set, in order
  std::vector<int> steps_;
  std::vector<double> last_;
  std::vector<std::array<double, kJiggleWindow>> jiggle_;
};

struct Settings {
  int max_steps;
  double start_angle;
};

// The classic start: the long pole at start_angle (4°, 0.07 rad), everything else at rest (NEAT 1.2.1).
class DoublePoleTask final : public Task, public Starts {
 public:
  explicit DoublePoleTask(const Settings& s) : max_steps_(s.max_steps), start_angle_(s.start_angle) {}
  int observation_size() const override { return 6; }
  std::vector<std::string> observation_names() const override {
    return {"x/4.8", "dx/2", "theta1/0.52", "dtheta1/2", "theta2/0.52", "dtheta2/2"};
  }
  // The network's output a ∈ [0, 1]; the force is (a − 0.5) · 20 N.
  ActionSpace action_space() const override { return ActionSpace::box({0.0}, {1.0}); }
  int max_steps() const override { return max_steps_; }
  std::unique_ptr<EpisodeBatch> start(std::span<const Point> points) const override {
    return std::make_unique<PoleBatch>(Physics{}, true, Scoring::Steps, max_steps_, points);
  }
  const Starts* starts() const override { return this; }
  Point initial_point(Rng& /*rng*/) const override { return standard(); }
  Point offspring_point(std::span<const Point> /*survivors*/, Rng& /*rng*/) const override { return standard(); }
  std::vector<std::string> point_names() const override {
    return {"x", "dx", "theta1", "dtheta1", "theta2", "dtheta2"};
  }
  std::vector<Point> test_points() const override { return {standard()}; }
  std::optional<Point> success_point() const override { return standard(); }

 private:
  Point standard() const { return Point{{0.0, 0.0, start_angle_, 0.0, 0.0, 0.0}}; }
  int max_steps_;
  double start_angle_;
};

struct NvSettings {
  int max_steps;
  int long_steps;
  int required;
  double start_angle;
  double training_spread;
};

// Half-widths of the box the non-Markov test starts span (NEAT 1.2.1 pole2_epoch): x, ẋ, θ1, θ̇1 within ±2.16 m,
// ±1.35 m/s, ±3.6° and ±8.6°/s.
constexpr std::array<double, 4> kTestBox{2.16, 1.35, 0.06283152, 0.15009752};

// Episodes without velocity inputs (the harder, non-Markov benchmark): one episode of the standard start scored by the
// damping fitness trains; the goal is NEAT 1.2.1's two tests (Stanley & Miikkulainen 2002 §4.2): balance
// `long_steps` (100 000) decisions from the standard start, then at least `required` (200) of the 625 test starts for
// max_steps (1 000) decisions each.
class DoublePoleNvTask final : public Task, public Starts {
 public:
  explicit DoublePoleNvTask(const NvSettings& s) : s_(s) {}
  int observation_size() const override { return 3; }
  std::vector<std::string> observation_names() const override { return {"x/4.8", "theta1/0.52", "theta2/0.52"}; }
  ActionSpace action_space() const override { return ActionSpace::box({0.0}, {1.0}); }
  int max_steps() const override { return s_.max_steps; }
  // The damping fitness has no upper bound (J may be arbitrarily small).
  std::pair<double, double> fitness_range() const override { return {0.0, std::numeric_limits<double>::infinity()}; }
  std::unique_ptr<EpisodeBatch> start(std::span<const Point> points) const override {
    return std::make_unique<PoleBatch>(Physics{}, false, Scoring::Gruau, s_.max_steps, points);
  }
  const Starts* starts() const override { return this; }
  Point initial_point(Rng& rng) const override { return training_start(rng); }
  Point offspring_point(std::span<const Point> /*survivors*/, Rng& rng) const override { return training_start(rng); }
  // The generalization test (NEAT 1.2.1 pole2_epoch): x, ẋ, θ1, θ̇1 each at 0.05, 0.25, 0.5, 0.75 and 0.95 of
  // ±2.16 m, ±1.35 m/s, ±3.6° and ±8.6°/s, the short pole at rest: 5^4 = 625 starts.
  std::vector<std::string> point_names() const override {
    return {"x", "dx", "theta1", "dtheta1", "theta2", "dtheta2"};
  }
  std::vector<Point> test_points() const override {
    constexpr std::array<double, 5> kFractions{0.05, 0.25, 0.5, 0.75, 0.95};
    // The fraction f of [−h, h]: f · 2h − h (2h is exact, so these are 1.2.1's own numbers bit for bit).
    auto at = [](double f, double h) { return f * (2.0 * h) - h; };
    std::vector<Point> points;
    points.reserve(625);
    for (const double a : kFractions)
      for (const double b : kFractions)
        for (const double c : kFractions)
          for (const double d : kFractions)
            points.push_back(
                Point{{at(a, kTestBox[0]), at(b, kTestBox[1]), at(c, kTestBox[2]), at(d, kTestBox[3]), 0.0, 0.0}});
    return points;
  }
  bool has_goal() const override { return true; }
  bool solves(const Policy& policy) const override {
    return long_test(policy) && generalization(policy) >= s_.required;
  }
  bool goal_is_success_point() const override { return false; }
  TaskReport report(const Policy& champion) const override {
    TaskReport r;
    const bool long_ok = long_test(champion);
    const int general = generalization(champion);
    r.metrics = {{"long_test_passed", long_ok}, {"generalization", general}};
    r.headline =
        fmt::format("long test ({} decisions): {}; generalization: {} of 625 test starts balanced{}", s_.long_steps,
                    long_ok ? "passed" : "failed", general, long_ok && general >= s_.required ? " (solved)" : "");
    return r;
  }

 private:
  Point standard() const { return Point{{0.0, 0.0, s_.start_angle, 0.0, 0.0, 0.0}}; }
  // The standard start (NEAT 1.2.1), or with training_spread s > 0 a start drawn uniformly from s times the test
  // starts' box (x, ẋ, θ1, θ̇1 within ±2.16 m, ±1.35 m/s, ±3.6°, ±8.6°/s), the short pole at rest.
  Point training_start(Rng& rng) const {
    if (s_.training_spread <= 0.0) return standard();
    auto draw = [&](double half) { return rng.uniform(-s_.training_spread * half, s_.training_spread * half); };
    const double x = draw(kTestBox[0]), dx = draw(kTestBox[1]), theta = draw(kTestBox[2]), dtheta = draw(kTestBox[3]);
    return Point{{x, dx, theta, dtheta, 0.0, 0.0}};
  }
  bool long_test(const Policy& policy) const {
    const std::array<Point, 1> start{standard()};
    PoleBatch batch(Physics{}, false, Scoring::Steps, s_.long_steps, start);
    return play_batch(policy, batch, action_space()).front().solved;
  }
  int generalization(const Policy& policy) const {
    const auto points = test_points();
    int solved = 0;
    for (const Outcome& o : run_episodes(*this, policy, points)) solved += o.solved ? 1 : 0;
    return solved;
  }
  NvSettings s_;
};

}  // namespace

void register_double_pole(Registrar& r) {
  SettingsSchema<Settings> s;
  s.integer("max_steps", &Settings::max_steps, 100000, 1, 10000000,
            "Decisions balanced to solve the task (NEAT: 100 000).")
      .real("start_angle", &Settings::start_angle, 0.07, -0.6, 0.6,
            "Initial angle of the long pole (rad); 0.07 ≈ 4° as in NEAT.");
  r.add_task("double_pole", "Markov double pole balancing with velocities (Wieland; NEAT 1.2.1 equations)", s,
             [](const Settings& x) { return std::make_unique<DoublePoleTask>(x); });
  SettingsSchema<NvSettings> nv;
  nv.integer("max_steps", &NvSettings::max_steps, 1000, 101, 10000000,
             "Decisions of a training episode and of each generalization start (NEAT 1.2.1: 1 000).")
      .integer("long_steps", &NvSettings::long_steps, 100000, 1, 100000000,
               "Decisions the goal's first test balances from the standard start (NEAT 1.2.1: 100 000).")
      .integer("generalization_required", &NvSettings::required, 200, 0, 625,
               "Test starts (of 625) the goal's second test must balance (NEAT 1.2.1: 200).")
      .real("start_angle", &NvSettings::start_angle, 0.07, -0.6, 0.6,
            "Initial angle of the long pole (rad); 0.07 ≈ 4° as in NEAT.")
      .real("training_spread", &NvSettings::training_spread, 0.0, 0.0, 1.0,
            "0: train from the standard start (NEAT 1.2.1); s > 0: from starts drawn uniformly in s times the test "
            "starts' box (with algorithm.fresh_points, a new one each generation; docs/decisions.md).");
  r.add_task("double_pole_nv",
             "Non-Markov double pole balancing (no velocity inputs; Gruau's damping fitness, NEAT 1.2.1's tests)", nv,
             [](const NvSettings& x) { return std::make_unique<DoublePoleNvTask>(x); });
}

}  // namespace neuroevo::double_pole
