#pragma once
// double_pole: Markov double pole balancing with velocities (Wieland 1991; the equations and constants of NEAT
// 1.2.1's CartPole, as in Stanley & Miikkulainen 2002 §4.2). A cart on a 4.8 m track carries two hinged poles
// (half-lengths 0.5 m and 0.05 m, masses 0.1 kg and 0.01 kg); the network's output a ∈ [0, 1] pushes the cart
// with force (a − 0.5) · 20 N. Each decision integrates two RK4 steps of 0.01 s. The episode fails when the cart
// leaves ±2.4 m or a pole leans more than 36°; it is solved after `max_steps` decisions (100 000) balanced.
// Observations: x/4.8, ẋ/2, θ1/0.52, θ̇1/2, θ2/0.52, θ̇2/2. Outcome: decisions balanced / max_steps.
//
// double_pole_nv: the same cart without velocity inputs (x/4.8, θ1/0.52, θ2/0.52), NEAT 1.2.1's non-Markov setup:
// training episodes of 1 000 decisions scored by Gruau's damping fitness; the goal is balancing 100 000 decisions
// from the standard start and then at least 200 of 625 test starts for 1 000 decisions (Stanley & Miikkulainen 2002).
#include <array>

namespace neuroevo::double_pole {

// x, ẋ, θ1, θ̇1, θ2, θ̇2
using State = std::array<double, 6>;

struct Physics {
  double gravity = -9.8;
  double cart_mass = 1.0;
  double pole1_mass = 0.1, pole1_half_length = 0.5;
  double pole2_mass = 0.01, pole2_half_length = 0.05;
  double pole_friction = 0.000002;  // MUP
  double force_magnitude = 10.0;
  double tau = 0.01;
};

State derivatives(const Physics& p, const State& s, double force);
// One decision: two RK4 steps of tau holding the force of output a ∈ [0, 1].
State decide(const Physics& p, const State& s, double output);
bool failed(const State& s);

}  // namespace neuroevo::double_pole
