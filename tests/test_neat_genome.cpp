// NEAT genomes and networks (docs/design.md §6): innovation numbers, the compatibility distance, crossover alignment,
// structural mutations and the activation of hand-built networks.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <set>

#include "neat/genome.hpp"
#include "neat/network.hpp"
#include "neuroevo/errors.hpp"

using namespace neuroevo;
using namespace neuroevo::neat;

namespace {

Genome make(std::vector<NodeGene> nodes, const std::vector<ConnectionGene>& genes) {
  return Genome::from_genes(std::move(nodes), genes);
}

// in 1, in 2, bias 3, out 4, hidden 5
std::vector<NodeGene> small_nodes() {
  return {
      {1, NodeType::Input}, {2, NodeType::Input}, {3, NodeType::Bias}, {4, NodeType::Output}, {5, NodeType::Hidden}};
}

}  // namespace

TEST(NeatGenome, MinimalGenomesShareInnovationsWithinAGeneration) {
  InnovationTracker t(1, 1);
  Rng rng(1);
  const Genome a = Genome::minimal(4, 3, t, rng);
  const Genome b = Genome::minimal(4, 3, t, rng);
  EXPECT_EQ(a.inputs(), 4);
  EXPECT_EQ(a.outputs(), 3);
  EXPECT_EQ(a.hidden(), 0);
  ASSERT_EQ(a.connections().size(), 15u);  // (4 inputs + bias) × 3 outputs
  for (std::size_t i = 0; i < 15; ++i) {
    EXPECT_EQ(a.connections()[i].innovation, b.connections()[i].innovation);
    EXPECT_LE(std::abs(a.connections()[i].weight), 1.0);
  }
  EXPECT_NE(a, b);  // different weights
  EXPECT_EQ(t.next_innovation(), 16);
}

TEST(NeatGenome, SplittingTheSameGeneInOneGenerationReusesTheInnovation) {
  // Two different genomes whose only splittable gene is innovation 1 (a's other gene is disabled, b's starts at
  // the bias): both splits get node 6 and innovations 10 and 11.
  InnovationTracker t(6, 10);
  Genome a = make(small_nodes(), {{1, 4, 0.5, true, false, 1}, {2, 4, -0.5, false, false, 2}});
  Genome b = make(small_nodes(), {{1, 4, 0.9, true, false, 1}, {3, 4, 0.1, true, false, 3}});
  Rng ra(1), rb(2);
  // (NEAT 1.2.1 may pass over the only candidate with probability 0.3, leaving the genome as it was: try again)
  for (int i = 0; !a.mutate_add_node(t, ra); ++i) ASSERT_LT(i, 50);
  for (int i = 0; !b.mutate_add_node(t, rb); ++i) ASSERT_LT(i, 50);
  std::set<std::int64_t> ia, ib;
  for (const auto& c : a.connections()) ia.insert(c.innovation);
  for (const auto& c : b.connections()) ib.insert(c.innovation);
  EXPECT_TRUE(ia.contains(10) && ia.contains(11));
  EXPECT_TRUE(ib.contains(10) && ib.contains(11));
  EXPECT_EQ(a.nodes().back().id, 6);
  EXPECT_EQ(b.nodes().back().id, 6);
  EXPECT_EQ(t.next_innovation(), 12);
  // New links: the same (in, out, recurrence) in one generation is one innovation.
  EXPECT_EQ(t.link(1, 5, false), t.link(1, 5, false));
  EXPECT_NE(t.link(1, 5, false), t.link(5, 5, true));
  // The next generation numbers the same split anew.
  t.new_generation();
  const auto again = t.split(1);
  EXPECT_NE(std::get<0>(again), 6);
  EXPECT_GE(std::get<1>(again), 12);
}

TEST(NeatGenome, AddNodeDisablesTheSplitGeneAndKeepsItsWeightOnTheOutLink) {
  InnovationTracker t(6, 10);
  Genome g = make(small_nodes(), {{1, 4, 0.7, true, false, 1}});
  Rng rng(3);
  ASSERT_TRUE(g.mutate_add_node(t, rng));
  ASSERT_EQ(g.connections().size(), 3u);
  EXPECT_FALSE(g.connections()[0].enabled);
  EXPECT_EQ(g.connections()[1].in, 1);
  EXPECT_EQ(g.connections()[1].out, 6);
  EXPECT_DOUBLE_EQ(g.connections()[1].weight, 1.0);
  EXPECT_EQ(g.connections()[2].in, 6);
  EXPECT_EQ(g.connections()[2].out, 4);
  EXPECT_DOUBLE_EQ(g.connections()[2].weight, 0.7);
  // A bias link is never split.
  Genome bias_only = make(small_nodes(), {{3, 4, 0.7, true, false, 1}});
  EXPECT_FALSE(bias_only.mutate_add_node(t, rng));
}

