#pragma once
// NEAT genomes (Stanley & Miikkulainen 2002; the C++ distribution 1.2.1; docs/design.md §6): node genes and connection
// genes with historical markings (innovation numbers), the structural and weight mutations, crossover, and the
// compatibility distance used for speciation.
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <tuple>
#include <vector>

#include <nlohmann/json.hpp>

#include "neuroevo/random.hpp"

namespace neuroevo::neat {

enum class NodeType : std::uint8_t { Input, Bias, Output, Hidden };

struct NodeGene {
  int id = 0;
  NodeType type = NodeType::Hidden;
  friend bool operator==(const NodeGene&, const NodeGene&) = default;
};

struct ConnectionGene {
  int in = 0;
  int out = 0;
  double weight = 0.0;
  bool enabled = true;
  bool recurrent = false;
  std::int64_t innovation = 0;
  friend bool operator==(const ConnectionGene&, const ConnectionGene&) = default;
};

// Historical markings. Within one generation the same structural innovation (the same new link, or the split of
// the same connection) gets the same numbers in every genome; `new_generation` forgets the generation's list.
class InnovationTracker {
 public:
  InnovationTracker(int next_node_id, std::int64_t next_innovation)
      : next_node_(next_node_id), next_innovation_(next_innovation) {}
  std::int64_t link(int in, int out, bool recurrent);
  // An add-link mutation's link: its innovation and its weight, `weight` for the first genome that makes the link in
  // this generation and that genome's weight for every later one (NEAT 1.2.1 keeps the weight in the innovation).
  std::pair<std::int64_t, double> new_link(int in, int out, bool recurrent, double weight);
  // The split of connection `innovation`: the new node's id and the innovations of its in- and out-links.
  std::tuple<int, std::int64_t, std::int64_t> split(std::int64_t innovation);
  void new_generation();

  int next_node_id() const { return next_node_; }
  std::int64_t next_innovation() const { return next_innovation_; }
  nlohmann::json to_json() const;
  static InnovationTracker from_json(const nlohmann::json& j);

 private:
  int next_node_;
  std::int64_t next_innovation_;
  std::map<std::tuple<int, int, bool>, std::int64_t> links_;
  std::map<std::tuple<int, int, bool>, double> link_weights_;  // the weights of this generation's add-link links
  std::map<std::int64_t, std::tuple<int, std::int64_t, std::int64_t>> splits_;
};

// Values and defaults come from NEAT's settings (neat.cpp, the one place they are declared).
struct MutationSettings {
  static constexpr double kMaxWeight = 8.0;  // NEAT 1.2.1 clamps weights to ±8
  double weight_power;                       // weight mut. power (Table 3)
  double p_add_link_recurrent;               // p(recur. link): an add-link attempt looks for a recurrent link
  int new_link_tries;
  // Add node in genomes of fewer than 15 genes: the first eligible gene, moving on with probability 0.3 (a branch
  // NEAT 1.2.1 ships disabled, `if (false)`). Otherwise, and always in 1.2.1, 20 random
  // tries.
  bool add_node_old_genes = false;
  double max_weight = kMaxWeight;
};

struct CompatibilitySettings {
  double c1, c2, c3;  // excess, disjoint, weight difference (Table 3)
};

class Genome {
 public:
  Genome() = default;
  // A minimal genome: inputs, a bias node and outputs, every input and the bias connected to every output with
  // weights uniform in ±1 (NEAT 1.2.1 starter genome). Node ids: inputs 1…n, bias n+1, outputs after.
  static Genome minimal(int inputs, int outputs, InnovationTracker& tracker, Rng& rng);

  const std::vector<NodeGene>& nodes() const { return nodes_; }
  const std::vector<ConnectionGene>& connections() const { return connections_; }  // sorted by innovation
  int inputs() const;
  int outputs() const;
  int hidden() const;

  // Mutations (docs/design.md §6). Each returns whether the genome changed.
  void mutate_weights(const MutationSettings& s, Rng& rng);
  bool mutate_add_node(InnovationTracker& tracker, Rng& rng, bool old_genes_first = false);
  bool mutate_add_link(const MutationSettings& s, InnovationTracker& tracker, Rng& rng);
  bool mutate_toggle_enable(Rng& rng);
  bool mutate_reenable();

  // Crossover; `a_fitter` says which parent's disjoint and excess genes are inherited (NEAT 1.2.1: the fitter
  // parent's; on equal fitness the caller decides).
  static Genome crossover_multipoint(const Genome& a, const Genome& b, bool a_fitter, Rng& rng);
  static Genome crossover_average(const Genome& a, const Genome& b, bool a_fitter, Rng& rng);

  // δ = c1·E + c2·D + c3·W̄ (N = 1, docs/design.md §6): E excess and D disjoint genes, W̄ the mean weight difference of
  // the matching genes.
  static double distance(const Genome& a, const Genome& b, const CompatibilitySettings& c);

  // Whether a link in → out closes a cycle (out reaches in through enabled and disabled links alike).
  bool creates_cycle(int in, int out) const;

  // Builds a genome from genes (sorted here); throws UsageError if a connection joins unknown nodes or feeds a
  // sensor.
  static Genome from_genes(std::vector<NodeGene> nodes, const std::vector<ConnectionGene>& connections);
  nlohmann::json to_json() const;
  static Genome from_json(const nlohmann::json& j);
  std::string to_dot() const;

  friend bool operator==(const Genome&, const Genome&) = default;

 private:
  void add_connection(ConnectionGene c);  // keeps the innovation order
  const NodeGene* node(int id) const;
  std::vector<NodeGene> nodes_;              // sorted by id
  std::vector<ConnectionGene> connections_;  // sorted by innovation
};

}  // namespace neuroevo::neat
