#include "capture_region.hpp"

#include <cmath>
#include <numbers>

namespace neuroevo::acrobot {

bool CaptureRegion::in_position(const State& s) const {
  constexpr double up = std::numbers::pi / 2.0;
  return angular_distance(s[0], up) <= position_tolerance && angular_distance(s[0] + s[1], up) <= position_tolerance;
}

RewardTerms reward_terms(const CaptureRegion& region, DurationReward duration, const State& s, int ts, int d_max) {
  RewardTerms r;
  const bool in_window = region.in_position(s);
  // Eq. 2
  r.fp = in_window ? 1.0 : (std::sin(s[0]) + std::sin(s[0] + s[1]) + 2.0) / 4.0;
  // Eq. 3
  const double v1 = std::abs(s[2]), v2 = std::abs(s[3]);
  if (!in_window || v1 > region.velocity_limit || v2 > region.velocity_limit) {
    r.fv = 0.0;
  } else {
    const bool small = region.velocity_rule == VelocityRule::Any
                           ? (v1 < region.velocity_tolerance || v2 < region.velocity_tolerance)
                           : (v1 < region.velocity_tolerance && v2 < region.velocity_tolerance);
    r.fv = small ? 1.0 : (2.0 * region.velocity_limit - v1 - v2) / (2.0 * region.velocity_limit);
  }
  // Eq. 4 (SPEC §3 F_d: a faster arrival scores more unless as_printed)
  if (r.fv == 1.0) {
    r.fd =
        duration == DurationReward::Faster ? static_cast<double>(d_max - ts) / d_max : static_cast<double>(ts) / d_max;
  }
  r.reward = (r.fp + r.fv + r.fd) / 3.0;
  r.in_capture = in_window && r.fv == 1.0;
  return r;
}

}  // namespace neuroevo::acrobot