TEST(NeatGenome, CompatibilityDistanceByHand) {
  // a: innovations 1 2 3 5; b: 1 2 4 6 7. Matching 1, 2 (|Δw| = 0.5 and 1.5); disjoint 3, 4, 5; excess 6, 7.
  const Genome a = make(small_nodes(), {{1, 4, 1.0, true, false, 1},
                                        {2, 4, 1.0, true, false, 2},
                                        {3, 4, 1.0, true, false, 3},
                                        {1, 5, 1.0, true, false, 5}});
  const Genome b = make(small_nodes(), {{1, 4, 0.5, true, false, 1},
                                        {2, 4, 2.5, true, false, 2},
                                        {5, 4, 1.0, true, false, 4},
                                        {2, 5, 1.0, true, false, 6},
                                        {3, 5, 1.0, true, false, 7}});
  const CompatibilitySettings c{1.0, 1.0, 0.4};  // Table 3
  EXPECT_DOUBLE_EQ(Genome::distance(a, b, c), 1.0 * 2 + 1.0 * 3 + 0.4 * (0.5 + 1.5) / 2);
  EXPECT_DOUBLE_EQ(Genome::distance(b, a, c), Genome::distance(a, b, c));
  EXPECT_DOUBLE_EQ(Genome::distance(a, a, c), 0.0);
  EXPECT_DOUBLE_EQ(Genome::distance(a, b, {2.0, 0.5, 1.0}), 2.0 * 2 + 0.5 * 3 + 1.0);
}

TEST(NeatGenome, CrossoverAlignsGenesByInnovation) {
  const Genome a = make(small_nodes(), {{1, 4, 1.0, true, false, 1},
                                        {2, 4, 1.0, false, false, 2},
                                        {3, 4, 1.0, true, false, 3},
                                        {1, 5, 1.0, true, false, 5},
                                        {5, 4, 1.0, true, false, 8}});
  const Genome b = make(small_nodes(), {{1, 4, -1.0, true, false, 1},
                                        {2, 4, -1.0, true, false, 2},
                                        {2, 5, -1.0, true, false, 6},
                                        {5, 4, -1.0, true, false, 8}});
  Rng rng(4);
  int from_b = 0, gene2_enabled = 0;
  constexpr int kChildren = 4000;
  for (int i = 0; i < kChildren; ++i) {
    const Genome child = Genome::crossover_multipoint(a, b, /*a_fitter=*/true, rng);
    std::vector<std::int64_t> innovations;
    for (const auto& g : child.connections()) innovations.push_back(g.innovation);
    // matching 1, 2, 8 from either parent, disjoint 3, 5 from the fitter a; b's 6 is dropped
    ASSERT_EQ(innovations, (std::vector<std::int64_t>{1, 2, 3, 5, 8}));
    ASSERT_DOUBLE_EQ(child.connections()[2].weight, 1.0);
    from_b += child.connections()[0].weight < 0 ? 1 : 0;
    // gene 2, disabled in a and enabled in b: disabled with probability 0.75, else as the chosen parent has it
    const auto& g2 = child.connections()[1];
    gene2_enabled += g2.enabled ? 1 : 0;
    if (g2.enabled) {
      ASSERT_EQ(g2.weight, -1.0);  // only b's copy can be enabled
    }
    ASSERT_EQ(child.hidden(), 1);
  }
  EXPECT_NEAR(from_b / double{kChildren}, 0.5, 0.03);
  EXPECT_NEAR(gene2_enabled / double{kChildren}, 0.25 * 0.5, 0.02);  // NEAT 1.2.1 mate_multipoint
  int averaged_enabled = 0;
  for (int i = 0; i < kChildren; ++i)
    averaged_enabled += Genome::crossover_average(a, b, true, rng).connections()[1].enabled ? 1 : 0;
  EXPECT_NEAR(averaged_enabled / double{kChildren}, 0.25, 0.02);  // mate_multipoint_avg: enabled unless the 0.75 roll
  const Genome avg = Genome::crossover_average(a, b, /*a_fitter=*/false, rng);
  std::vector<std::int64_t> innovations;
  for (const auto& g : avg.connections()) innovations.push_back(g.innovation);
  EXPECT_EQ(innovations, (std::vector<std::int64_t>{1, 2, 6, 8}));  // b fitter: b's disjoint 6, not a's 3 and 5
  EXPECT_DOUBLE_EQ(avg.connections()[0].weight, 0.0);               // (1 + −1) / 2
  EXPECT_DOUBLE_EQ(avg.connections()[3].weight, 0.0);
}

