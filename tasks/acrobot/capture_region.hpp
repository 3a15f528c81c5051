#pragma once
// The capture region and the per-decision reward of the handstand task (paper Eqs. 2–5, docs/design.md §3).
#include "acrobot/acrobot_dynamics.hpp"

namespace neuroevo::acrobot {

enum class VelocityRule { Any, All };             // Eq. 3 as printed ("or") / both velocities small
enum class DurationReward { Faster, AsPrinted };  // docs/design.md §3 F_d decision / t_s / D_max as printed

// Values and defaults come from the task's settings (acrobot_task.cpp).
struct CaptureRegion {
  double position_tolerance;  // θ1 and θ1 + θ2 within π/2 ± this (wrapped angular distance)
  double velocity_tolerance;  // "small" velocities for F_v = 1
  double velocity_limit;      // F_v = 0 beyond this
  VelocityRule velocity_rule;

  bool in_position(const State& s) const;
};

struct RewardTerms {
  double fp = 0.0;          // Eq. 2: position (1 inside the window, else the feet's normalised height)
  double fv = 0.0;          // Eq. 3: velocity
  double fd = 0.0;          // Eq. 4: duration
  double reward = 0.0;      // (F_p + F_v + F_d) / 3
  bool in_capture = false;  // F_p = F_v = 1: the episode ends here
};

// Terms after decision number `ts` (1 after the first decision) of at most `d_max`.
RewardTerms reward_terms(const CaptureRegion& region, DurationReward duration, const State& s, int ts, int d_max);

}  // namespace neuroevo::acrobot
