#pragma once
// The Acrobot handstand family (paper §3, docs/design.md §3):
//   acrobot_handstand       the bare task (dynamics + reward) from a caller-chosen start
//   acrobot_swingup         point population biased to the hanging start (p_pf = 0.5)
//   acrobot_generalization  uniform starts (p_pf = 0), judged on 200 equally spaced starts
// A point is θ1 (θ2 = 0, velocities 0), or a full state θ1, θ2, θ̇1, θ̇2.
#include <memory>
#include <numbers>
#include <vector>

#include "acrobot/acrobot_dynamics.hpp"
#include "acrobot/capture_region.hpp"
#include "neuroevo/settings.hpp"
#include "neuroevo/task.hpp"

namespace neuroevo::acrobot {

constexpr double kHanging = 3.0 * std::numbers::pi / 2.0;  // the swing-up start, θ1 = 3π/2
constexpr double kUpright = std::numbers::pi / 2.0;

enum class Variant { Handstand, SwingUp, Generalization };

// Every value is declared once, with its key, default, range and doc, in settings() (acrobot_task.cpp).
struct Settings {
  Physics physics;
  CaptureRegion region;
  DurationReward duration;
  int max_steps;        // D_max
  double p_pf;          // probability a new point is the swing-up start
  double offset;        // ± offset of an offspring point from its parent
  double start_theta1;  // the swing-up start
  int test_points;
  bool observe_energy;  // a fifth observation: the energy the Acrobot lacks to stand upright at rest
};

// The task's parameters bound to Settings; the variant sets p_pf's default.
SettingsSchema<Settings> settings(Variant v);
// The defaults of acrobot_swingup (the paper's setup).
Settings defaults();

class AcrobotTask final : public Task, public Starts {
 public:
  explicit AcrobotTask(Settings s) : s_(s) {}

  int observation_size() const override { return s_.observe_energy ? 5 : 4; }
  std::vector<std::string> observation_names() const override;
  // θ1 ∈ [0, 2π], θ2 ∈ [−π, π] (wrapped after every decision); the velocities are unbounded unless clipped;
  // energy_to_go (observe_energy) at most 2·E_upright, at rest hanging straight down, and unbounded below.
  ObservationBounds observation_bounds() const override;
  ActionSpace action_space() const override { return ActionSpace::discrete({-1.0, 0.0, 1.0}); }  // torque τ
  int max_steps() const override { return s_.max_steps; }

  std::unique_ptr<EpisodeBatch> start(std::span<const Point> points) const override;

  const Starts* starts() const override { return this; }
  Point initial_point(Rng& rng) const override;
  Point offspring_point(std::span<const Point> survivors, Rng& rng) const override;
  std::vector<Point> test_points() const override;
  Point parse_point(const std::string& text) const override;
  void check_point(const Point& p) const override;  // θ1, or θ1, θ2, θ̇1, θ̇2
  bool test_point_counts(const Point& p) const override { return !is_trivial(p); }
  std::vector<std::string> point_names() const override { return {"theta1"}; }
  // trajectory.png: the champion's swing-up (scripts/pictures/acrobot_pictures.py).
  std::vector<Picture> pictures() const override { return {{"trajectory.png", "acrobot_pictures.py"}}; }
  // θ1 on the circle (the angle between two starts), plus the other values of full states, Euclidean.
  double distance(const Point& a, const Point& b) const override;
  // Two offspring steps (2 × offset): a test start that close to a training start is covered.
  std::optional<double> coverage_radius() const override { return 2.0 * s_.offset; }
  // points_theta1_sd: the circular standard deviation of θ1, √(−2 ln R) with R the mean resultant length.
  std::vector<std::pair<std::string, double>> spread(std::span<const Point> points) const override;
  std::optional<Point> success_point() const override { return Point{{s_.start_theta1}}; }

  // swing_up_steps, swing_up_fitness and the table champion_trajectory (the test set is judged by the runner).
  TaskReport report(const Policy& champion) const override;

  // energy_to_go: E_upright − E(s), E_upright the energy at rest upright (0 there, 2·E_upright hanging at rest).
  static double energy_to_go(const Physics& p, const State& s);

  // Test points within the position tolerance of upright: doing nothing already solves them.
  bool is_trivial(const Point& p) const;
  const Settings& settings() const { return s_; }

 private:
  Settings s_;
};

}  // namespace neuroevo::acrobot