TEST(NeatGenome, AddLinkMarksRecurrenceAndToggleNeverIsolates) {
  // 1 → 5 → 4 exists; 4 → 5 would close a cycle, 2 → 5 would not.
  const Genome g = make(small_nodes(), {{1, 5, 1.0, true, false, 1}, {5, 4, 1.0, true, false, 2}});
  EXPECT_TRUE(g.creates_cycle(4, 5));
  EXPECT_TRUE(g.creates_cycle(5, 5));
  EXPECT_FALSE(g.creates_cycle(2, 5));
  EXPECT_FALSE(g.creates_cycle(1, 4));
  InnovationTracker t(6, 3);
  Rng rng(9);
  MutationSettings ff{2.5, 0.1, 20};
  ff.p_add_link_recurrent = 0.0;
  MutationSettings rec{2.5, 0.1, 20};
  rec.p_add_link_recurrent = 1.0;
  for (int i = 0; i < 50; ++i) {
    Genome a = g, b = g;
    if (a.mutate_add_link(ff, t, rng)) {
      ASSERT_FALSE(a.connections().back().recurrent);
    }
    if (b.mutate_add_link(rec, t, rng)) {
      const auto& c = b.connections().back();
      ASSERT_TRUE(c.recurrent);
      ASSERT_TRUE(g.creates_cycle(c.in, c.out));
    }
  }
  // Node 1's only way out may not be disabled; 5 → 4 neither.
  Genome h = g;
  for (int i = 0; i < 20; ++i) EXPECT_FALSE(h.mutate_toggle_enable(rng));
  Genome r = make(small_nodes(), {{1, 4, 1.0, false, false, 1}, {2, 4, 1.0, true, false, 2}});
  EXPECT_TRUE(r.mutate_reenable());
  EXPECT_TRUE(r.connections()[0].enabled);
  EXPECT_FALSE(r.mutate_reenable());
}

TEST(NeatGenome, WeightMutationStaysWithinBoundsAndChangesWeights) {
  InnovationTracker t(1, 1);
  Rng rng(2);
  Genome g = Genome::minimal(4, 3, t, rng);
  const Genome before = g;
  for (int i = 0; i < 200; ++i) g.mutate_weights({2.5, 0.1, 20}, rng);  // Table 3
  int changed = 0;
  for (std::size_t i = 0; i < g.connections().size(); ++i) {
    EXPECT_LE(std::abs(g.connections()[i].weight), 8.0);
    changed += g.connections()[i].weight != before.connections()[i].weight ? 1 : 0;
  }
  EXPECT_EQ(changed, 15);
}

TEST(NeatGenome, JsonRoundTripAndErrors) {
  InnovationTracker t(1, 1);
  Rng rng(6);
  Genome g = Genome::minimal(2, 1, t, rng);
  t.new_generation();
  g.mutate_add_node(t, rng);
  const Genome back = Genome::from_json(nlohmann::json::parse(g.to_json().dump()));
  EXPECT_EQ(back, g);
  EXPECT_NE(g.to_dot().find("digraph genome"), std::string::npos);
  EXPECT_THROW(
      Genome::from_json(nlohmann::json::parse(R"({"nodes":[[1,0],[2,2]],"connections":[[1,9,0.5,true,false,1]]})")),
      UsageError);
  EXPECT_THROW(
      Genome::from_json(nlohmann::json::parse(R"({"nodes":[[1,0],[2,2]],"connections":[[2,1,0.5,true,false,1]]})")),
      UsageError);  // into a sensor
  EXPECT_THROW(Genome::from_json(nlohmann::json::parse(R"({"nodes":[[1,7]],"connections":[]})")), UsageError);
}

