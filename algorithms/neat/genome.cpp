#include "neat/genome.hpp"

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>

#include <fmt/format.h>

#include "neuroevo/errors.hpp"
#include "neuroevo/json_int.hpp"

namespace neuroevo::neat {

std::int64_t InnovationTracker::link(int in, int out, bool recurrent) {
  // Recurrent and feed-forward links between the same nodes are the same innovation only if both are recurrent
  // (NEAT 1.2.1 compares the recurrence flag wrongly, so such links never matched there; docs/design.md §6).
  auto [it, inserted] = links_.try_emplace({in, out, recurrent}, next_innovation_);
  if (inserted) ++next_innovation_;
  return it->second;
}

std::pair<std::int64_t, double> InnovationTracker::new_link(int in, int out, bool recurrent, double weight) {
  const std::int64_t innovation = link(in, out, recurrent);
  const auto [it, inserted] = link_weights_.try_emplace({in, out, recurrent}, weight);
  return {innovation, it->second};
}

std::tuple<int, std::int64_t, std::int64_t> InnovationTracker::split(std::int64_t innovation) {
  auto it = splits_.find(innovation);
  if (it != splits_.end()) return it->second;
  const std::tuple<int, std::int64_t, std::int64_t> made{next_node_++, next_innovation_, next_innovation_ + 1};
  next_innovation_ += 2;
  splits_.emplace(innovation, made);
  return made;
}

void InnovationTracker::new_generation() {
  links_.clear();
  link_weights_.clear();
  splits_.clear();
}

nlohmann::json InnovationTracker::to_json() const {
  nlohmann::json links = nlohmann::json::array(), splits = nlohmann::json::array();
  for (const auto& [k, v] : links_) {
    nlohmann::json entry{std::get<0>(k), std::get<1>(k), std::get<2>(k), v};
    if (const auto w = link_weights_.find(k); w != link_weights_.end()) entry.push_back(w->second);
    links.push_back(entry);
  }
  for (const auto& [k, v] : splits_) splits.push_back({k, std::get<0>(v), std::get<1>(v), std::get<2>(v)});
  return {{"next_node", next_node_}, {"next_innovation", next_innovation_}, {"links", links}, {"splits", splits}};
}

InnovationTracker InnovationTracker::from_json(const nlohmann::json& j) {
  InnovationTracker t(json_int<int>(j.at("next_node")), json_int<std::int64_t>(j.at("next_innovation")));
  for (const auto& l : j.at("links")) {
    const std::tuple key{json_int<int>(l.at(0)), json_int<int>(l.at(1)), l.at(2).get<bool>()};
    t.links_.emplace(key, json_int<std::int64_t>(l.at(3)));
    if (l.size() > 4) t.link_weights_.emplace(key, l.at(4).get<double>());
  }
  for (const auto& s : j.at("splits"))
    t.splits_.emplace(
        json_int<std::int64_t>(s.at(0)),
        std::tuple{json_int<int>(s.at(1)), json_int<std::int64_t>(s.at(2)), json_int<std::int64_t>(s.at(3))});
  return t;
}

namespace {

double pos_neg(Rng& rng) {
  return rng.bernoulli(0.5) ? 1.0 : -1.0;
}

bool is_sensor(NodeType t) {
  return t == NodeType::Input || t == NodeType::Bias;
}

}  // namespace

Genome Genome::minimal(int inputs, int outputs, InnovationTracker& tracker, Rng& rng) {
  Genome g;
  int id = 1;
  for (int i = 0; i < inputs; ++i) g.nodes_.push_back({id++, NodeType::Input});
  g.nodes_.push_back({id++, NodeType::Bias});
  for (int o = 0; o < outputs; ++o) g.nodes_.push_back({id++, NodeType::Output});
  for (int o = 0; o < outputs; ++o)
    for (int i = 0; i <= inputs; ++i) {
      const int in = i + 1, out = inputs + 2 + o;
      g.add_connection({in, out, pos_neg(rng) * rng.uniform(), true, false, tracker.link(in, out, false)});
    }
  return g;
}

int Genome::inputs() const {
  return static_cast<int>(
      std::count_if(nodes_.begin(), nodes_.end(), [](const NodeGene& n) { return n.type == NodeType::Input; }));
}
int Genome::outputs() const {
  return static_cast<int>(
      std::count_if(nodes_.begin(), nodes_.end(), [](const NodeGene& n) { return n.type == NodeType::Output; }));
}
int Genome::hidden() const {
  return static_cast<int>(
      std::count_if(nodes_.begin(), nodes_.end(), [](const NodeGene& n) { return n.type == NodeType::Hidden; }));
}

const NodeGene* Genome::node(int id) const {
  auto it = std::lower_bound(nodes_.begin(), nodes_.end(), id, [](const NodeGene& n, int v) { return n.id < v; });
  return it != nodes_.end() && it->id == id ? &*it : nullptr;
}

void Genome::add_connection(ConnectionGene c) {
  auto it = std::upper_bound(connections_.begin(), connections_.end(), c.innovation,
                             [](std::int64_t v, const ConnectionGene& g) { return v < g.innovation; });
  connections_.insert(it, c);
}

void Genome::mutate_weights(const MutationSettings& s, Rng& rng) {
  // NEAT 1.2.1 mutate_link_weights(power, rate = 1.0, GAUSSIAN): half the time a "severe" pass that replaces 20 %
  // of the weights and perturbs 70 %; otherwise every weight is perturbed, except that in genomes of ten or more
  // genes the newest 20 % are replaced 20 % of the time and perturbed 50 % of the time.
  const bool severe = rng.bernoulli(0.5);
  const double total = static_cast<double>(connections_.size());
  const double end_part = total * 0.8;
  double index = 0.0;
  for (auto& c : connections_) {
    double gauss_point = 0.0, cold_gauss_point = 0.0;
    if (severe) {
      gauss_point = 0.3;
      cold_gauss_point = 0.1;
    } else if (total >= 10.0 && index > end_part) {
      gauss_point = 0.5;
      cold_gauss_point = 0.3;
    } else {
      gauss_point = 0.0;  // 1 − rate
      cold_gauss_point = rng.bernoulli(0.5) ? -0.1 : 0.0;
    }
    const double delta = pos_neg(rng) * rng.uniform() * s.weight_power;
    const double choice = rng.uniform();
    if (choice > gauss_point)
      c.weight += delta;
    else if (choice > cold_gauss_point)
      c.weight = delta;
    c.weight = std::clamp(c.weight, -s.max_weight, s.max_weight);
    index += 1.0;
  }
}

bool Genome::mutate_add_node(InnovationTracker& tracker, Rng& rng, bool old_genes_first) {
  auto eligible = [this](const ConnectionGene& c) { return c.enabled && node(c.in)->type != NodeType::Bias; };
  std::size_t chosen = connections_.size();
  if (old_genes_first && connections_.size() < 15) {
    // Older genes first in small genomes: the first eligible gene, moving on with probability 0.3 (dead code in
    // NEAT 1.2.1; an option here).
    std::size_t i = 0;
    while (i < connections_.size() && !eligible(connections_[i])) ++i;
    while (i < connections_.size() && rng.uniform() < 0.3) {
      ++i;
      while (i < connections_.size() && !eligible(connections_[i])) ++i;
    }
    chosen = i;
  } else {
    for (int tries = 0; tries < 20 && chosen == connections_.size(); ++tries) {
      const auto i = rng.below(connections_.size());
      if (eligible(connections_[i])) chosen = i;
    }
  }
  if (chosen >= connections_.size()) return false;
  const ConnectionGene old = connections_[chosen];
  const auto [id, in_innovation, out_innovation] = tracker.split(old.innovation);
  if (node(id) != nullptr) return false;  // this genome already has that node: it stays as it was
  connections_[chosen].enabled = false;
  nodes_.insert(std::upper_bound(nodes_.begin(), nodes_.end(), id, [](int v, const NodeGene& n) { return v < n.id; }),
                NodeGene{id, NodeType::Hidden});
  add_connection({old.in, id, 1.0, true, old.recurrent, in_innovation});
  add_connection({id, old.out, old.weight, true, false, out_innovation});
  return true;
}

bool Genome::creates_cycle(int in, int out) const {
  if (in == out) return true;
  // Does `out` reach `in`?
  std::vector<int> stack{out};
  std::set<int> seen{out};
  while (!stack.empty()) {
    const int n = stack.back();
    stack.pop_back();
    for (const auto& c : connections_) {
      if (c.in != n || c.recurrent) continue;
      if (c.out == in) return true;
      if (seen.insert(c.out).second) stack.push_back(c.out);
    }
  }
  return false;
}

bool Genome::mutate_add_link(const MutationSettings& s, InnovationTracker& tracker, Rng& rng) {
  const bool want_recurrent = rng.bernoulli(s.p_add_link_recurrent);
  std::vector<int> any, targets;
  for (const auto& n : nodes_) {
    any.push_back(n.id);
    if (!is_sensor(n.type)) targets.push_back(n.id);
  }
  for (int t = 0; t < s.new_link_tries; ++t) {
    int in = 0, out = 0;
    if (want_recurrent && rng.bernoulli(0.5)) {  // a loop on one node
      in = out = targets[rng.below(targets.size())];
    } else {
      in = any[rng.below(any.size())];
      out = targets[rng.below(targets.size())];
    }
    const bool exists = std::any_of(connections_.begin(), connections_.end(),
                                    [&](const ConnectionGene& c) { return c.in == in && c.out == out; });
    if (exists) continue;
    const bool recurrent = creates_cycle(in, out);
    if (recurrent != want_recurrent) continue;
    const auto [innovation, weight] = tracker.new_link(in, out, recurrent, pos_neg(rng) * rng.uniform());
    add_connection({in, out, weight, true, recurrent, innovation});
    return true;
  }
  return false;
}

bool Genome::mutate_toggle_enable(Rng& rng) {
  if (connections_.empty()) return false;
  auto& c = connections_[rng.below(connections_.size())];
  if (!c.enabled) {
    c.enabled = true;
    return true;
  }
  // Disable only if the source keeps another enabled way out (NEAT 1.2.1), so no node is cut off.
  const bool other = std::any_of(connections_.begin(), connections_.end(),
                                 [&](const ConnectionGene& o) { return &o != &c && o.in == c.in && o.enabled; });
  if (other) c.enabled = false;
  return other;
}

bool Genome::mutate_reenable() {
  for (auto& c : connections_)
    if (!c.enabled) {
      c.enabled = true;
      return true;
    }
  return false;
}

namespace {

// Walks two genomes' connection lists in innovation order, calling match(a, b), only_a(a, excess) and
// only_b(b, excess).
template <typename Match, typename OnlyA, typename OnlyB>
void align(const std::vector<ConnectionGene>& a, const std::vector<ConnectionGene>& b, Match match, OnlyA only_a,
           OnlyB only_b) {
  std::size_t i = 0, j = 0;
  while (i < a.size() || j < b.size()) {
    if (i == a.size()) {
      only_b(b[j++], true);
    } else if (j == b.size()) {
      only_a(a[i++], true);
    } else if (a[i].innovation == b[j].innovation) {
      match(a[i++], b[j++]);
    } else if (a[i].innovation < b[j].innovation) {
      only_a(a[i++], false);
    } else {
      only_b(b[j++], false);
    }
  }
}

Genome assemble(const Genome& fitter, const std::vector<ConnectionGene>& genes, std::vector<NodeGene> all_nodes) {
  // The child has the fitter parent's sensors and outputs, and every hidden node its genes use.
  std::set<int> used;
  for (const auto& g : genes) {
    used.insert(g.in);
    used.insert(g.out);
  }
  std::vector<NodeGene> nodes;
  for (const auto& n : fitter.nodes())
    if (n.type != NodeType::Hidden) nodes.push_back(n);
  std::sort(all_nodes.begin(), all_nodes.end(), [](const NodeGene& x, const NodeGene& y) { return x.id < y.id; });
  for (const auto& n : all_nodes)
    if (n.type == NodeType::Hidden && used.contains(n.id) &&
        std::none_of(nodes.begin(), nodes.end(), [&](const NodeGene& m) { return m.id == n.id; }))
      nodes.push_back(n);
  return Genome::from_genes(std::move(nodes), genes);
}

template <typename Combine>
Genome mate(const Genome& a, const Genome& b, bool a_fitter, Rng& rng, Combine combine) {
  std::vector<ConnectionGene> genes;
  std::set<std::tuple<int, int, bool>> links;
  auto keep = [&](ConnectionGene g) {
    // Never two genes for one link, nor a feed-forward link beside its reverse (NEAT 1.2.1 mate_multipoint).
    const bool clash =
        links.contains({g.in, g.out, g.recurrent}) || (!g.recurrent && links.contains({g.out, g.in, false}));
    if (clash) return;
    links.insert({g.in, g.out, g.recurrent});
    genes.push_back(g);
  };
  align(
      a.connections(), b.connections(),
      [&](const ConnectionGene& x, const ConnectionGene& y) {
        ConnectionGene g = combine(x, y);
        // NEAT 1.2.1 (and the NEAT paper): a gene disabled in either parent is disabled with probability 0.75;
        // otherwise it keeps the state `combine` gave it (the chosen parent's; enabled for an averaged gene).
        if ((!x.enabled || !y.enabled) && rng.uniform() < 0.75) g.enabled = false;
        keep(g);
      },
      [&](const ConnectionGene& x, bool) {
        if (a_fitter) keep(x);
      },
      [&](const ConnectionGene& y, bool) {
        if (!a_fitter) keep(y);
      });
  std::vector<NodeGene> all(a.nodes());
  all.insert(all.end(), b.nodes().begin(), b.nodes().end());
  return assemble(a_fitter ? a : b, genes, all);
}

}  // namespace

Genome Genome::crossover_multipoint(const Genome& a, const Genome& b, bool a_fitter, Rng& rng) {
  return mate(a, b, a_fitter, rng,
              [&rng](const ConnectionGene& x, const ConnectionGene& y) { return rng.bernoulli(0.5) ? x : y; });
}

Genome Genome::crossover_average(const Genome& a, const Genome& b, bool a_fitter, Rng& rng) {
  return mate(a, b, a_fitter, rng, [&rng](const ConnectionGene& x, const ConnectionGene& y) {
    ConnectionGene g = rng.bernoulli(0.5) ? x : y;  // the link's ends and recurrence from either parent
    g.weight = (x.weight + y.weight) / 2.0;
    g.enabled = true;  // NEAT 1.2.1's averaged gene starts enabled; mate() then applies the 0.75 rule
    return g;
  });
}

double Genome::distance(const Genome& a, const Genome& b, const CompatibilitySettings& c) {
  double excess = 0, disjoint = 0, matching = 0, weight_difference = 0;
  align(
      a.connections_, b.connections_,
      [&](const ConnectionGene& x, const ConnectionGene& y) {
        ++matching;
        weight_difference += std::abs(x.weight - y.weight);
      },
      [&](const ConnectionGene&, bool is_excess) { (is_excess ? excess : disjoint) += 1; },
      [&](const ConnectionGene&, bool is_excess) { (is_excess ? excess : disjoint) += 1; });
  return c.c1 * excess + c.c2 * disjoint + (matching > 0 ? c.c3 * weight_difference / matching : 0.0);
}

nlohmann::json Genome::to_json() const {
  nlohmann::json nodes = nlohmann::json::array(), conns = nlohmann::json::array();
  for (const auto& n : nodes_) nodes.push_back({n.id, static_cast<int>(n.type)});
  for (const auto& g : connections_) conns.push_back({g.in, g.out, g.weight, g.enabled, g.recurrent, g.innovation});
  return {{"nodes", nodes}, {"connections", conns}};
}

Genome Genome::from_genes(std::vector<NodeGene> nodes, const std::vector<ConnectionGene>& connections) {
  Genome g;
  g.nodes_ = std::move(nodes);
  std::sort(g.nodes_.begin(), g.nodes_.end(), [](const NodeGene& x, const NodeGene& y) { return x.id < y.id; });
  for (std::size_t i = 1; i < g.nodes_.size(); ++i)
    if (g.nodes_[i].id == g.nodes_[i - 1].id)
      throw UsageError(fmt::format("NEAT genome: node {} twice", g.nodes_[i].id));
  for (const auto& c : connections) {
    const NodeGene* to = g.node(c.out);
    if (g.node(c.in) == nullptr || to == nullptr || is_sensor(to->type) || !std::isfinite(c.weight))
      throw UsageError(
          fmt::format("NEAT genome: connection {} → {} joins unknown nodes or feeds a sensor", c.in, c.out));
    g.add_connection(c);
  }
  return g;
}

Genome Genome::from_json(const nlohmann::json& j) {
  std::vector<NodeGene> nodes;
  for (const auto& n : j.at("nodes")) {
    const int type = json_int<int>(n.at(1));
    if (type < 0 || type > 3) throw UsageError("NEAT genome: unknown node type " + n.dump());
    nodes.push_back({json_int<int>(n.at(0)), static_cast<NodeType>(type)});
  }
  std::vector<ConnectionGene> connections;
  for (const auto& c : j.at("connections"))
    connections.push_back({json_int<int>(c.at(0)), json_int<int>(c.at(1)), c.at(2).get<double>(), c.at(3).get<bool>(),
                           c.at(4).get<bool>(), json_int<std::int64_t>(c.at(5))});
  return from_genes(std::move(nodes), connections);
}

std::string Genome::to_dot() const {
  std::ostringstream dot;
  dot << "digraph genome {\n  rankdir=BT;\n  node [fontname=\"Helvetica\"];\n";
  for (const auto& n : nodes_) {
    const char* shape = n.type == NodeType::Hidden ? "circle" : (n.type == NodeType::Output ? "doublecircle" : "box");
    const char* kind = n.type == NodeType::Input    ? "in"
                       : n.type == NodeType::Bias   ? "bias"
                       : n.type == NodeType::Output ? "out"
                                                    : "h";
    dot << fmt::format("  n{} [shape={}, label=\"{} {}\"];\n", n.id, shape, kind, n.id);
  }
  for (const auto& c : connections_)
    dot << fmt::format("  n{} -> n{} [label=\"{:.2f}\"{}{}];\n", c.in, c.out, c.weight,
                       c.enabled ? "" : ", style=dotted", c.recurrent ? ", color=red" : "");
  dot << "}\n";
  return dot.str();
}

}  // namespace neuroevo::neat
