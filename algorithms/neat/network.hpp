#pragma once
// The network a NEAT genome decodes into (docs/design.md §6): sensors (inputs and a bias node holding a constant, 1 by
// default), outputs and hidden nodes joined by the enabled connections, steepened sigmoid 1/(1 + e^(−4.924273 x)),
// synchronous update.
//
// Activation follows NEAT 1.2.1's Network::activate: in one pass every non-sensor node sums weight × activation
// over its incoming links from nodes that are already active (sensors always are) and then all of them take their
// new activation at once. A decision runs one pass, and further passes only while some output has never been
// activated (at most 20, NEAT's abort count). State persists across decisions, so recurrent links carry the
// previous decision's activations; `reset` starts an episode.
//
// Lockstep batches (docs/design.md §8): `activate_batch` runs one decision for many episodes of the same network at
// once, node activations stored node-major across padded lanes and each link applied to all lanes, simd::kWidth at a
// time. Which nodes are active depends only on the topology and the number of passes so far, never on the inputs, so
// episodes that start together share the flags. Each lane's outputs equal `activate` on its inputs bit for bit.
#include <span>
#include <vector>

#include "neat/genome.hpp"
#include "neuroevo/simd.hpp"

namespace neuroevo::neat {

double steepened_sigmoid(double x);
simd::Batch steepened_sigmoid(const simd::Batch& x);

class Network {
 public:
  // `bias`: the value the bias node holds (NEAT 1.2.1 feeds 1.0 on XOR, 0.5 on double pole).
  explicit Network(const Genome& genome, double bias = 1.0);

  int inputs() const { return inputs_; }
  int outputs() const { return outputs_; }
  int size() const { return static_cast<int>(types_.size()); }

  struct State {
    std::vector<double> activation;
    std::vector<std::uint8_t> active;  // has the node been activated in this episode
  };
  State new_state() const;
  void reset(State& s) const;

  // One decision: loads `input` (inputs() values), activates, writes outputs() values. Returns false when some
  // output could not be reached within the abort count (it then reads 0).
  bool activate(State& s, std::span<const double> input, std::span<double> output) const;

  struct BatchState {
    std::size_t lanes = 0, padded = 0;
    std::vector<double> activation;    // size() × padded, node-major
    std::vector<std::uint8_t> active;  // per node, shared by all lanes
    std::vector<double> sum;
    std::vector<std::uint8_t> reached;
  };
  BatchState new_batch(std::size_t lanes) const;
  // Every lane back to the start of an episode (all activations 0, no node active).
  void reset(BatchState& s) const;
  // One decision for every lane: `input` holds inputs() columns of `padded` values (column j = input j of each
  // lane), `output` receives outputs() columns of `padded` values. Returns false as `activate` does.
  bool activate_batch(BatchState& s, const double* input, double* output) const;

 private:
  struct Link {
    int from, to;
    double weight;
  };
  int inputs_ = 0;
  int outputs_ = 0;
  std::vector<NodeType> types_;    // node index → type; sensors first (inputs, then bias), then outputs, hidden
  std::vector<int> output_index_;  // output k → node index
  std::vector<Link> links_;        // enabled connections
  // links_ grouped by target node, each group in links_' order (so each node sums its inputs in the same order);
  // a pass accumulates a node's sum in registers, one group at a time.
  struct Into {
    int to;
    std::size_t begin, end;  // in by_target_
  };
  std::vector<Link> by_target_;
  std::vector<Into> into_;

  template <class V>
  bool propagate(double* activation, std::uint8_t* active, double* sum, std::uint8_t* reached, std::size_t w,
                 const double* input, double* output) const;
  int bias_index_ = -1;
  double bias_ = 1.0;
};

}  // namespace neuroevo::neat