TEST(NeatNetwork, FeedForwardActivationByHand) {
  // out = σ(w_h · h + w_b), h = σ(x1 − x2), σ(x) = 1 / (1 + e^(−4.924273 x))
  const Genome g = make(small_nodes(), {{1, 5, 1.0, true, false, 1},
                                        {2, 5, -1.0, true, false, 2},
                                        {5, 4, 2.0, true, false, 3},
                                        {3, 4, -1.0, true, false, 4}});
  const Network net(g);
  EXPECT_EQ(net.inputs(), 2);
  EXPECT_EQ(net.outputs(), 1);
  auto s = net.new_state();
  std::array<double, 1> out{};
  const std::array<double, 2> x{0.8, 0.3};
  ASSERT_TRUE(net.activate(s, x, out));
  // First decision: pass 1 reaches h and (through the bias) the output; the output is on, so one pass only:
  // its value uses h's activation before pass 1 (inactive, contributes 0): out = σ(−1).
  EXPECT_DOUBLE_EQ(out[0], steepened_sigmoid(-1.0));
  // Second decision: h from pass 1 now feeds the output.
  const double h = steepened_sigmoid(0.8 - 0.3);
  ASSERT_TRUE(net.activate(s, x, out));
  EXPECT_DOUBLE_EQ(out[0], steepened_sigmoid(2.0 * h - 1.0));
  // An output reached only through a hidden node needs two passes on the first decision.
  const Genome deep = make(small_nodes(), {{1, 5, 1.0, true, false, 1}, {5, 4, 2.0, true, false, 2}});
  const Network dn(deep);
  auto ds = dn.new_state();
  ASSERT_TRUE(dn.activate(ds, x, out));
  EXPECT_DOUBLE_EQ(out[0], steepened_sigmoid(2.0 * steepened_sigmoid(0.8)));
  EXPECT_NEAR(steepened_sigmoid(0.0), 0.5, 1e-15);
}

TEST(NeatNetwork, RecurrentLinksCarryTheLastDecision) {
  // out has a self-loop of weight 1 and a bias link of weight 0: out_t = σ(out_{t−1}), out_1 = σ(0) = 0.5.
  const Genome g = make(small_nodes(), {{3, 4, 0.0, true, false, 1}, {4, 4, 1.0, true, true, 2}});
  const Network net(g);
  auto s = net.new_state();
  std::array<double, 1> out{};
  const std::array<double, 2> x{0.0, 0.0};
  net.activate(s, x, out);
  EXPECT_DOUBLE_EQ(out[0], 0.5);
  net.activate(s, x, out);
  EXPECT_DOUBLE_EQ(out[0], steepened_sigmoid(0.5));
  net.reset(s);
  net.activate(s, x, out);
  EXPECT_DOUBLE_EQ(out[0], 0.5);
  // An output without any incoming path never activates: the abort count ends the attempt.
  const Genome cut = make(small_nodes(), {{1, 5, 1.0, true, false, 1}});
  const Network cn(cut);
  auto cs = cn.new_state();
  EXPECT_FALSE(cn.activate(cs, x, out));
  EXPECT_EQ(out[0], 0.0);
}

TEST(NeatNetwork, LockstepLanesEqualTheScalarActivationBitForBit) {
  // Grown genomes (hidden nodes, recurrent links, disabled genes), 11 lanes with different inputs over 25 decisions:
  // every lane of activate_batch equals activate on that lane alone.
  Rng rng(21);
  InnovationTracker tracker(9, 1);          // new nodes after the starter's 4 inputs, bias and 3 outputs
  const MutationSettings ms{2.5, 0.1, 20};  // Table 3
  int checked_hidden = 0;
  for (int g = 0; g < 12; ++g) {
    Genome genome = Genome::minimal(4, 3, tracker, rng);
    for (int m = 0; m < 3 * g; ++m) {
      if (rng.bernoulli(0.4)) genome.mutate_add_node(tracker, rng);
      if (rng.bernoulli(0.6)) genome.mutate_add_link(ms, tracker, rng);
      if (rng.bernoulli(0.1)) genome.mutate_toggle_enable(rng);
      genome.mutate_weights(ms, rng);
    }
    checked_hidden += genome.hidden();
    const Network net(genome);
    constexpr std::size_t kLanes = 11;
    auto batch = net.new_batch(kLanes);
    std::vector<Network::State> single(kLanes, net.new_state());
    std::vector<double> in(4 * batch.padded), out(3 * batch.padded);
    std::array<double, 4> x{};
    std::array<double, 3> y{};
    for (int t = 0; t < 25; ++t) {
      for (std::size_t j = 0; j < 4; ++j)
        for (std::size_t lane = 0; lane < kLanes; ++lane) in[j * batch.padded + lane] = rng.normal(0.0, 2.0);
      const bool ok = net.activate_batch(batch, in.data(), out.data());
      for (std::size_t lane = 0; lane < kLanes; ++lane) {
        for (std::size_t j = 0; j < 4; ++j) x[j] = in[j * batch.padded + lane];
        ASSERT_EQ(net.activate(single[lane], x, y), ok);
        for (std::size_t k = 0; k < 3; ++k)
          ASSERT_EQ(std::bit_cast<std::uint64_t>(y[k]), std::bit_cast<std::uint64_t>(out[k * batch.padded + lane]))
              << "genome " << g << " decision " << t << " lane " << lane << " output " << k;
      }
    }
  }
  EXPECT_GT(checked_hidden, 20);
}
