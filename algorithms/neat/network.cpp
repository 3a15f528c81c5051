#include "neat/network.hpp"

#include "neuroevo/vmath.hpp"

#include <algorithm>
#include <climits>
#include <stdexcept>
#include <utility>
#include <vector>

#include <fmt/format.h>

namespace neuroevo::neat {

namespace {

// exp from neuroevo/vmath.hpp, so the scalar and the lane-parallel activation agree bit for bit.
template <class V>
V sigmoid(const V& x) {
  return V(1.0) / (V(1.0) + vm::exp(V(-4.924273) * x));
}

}  // namespace

double steepened_sigmoid(double x) {
  return sigmoid(x);
}
simd::Batch steepened_sigmoid(const simd::Batch& x) {
  return sigmoid(x);
}

Network::Network(const Genome& genome, double bias) : bias_(bias) {
  std::vector<std::pair<int, int>> index;  // (node id, index), sorted by id (a network is built for every offspring)
  index.reserve(genome.nodes().size());
  auto place = [&](NodeType type) {
    for (const auto& n : genome.nodes())
      if (n.type == type) {
        index.emplace_back(n.id, static_cast<int>(types_.size()));
        types_.push_back(type);
      }
  };
  place(NodeType::Input);
  place(NodeType::Bias);
  place(NodeType::Output);
  place(NodeType::Hidden);
  std::sort(index.begin(), index.end());
  auto at = [&](int id) {
    const auto it = std::lower_bound(index.begin(), index.end(), std::pair<int, int>(id, INT_MIN));
    if (it == index.end() || it->first != id) throw std::out_of_range(fmt::format("network: no node {}", id));
    return it->second;
  };
  for (const auto& n : genome.nodes()) {
    if (n.type == NodeType::Input) ++inputs_;
    if (n.type == NodeType::Output) output_index_.push_back(at(n.id));
    if (n.type == NodeType::Bias) bias_index_ = at(n.id);
  }
  outputs_ = static_cast<int>(output_index_.size());
  for (const auto& c : genome.connections())
    if (c.enabled) links_.push_back({at(c.in), at(c.out), c.weight});
  by_target_ = links_;
  std::stable_sort(by_target_.begin(), by_target_.end(), [](const Link& a, const Link& b) { return a.to < b.to; });
  for (std::size_t i = 0; i < by_target_.size(); ++i) {
    if (into_.empty() || into_.back().to != by_target_[i].to) into_.push_back({by_target_[i].to, i, i});
    into_.back().end = i + 1;
  }
}

Network::State Network::new_state() const {
  State s;
  reset(s);
  return s;
}

void Network::reset(State& s) const {
  s.activation.assign(types_.size(), 0.0);
  s.active.assign(types_.size(), 0);
}

// One decision for `w` lanes stored node-major (node i's lanes at i·w), V lanes at a time: the scalar path is
// V = double with w = 1, the lockstep path V = simd::Batch with w the padded lane count.
template <class V>
bool Network::propagate(double* activation, std::uint8_t* active, double* sum, std::uint8_t* reached, std::size_t w,
                        const double* input, double* output) const {
  const std::size_t n = types_.size();
  auto node = [w](auto* base, std::size_t i) { return base + i * w; };
  std::copy_n(input, static_cast<std::size_t>(inputs_) * w, activation);
  std::fill_n(active, inputs_, std::uint8_t{1});
  if (bias_index_ >= 0) {
    const auto b = static_cast<std::size_t>(bias_index_);
    std::fill_n(node(activation, b), w, bias_);
    active[b] = 1;
  }
  auto outputs_off = [&] {
    return std::any_of(output_index_.begin(), output_index_.end(),
                       [&](int o) { return active[static_cast<std::size_t>(o)] == 0; });
  };
  bool ok = true;
  int passes = 0;
  do {
    if (++passes > 20) {
      ok = false;
      break;
    }
    // Each node's sum: 0 plus weight × activation over its links from active nodes, in link order (a node no
    // active link reaches keeps its activation, so its sum is never read).
    std::fill_n(reached, n, std::uint8_t{0});
    for (const Into& g : into_) {
      const auto first = std::find_if(by_target_.begin() + static_cast<std::ptrdiff_t>(g.begin),
                                      by_target_.begin() + static_cast<std::ptrdiff_t>(g.end),
                                      [&](const Link& l) { return active[static_cast<std::size_t>(l.from)] != 0; });
      if (first == by_target_.begin() + static_cast<std::ptrdiff_t>(g.end)) continue;
      const auto to = static_cast<std::size_t>(g.to);
      double* into = node(sum, to);
      for (std::size_t k = 0; k < w; k += simd::width_of<V>) {
        V total(0.0);
        for (auto l = first; l != by_target_.begin() + static_cast<std::ptrdiff_t>(g.end); ++l)
          if (active[static_cast<std::size_t>(l->from)] != 0)
            total = total + V(l->weight) * simd::load<V>(node(activation, static_cast<std::size_t>(l->from)) + k);
        simd::store(into + k, total);
      }
      reached[to] = 1;
    }
    for (std::size_t i = 0; i < n; ++i) {  // synchronous: all new activations from the previous ones
      if (types_[i] == NodeType::Input || types_[i] == NodeType::Bias || reached[i] == 0) continue;
      double* a = node(activation, i);
      const double* total = node(sum, i);
      for (std::size_t k = 0; k < w; k += simd::width_of<V>) simd::store(a + k, sigmoid(simd::load<V>(total + k)));
      active[i] = 1;
    }
  } while (outputs_off());
  for (int k = 0; k < outputs_; ++k) {
    const auto o = static_cast<std::size_t>(output_index_[static_cast<std::size_t>(k)]);
    double* out = output + static_cast<std::size_t>(k) * w;
    if (active[o] != 0) {
      std::copy_n(node(activation, o), w, out);
    } else {
      std::fill_n(out, w, 0.0);
    }
  }
  return ok;
}

bool Network::activate(State& s, std::span<const double> input, std::span<double> output) const {
  std::vector<double> sum(types_.size());
  std::vector<std::uint8_t> reached(types_.size());
  return propagate<double>(s.activation.data(), s.active.data(), sum.data(), reached.data(), 1, input.data(),
                           output.data());
}

Network::BatchState Network::new_batch(std::size_t lanes) const {
  BatchState s;
  s.lanes = lanes;
  // One lane runs the scalar path (the same bits) without padding.
  s.padded = lanes <= 1 ? lanes : (lanes + simd::kWidth - 1) / simd::kWidth * simd::kWidth;
  s.activation.assign(types_.size() * s.padded, 0.0);
  s.active.assign(types_.size(), 0);
  s.sum.assign(types_.size() * s.padded, 0.0);
  s.reached.assign(types_.size(), 0);
  return s;
}

void Network::reset(BatchState& s) const {
  std::fill(s.activation.begin(), s.activation.end(), 0.0);
  std::fill(s.active.begin(), s.active.end(), std::uint8_t{0});
}

bool Network::activate_batch(BatchState& s, const double* input, double* output) const {
  if (s.padded % simd::kWidth != 0)
    return propagate<double>(s.activation.data(), s.active.data(), s.sum.data(), s.reached.data(), s.padded, input,
                             output);
  return propagate<simd::Batch>(s.activation.data(), s.active.data(), s.sum.data(), s.reached.data(), s.padded, input,
                                output);
}

}  // namespace neuroevo::neat
