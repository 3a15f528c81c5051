#pragma once
// A NEAT genome as a policy: the decoded network, one activation state per lane (recurrent links carry state from
// one decision to the next within an episode), and the action is the output with the highest activation (ties to
// the lowest action; SPEC §6).
#include "genome.hpp"
#include "network.hpp"
#include "neuroevo/policy.hpp"

namespace neuroevo::neat {

class NeatPolicy final : public Policy {
 public:
  explicit NeatPolicy(Genome genome) : genome_(std::move(genome)), network_(genome_) {}

  std::string kind() const override { return "neat_genome"; }
  int observation_size() const override { return network_.inputs(); }
  int num_actions() const override { return network_.outputs(); }
  std::unique_ptr<Controller> controller(int lanes) const override;
  nlohmann::json to_json() const override;
  static std::unique_ptr<Policy> from_json(const nlohmann::json& j);

  const Genome& genome() const { return genome_; }
  const Network& network() const { return network_; }

 private:
  Genome genome_;
  Network network_;
};

}  // namespace neuroevo::neat
