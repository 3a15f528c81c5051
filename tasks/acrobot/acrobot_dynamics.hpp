#pragma once
// Spong's two-link acrobot in the "book" form of Sutton & Barto / Gymnasium, written in the paper's angle convention
// (docs/design.md §3): θ1 is link 1's angle counter-clockwise from the horizontal (hanging straight down is 3π/2, the
// handstand π/2), θ2 is link 2 relative to link 1. Integrated with classic 4th-order Runge–Kutta.
//
// These are the scalar entry points (one state at a time). They and the lockstep batch share one definition,
// acrobot_kernel.hpp, and agree bit for bit; sin and cos are neuroevo/vmath.hpp's, not libm's.
#include <array>

namespace neuroevo::acrobot {

// Values and defaults come from the task's settings (acrobot_task.cpp, the one place they are declared).
struct Physics {
  double m1, m2;       // link masses
  double l1, l2;       // link lengths
  double lc1, lc2;     // distance to the centre of mass (docs/design.md §3: 0.5, option lc)
  double i1, i2;       // moments of inertia
  double g;            // gravitational acceleration
  double dt;           // integration step (s)
  int substeps;        // integration steps per decision (5 Hz control)
  bool clip_velocity;  // Gymnasium's |θ̇1| ≤ 4π, |θ̇2| ≤ 9π (off by default, docs/design.md §3)
};

// θ1, θ2, θ̇1, θ̇2.
using State = std::array<double, 4>;

// ds/dt under torque tau (docs/design.md §3 equations).
State derivatives(const Physics& p, const State& s, double tau);
// One classic RK4 step of length h.
State rk4_step(const Physics& p, const State& s, double tau, double h);
// One decision: `substeps` RK4 steps of dt holding tau, then angles wrapped (θ1 to [0, 2π), θ2 to [−π, π)) and,
// if enabled, velocities clipped.
State decide(const Physics& p, const State& s, double tau);
// Total mechanical energy (kinetic + potential, zero at the pivot height): conserved when tau = 0.
double energy(const Physics& p, const State& s);

// Angle helpers.
double wrap_0_2pi(double a);
double wrap_pi(double a);
// Distance between two angles along the circle, in [0, π].
double angular_distance(double a, double b);

}  // namespace neuroevo::acrobot
