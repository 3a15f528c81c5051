#pragma once
// A NEAT genome as a policy: the decoded network, one activation state per lane (recurrent links carry state from
// one decision to the next within an episode). In a discrete action space the action is the output with the highest
// activation (ties to the lowest action; docs/design.md §6); in a box each output a ∈ [0, 1] gives one value,
// low + (high − low) · a.
#include "neat/genome.hpp"
#include "neat/network.hpp"
#include "neuroevo/policy.hpp"

namespace neuroevo::neat {

class NeatPolicy final : public Policy {
 public:
  // `bias`: the bias node's value (1 by default; NEAT 1.2.1's double pole feeds 0.5).
  explicit NeatPolicy(Genome genome, double bias = 1.0)
      : genome_(std::move(genome)), bias_(bias), network_(genome_, bias) {}

  std::string kind() const override { return "neat_genome"; }
  int observation_size() const override { return network_.inputs(); }
  int action_count() const override { return network_.outputs(); }
  bool supports(const ActionSpace& space) const override { return space.size() == network_.outputs(); }
  std::unique_ptr<Controller> controller(int lanes) const override;
  nlohmann::json to_json() const override;
  // Throws UsageError (or a JSON error) on malformed input.
  static NeatPolicy load(const nlohmann::json& j);

  const Genome& genome() const { return genome_; }
  const Network& network() const { return network_; }
  double bias() const { return bias_; }

 private:
  Genome genome_;
  double bias_;
  Network network_;
};

}  // namespace neuroevo::neat
